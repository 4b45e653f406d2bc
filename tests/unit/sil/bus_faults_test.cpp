#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "devices/bus_devices.hpp"
#include "divepilot/hal/can/message_set.hpp"
#include "emulator_bench.hpp"

#include <CppUTest/TestHarness.h>

// The bus-level faults of divepilot-sim, seen from the bus: the scripted autopilot's hal drivers
// (what divepilot's FrameReceivers count) and a monitor port that records every frame. The
// closed-loop scenario runs at 50 Hz, so cycle k answers SYNC with the readings of t = k·20 ms and
// a window [1 s, 2 s) is cycles 50..99: 50 cycles.

using namespace divepilot;
using namespace divepilot::sil;
using namespace divepilot::sil::test;
using devices::Device;
namespace can = divepilot::hal::can;

namespace {

constexpr std::uint32_t kPressureId = can::kPressure.cob_id();          // 0x190
constexpr std::uint32_t kServoStatusId = can::kSternServoStatus.cob_id();  // 0x1A0
constexpr std::uint32_t kPressureHeartbeat = 0x700 + 0x10;
constexpr std::uint32_t kServoHeartbeat = 0x700 + 0x20;
constexpr std::uint32_t kMissionHeartbeat = 0x700 + 0x40;

FaultSpec fault(FaultKind k, FaultNode n, double start_s, double end_s) {
  FaultSpec f;
  f.kind = k;
  f.node = n;
  f.start_s = start_s;
  f.end_s = end_s;
  f.seed = 1234;
  return f;
}

Scenario with_faults(std::initializer_list<FaultSpec> faults) {
  Scenario s = load_scenario(sil_path(kClosedLoopScenario));
  for (const FaultSpec& f : faults) s.faults.push_back(f);
  return s;
}

struct Seen {
  int cycle;
  hal::CanFrame frame;
};

// The bench plus a port that hears everything, drained after every cycle.
struct Monitored {
  explicit Monitored(Scenario s) : b(std::move(s)), monitor(b.bus, b.ap_clock, all) {}

  // One lockstep cycle; `inspect` runs after the autopilot collected (before it sends commands);
  // `status` (if any) is sent after the commands, as divepilot's FlightCycle does.
  template <typename F>
  void cycle(double plane_rad, F&& inspect, std::optional<hal::AutopilotMode> status = std::nullopt) {
    b.sync();
    (void)b.emulator.answer_sync(std::chrono::milliseconds{1});
    b.collect();
    inspect(k);
    b.send_plane(plane_rad);
    b.send_rpm(1500.0);
    if (status) {
      hal::AutopilotStatus st{};
      st.mode = *status;
      hal::CanFrame f{};
      (void)b.ap.mission.encode(st, f);
      b.ap_port.send(f);
    }
    b.emulator.complete_cycle();
    b.ap_clock.advance_by(std::chrono::milliseconds{20});
    hal::CanFrame f{};
    while (monitor.receive(f, b.ap_clock.now()) == hal::ReceiveStatus::kFrame) seen.push_back({k, f});
    ++k;
  }
  void cycles(int n, double plane_rad = 0.0) {
    for (int i = 0; i < n; ++i) cycle(plane_rad, [](int) {});
  }
  [[nodiscard]] int count(std::uint32_t id, int from_cycle, int to_cycle) const {
    int n = 0;
    for (const Seen& s : seen) n += s.frame.id == id && s.cycle >= from_cycle && s.cycle < to_cycle ? 1 : 0;
    return n;
  }

  EmulatorBench b;
  std::array<hal::CanFilter, 1> all{{hal::CanFilter{0, 0}}};
  hal::memory::MemoryCanPort monitor;
  std::vector<Seen> seen;
  int k = 0;
};

bool missing(const Monitored& m, hal::drivers::AutopilotDevices::Device d) {
  return (m.b.ap.missing_this_cycle() & (1U << static_cast<unsigned>(d))) != 0U;
}

}  // namespace

TEST_GROUP(BusFaults){};

TEST(BusFaults, ADropoutStopsTheDataFramesOfItsWindowOnlyAndNotTheHeartbeat) {
  Monitored m(with_faults({fault(FaultKind::sensor_dropout, FaultNode::pressure, 1.0, 2.0)}));
  int missing_cycles = 0;
  for (int i = 0; i < 150; ++i) {
    m.cycle(0.0, [&](int k) {
      const bool miss = missing(m, hal::drivers::AutopilotDevices::Device::kPressure);
      CHECK_EQUAL(k >= 50 && k < 100, miss);
      missing_cycles += miss ? 1 : 0;
      CHECK_FALSE(missing(m, hal::drivers::AutopilotDevices::Device::kAttitude));
    });
  }
  LONGS_EQUAL(50, missing_cycles);
  LONGS_EQUAL(100, m.b.ap.pressure.statistics().valid);
  LONGS_EQUAL(0, m.b.ap.pressure.statistics().rejected());
  LONGS_EQUAL(1, m.count(kPressureHeartbeat, 50, 51));  // the node is alive: its 1 Hz heartbeat at t = 1 s
  LONGS_EQUAL(50, m.b.nodes.faults().counters().frames_suppressed);
}

TEST(BusFaults, AStuckDeviceKeepsSendingItsValuesOfTheStartTime) {
  Monitored m(with_faults({fault(FaultKind::stuck_value, FaultNode::attitude, 1.0, 2.0)}));
  hal::AttitudeReading at_start{};
  int changed_inside = 0;
  int changed_outside = 0;
  double previous = 0.0;
  for (int i = 0; i < 150; ++i) {
    m.cycle(0.05, [&](int k) {  // the plane pitches the vehicle: the rate changes every cycle
      const hal::AttitudeReading& a = m.b.ap.attitude.latest();
      if (k == 50) at_start = a;
      if (k >= 50 && k < 100) {
        DOUBLES_EQUAL(at_start.pitch_rate_rad_s, a.pitch_rate_rad_s, 0.0);
        DOUBLES_EQUAL(at_start.pitch_rad, a.pitch_rad, 0.0);
        changed_inside += a.pitch_rate_rad_s != previous ? 1 : 0;
      } else if (k > 0) {
        changed_outside += a.pitch_rate_rad_s != previous ? 1 : 0;
      }
      previous = a.pitch_rate_rad_s;
    });
  }
  LONGS_EQUAL(1, changed_inside);  // only on entering the window (cycle 50 vs 49)
  CHECK(changed_outside > 90);     // 99 cycles outside: the live value moves
  LONGS_EQUAL(150, m.b.ap.attitude.statistics().valid);  // stuck frames are well-formed
}

// PRESSURE.pressure (u32) = 0xFFFFFFFF Pa and ATTITUDE.pitch (s16) = 0x8000: both outside their
// table ranges, so the autopilot's receivers count exactly the window's frames as out_of_range.
TEST(BusFaults, ANanPayloadIsCountedOutOfRangeForExactlyTheFramesOfTheWindow) {
  FaultSpec p = fault(FaultKind::nan_payload, FaultNode::pressure, 1.0, 2.0);
  p.channel = FaultChannel::depth;
  FaultSpec a = fault(FaultKind::nan_payload, FaultNode::attitude, 0.5, 1.0);
  a.channel = FaultChannel::pitch;
  Monitored m(with_faults({p, a}));
  m.cycles(150);
  LONGS_EQUAL(50, m.b.ap.pressure.statistics().out_of_range);
  LONGS_EQUAL(100, m.b.ap.pressure.statistics().valid);
  LONGS_EQUAL(25, m.b.ap.attitude.statistics().out_of_range);
  LONGS_EQUAL(0, m.b.ap.attitude.statistics().skipped_counter);
  LONGS_EQUAL(75, m.b.nodes.faults().counters().nan_frames);
  for (const Seen& s : m.seen) {
    if (s.frame.id == kPressureId && s.cycle == 60) {
      for (std::size_t i = 0; i < 4; ++i) LONGS_EQUAL(0xFF, s.frame.data[i]);  // pressure: bits 0..31
    }
  }
}

// +5 m of depth at the sensor's own 1025 kg/m^3 and g = 9.80665: +50259.08 Pa, in 1 Pa steps.
TEST(BusFaults, ABiasStepAddsItsValueInTheChannelsUnits) {
  FaultSpec f = fault(FaultKind::bias_step, FaultNode::pressure, 1.0, 2.0);
  f.channel = FaultChannel::depth;
  f.bias = 5.0;
  Monitored m(with_faults({f}));
  const double pa = 5.0 * m.b.scenario.sensors.depth.assumed_density_kg_m3 * 9.80665;
  DOUBLES_EQUAL(50259.08, pa, 0.01);
  for (int i = 0; i < 120; ++i) {
    m.cycle(0.0, [&](int k) {
      const double sent = m.b.ap.pressure.latest().pressure_pa;
      const double clean = m.b.nodes.readings().pressure().pressure_pa;
      DOUBLES_EQUAL(k >= 50 && k < 100 ? pa : 0.0, sent - clean, 0.5 + 1e-6);
    });
  }
}

// 500 cycles of +0.05 rad/s sd: the sample sd of the added noise is within 10 % (its own standard
// error is 3 %); outside the window the frame carries the clean value.
TEST(BusFaults, ANoiseBurstAddsSeededGaussianNoiseOnlyInItsWindow) {
  FaultSpec f = fault(FaultKind::noise_burst, FaultNode::attitude, 1.0, 11.0);
  f.channel = FaultChannel::pitch_rate;
  f.noise_sd = 0.05;
  Monitored m(with_faults({f}));
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int i = 0; i < 600; ++i) {
    m.cycle(0.0, [&](int k) {
      const double d = m.b.nodes.values().attitude.pitch_rate_rad_s - m.b.nodes.readings().attitude().pitch_rate_rad_s;
      if (k >= 50 && k < 550) {
        sum += d;
        sum2 += d * d;
        ++n;
      } else {
        DOUBLES_EQUAL(0.0, d, 0.0);
      }
    });
  }
  LONGS_EQUAL(500, n);
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  DOUBLES_EQUAL(0.05, sd, 0.005);
  DOUBLES_EQUAL(0.0, mean, 4.0 * 0.05 / std::sqrt(500.0));
}

// The mission computer sends both its frames every 5th cycle (10 Hz): the window [1 s, 2 s) holds
// cycles 50, 55, ..., 95, so 10 MISSION_SETPOINT and 10 MISSION_MODE frames with a wrong CRC.
TEST(BusFaults, BadCrcIsCountedByTheAutopilotsReceiverForExactlyTheFramesOfTheWindow) {
  Monitored m(with_faults({fault(FaultKind::bad_crc, FaultNode::mission, 1.0, 2.0)}));
  m.cycles(150);
  LONGS_EQUAL(10, m.b.ap.mission.setpoint_statistics().bad_crc);
  LONGS_EQUAL(10, m.b.ap.mission.mode_statistics().bad_crc);
  LONGS_EQUAL(20, m.b.nodes.faults().counters().crc_corrupted);
  // 30 frames each; the first good one after the window sees the counter jump by 11 (one skip).
  LONGS_EQUAL(19, m.b.ap.mission.setpoint_statistics().valid);
  LONGS_EQUAL(1, m.b.ap.mission.setpoint_statistics().skipped_counter);
}

TEST(BusFaults, BadCrcOnAFractionIsSeededAndOnAFrameWithoutCrcLosesTheFrame) {
  FaultSpec half = fault(FaultKind::bad_crc, FaultNode::mission, 0.0, 10.0);
  half.fraction = 0.5;
  Monitored a(with_faults({half}));
  Monitored b(with_faults({half}));
  a.cycles(500);
  b.cycles(500);
  const std::uint32_t bad = a.b.ap.mission.setpoint_statistics().bad_crc + a.b.ap.mission.mode_statistics().bad_crc;
  CHECK(bad > 60 && bad < 140);  // 200 frames at p = 0.5: 100 +- 7 (sd)
  LONGS_EQUAL(bad, b.b.ap.mission.setpoint_statistics().bad_crc + b.b.ap.mission.mode_statistics().bad_crc);
  // PRESSURE has no CRC-8: the controller discards what the bus CRC catches; the frame never comes.
  Monitored p(with_faults({fault(FaultKind::bad_crc, FaultNode::pressure, 1.0, 2.0)}));
  p.cycles(150);
  LONGS_EQUAL(50, p.b.nodes.faults().counters().crc_discarded);
  LONGS_EQUAL(100, p.b.ap.pressure.statistics().valid);
  LONGS_EQUAL(0, p.count(kPressureId, 50, 100));
}

// Heartbeats every 50 cycles (1 Hz): t = 0, 1, 2, 3 s. Silence over [0.5 s, 2.5 s) removes the two
// at 1 s and 2 s, and (unless heartbeat_only) the data frames of the window.
TEST(BusFaults, NodeSilenceStopsTheHeartbeatInItsWindowAndTheFramesUnlessHeartbeatOnly) {
  Monitored m(with_faults({fault(FaultKind::node_silence, FaultNode::pressure, 0.5, 2.5)}));
  m.cycles(151);
  LONGS_EQUAL(0, m.count(kPressureHeartbeat, 25, 125));
  LONGS_EQUAL(1, m.count(kPressureHeartbeat, 0, 1));
  LONGS_EQUAL(1, m.count(kPressureHeartbeat, 150, 151));
  LONGS_EQUAL(0, m.count(kPressureId, 25, 125));
  LONGS_EQUAL(4, m.count(0x700 + 0x11, 0, 151));  // the attitude node is not affected

  FaultSpec hb = fault(FaultKind::node_silence, FaultNode::pressure, 0.5, 2.5);
  hb.heartbeat_only = true;
  Monitored h(with_faults({hb}));
  h.cycles(151);
  LONGS_EQUAL(0, h.count(kPressureHeartbeat, 25, 125));
  LONGS_EQUAL(151, h.count(kPressureId, 0, 151));
  LONGS_EQUAL(151, h.b.ap.pressure.statistics().valid);
}

// Bus-off servo over [1 s, 2 s): no feedback, no heartbeat, and its commands go unheard (the plane
// holds the last command it heard), yet the lockstep cycle does not wait for them.
TEST(BusFaults, ABusOffServoNeitherSendsNorHearsAndHoldsItsLastCommand) {
  Monitored m(with_faults({fault(FaultKind::bus_off, FaultNode::stern_servo, 1.0, 2.0)}));
  for (int i = 0; i < 50; ++i) m.cycle(0.05, [](int) {});
  DOUBLES_EQUAL(0.05, m.b.emulator.applied().plane_rad, 1e-4);
  for (int i = 0; i < 50; ++i) m.cycle(-0.1, [](int) {});
  DOUBLES_EQUAL(0.05, m.b.emulator.applied().plane_rad, 1e-4);  // held through the window
  for (int i = 0; i < 2; ++i) m.cycle(-0.1, [](int) {});
  DOUBLES_EQUAL(-0.1, m.b.emulator.applied().plane_rad, 1e-4);  // heard again
  LONGS_EQUAL(0, m.count(kServoStatusId, 50, 100));
  LONGS_EQUAL(0, m.count(kServoHeartbeat, 50, 100));
  LONGS_EQUAL(1, m.count(kServoHeartbeat, 100, 101));
  LONGS_EQUAL(50, m.b.nodes.commands().counters().plane_unheard);
  LONGS_EQUAL(0, m.b.nodes.commands().counters().rpm_unheard);
  LONGS_EQUAL(0, m.b.emulator.counters().command_timeouts);
}

// 1000 frames/s over 1 s is 1000 frames (frame i at 1 + i/1000 s), 20 per cycle; 333.3/s over
// 1.5 s is 500. The ids come from the list, DLC 8.
TEST(BusFaults, AFrameFloodSendsRateTimesDurationFramesFromItsIds) {
  FaultSpec f = fault(FaultKind::frame_flood, FaultNode::none, 1.0, 2.0);
  f.frames_per_s = 1000.0;
  for (std::uint16_t id = 0x600; id < 0x610; ++id) f.ids.push_back(id);
  FaultSpec g = fault(FaultKind::frame_flood, FaultNode::none, 0.5, 2.0);
  g.frames_per_s = 1000.0 / 3.0;
  g.ids = {0x7E0};
  Monitored m(with_faults({f, g}));
  m.cycles(150);
  int flood = 0;
  std::uint32_t ids_seen = 0;
  for (const Seen& s : m.seen) {
    if (s.frame.id >= 0x600 && s.frame.id < 0x610) {
      ++flood;
      ids_seen |= 1U << (s.frame.id - 0x600);
      LONGS_EQUAL(8, s.frame.dlc);
      CHECK(s.cycle >= 50 && s.cycle < 100);
    }
  }
  CHECK(std::abs(flood - 1000) <= 1);
  LONGS_EQUAL(0xFFFF, ids_seen);  // all 16 ids drawn
  CHECK(std::abs(m.count(0x7E0, 0, 150) - 500) <= 1);
  int in_cycle_60 = 0;
  for (const Seen& s : m.seen) in_cycle_60 += s.cycle == 60 && s.frame.id >= 0x600 && s.frame.id < 0x610 ? 1 : 0;
  LONGS_EQUAL(20, in_cycle_60);  // 1000/s x 20 ms
}

TEST(BusFaults, AnEmcyFaultSendsItsCodeAtTheStartAndTheErrorResetAtTheEnd) {
  FaultSpec f = fault(FaultKind::emcy, FaultNode::thruster, 1.0, 2.0);
  f.error_code = 0x4210;
  f.error_register = 0x01;
  Monitored m(with_faults({f}));
  m.cycles(150);
  constexpr std::uint32_t kThrusterEmcy = 0x080 + 0x21;
  LONGS_EQUAL(2, m.count(kThrusterEmcy, 0, 150));
  LONGS_EQUAL(1, m.count(kThrusterEmcy, 50, 51));
  LONGS_EQUAL(1, m.count(kThrusterEmcy, 100, 101));
  for (const Seen& s : m.seen) {
    if (s.frame.id != kThrusterEmcy) continue;
    LONGS_EQUAL(8, s.frame.dlc);
    const bool start = s.cycle == 50;
    LONGS_EQUAL(start ? 0x10 : 0x00, s.frame.data[0]);  // error code, little endian
    LONGS_EQUAL(start ? 0x42 : 0x00, s.frame.data[1]);
    LONGS_EQUAL(start ? 0x01 : 0x00, s.frame.data[2]);  // error register
    for (int i = 3; i < 8; ++i) LONGS_EQUAL(0, s.frame.data[static_cast<std::size_t>(i)]);
  }
}

TEST(BusFaults, MissionSilenceStopsEveryMissionComputerFrame) {
  Monitored m(with_faults({fault(FaultKind::mission_silence, FaultNode::mission, 0.5, 2.5)}));
  m.cycles(151);
  LONGS_EQUAL(0, m.count(can::kMissionSetpoint.cob_id(), 25, 125));
  LONGS_EQUAL(0, m.count(can::kMissionMode.cob_id(), 25, 125));
  LONGS_EQUAL(0, m.count(kMissionHeartbeat, 25, 125));
  LONGS_EQUAL(5, m.count(can::kMissionMode.cob_id(), 0, 25));  // cycles 0, 5, ..., 20
  LONGS_EQUAL(6, m.count(can::kMissionMode.cob_id(), 125, 151));  // 125, ..., 150
}

// Lockstep determinism with faults: the same scenario and seeds give the same frames, bit for bit.
TEST(BusFaults, TheSameFaultsAndSeedGiveIdenticalFrames) {
  FaultSpec noise = fault(FaultKind::noise_burst, FaultNode::pressure, 0.2, 1.5);
  noise.channel = FaultChannel::depth;
  noise.noise_sd = 0.3;
  FaultSpec flood = fault(FaultKind::frame_flood, FaultNode::none, 0.3, 1.2);
  flood.frames_per_s = 700.0;
  for (std::uint16_t id = 0x100; id < 0x180; ++id) flood.ids.push_back(id);
  FaultSpec crc = fault(FaultKind::bad_crc, FaultNode::mission, 0.0, 2.0);
  crc.fraction = 0.3;
  Monitored a(with_faults({noise, flood, crc}));
  Monitored b(with_faults({noise, flood, crc}));
  a.cycles(100, 0.03);
  b.cycles(100, 0.03);
  LONGS_EQUAL(a.seen.size(), b.seen.size());
  CHECK(a.seen.size() > 1000);
  for (std::size_t i = 0; i < a.seen.size(); ++i) {
    LONGS_EQUAL(a.seen[i].frame.id, b.seen[i].frame.id);
    LONGS_EQUAL(a.seen[i].frame.dlc, b.seen[i].frame.dlc);
    CHECK(a.seen[i].frame.data == b.seen[i].frame.data);
  }
  // Another seed for the noise changes the noise, not the flood.
  FaultSpec other = noise;
  other.seed = 99;
  Monitored c(with_faults({other, flood, crc}));
  c.cycles(100, 0.03);
  int pressure_differs = 0;
  for (std::size_t i = 0; i < a.seen.size() && i < c.seen.size(); ++i) {
    if (a.seen[i].frame.id == kPressureId && c.seen[i].frame.id == kPressureId) {
      pressure_differs += a.seen[i].frame.data != c.seen[i].frame.data ? 1 : 0;
    }
  }
  CHECK(pressure_differs > 50);
}

// The emulated mission computer against the scripted autopilot's AUTOPILOT_STATUS: the status of
// cycle k is read before the frames of cycle k+1 go out, and mission frames go every 5th cycle.
// Cycles 0..9 report IDLE, 10..19 ARMED, 20..29 DEPTH, 30.. ABORT (its own decision).
TEST(BusFaults, TheMissionComputerArmsFliesAndStandsDownAfterTheAutopilotsAbort) {
  Monitored m(with_faults({}));
  std::vector<std::pair<int, hal::ModeRequestCode>> requests;
  std::uint32_t last_valid = 0;
  for (int i = 0; i < 50; ++i) {
    const hal::AutopilotMode mode = i < 10 ? hal::AutopilotMode::kIdle
                                 : i < 20 ? hal::AutopilotMode::kArmed
                                 : i < 30 ? hal::AutopilotMode::kDepth
                                          : hal::AutopilotMode::kAbort;
    m.cycle(
        0.0,
        [&](int k) {
          if (m.b.ap.mission.mode_statistics().valid != last_valid) {
            last_valid = m.b.ap.mission.mode_statistics().valid;
            requests.emplace_back(k, m.b.ap.mission.mode_request().mode);
          }
        },
        mode);
  }
  using R = hal::ModeRequestCode;
  // Cycle 0: nothing heard yet; 5: IDLE (cycle 4); 10: IDLE (9); 15: ARMED; 20: ARMED (19);
  // 25: DEPTH; 30: DEPTH (29); 35 on: ABORT -> none.
  const std::vector<std::pair<int, R>> expected{{0, R::kArm},    {5, R::kArm},    {10, R::kArm},  {15, R::kDepth},
                                                {20, R::kDepth}, {25, R::kDepth}, {30, R::kDepth}, {35, R::kNone},
                                                {40, R::kNone},  {45, R::kNone}};
  LONGS_EQUAL(expected.size(), requests.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    LONGS_EQUAL(expected[i].first, requests[i].first);
    LONGS_EQUAL(static_cast<int>(expected[i].second), static_cast<int>(requests[i].second));
  }
  CHECK(m.b.nodes.mission().stood_down());
  LONGS_EQUAL(49, m.b.nodes.counters().status_frames);  // the 50th is read with the next SYNC
}
