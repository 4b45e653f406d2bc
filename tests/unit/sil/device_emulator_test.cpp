#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>

#include "devices/bus_devices.hpp"
#include "devices/lockstep_emulator.hpp"
#include "divepilot/hal/can/crc8.hpp"
#include "divepilot/hal/can/message_set.hpp"
#include "emulator_bench.hpp"
#include "safety/health_monitor.hpp"

#include <CppUTest/TestHarness.h>

// The device emulators of divepilot-sim against a scripted autopilot on the memory bus.

using namespace divepilot;
using namespace divepilot::sil;
using namespace divepilot::sil::test;
using devices::Device;
using devices::SyncWait;
namespace can = divepilot::hal::can;

namespace {

constexpr double kG = 9.80665;

double depth_from_pressure(const Scenario& s, double p) {
  return (p - s.sensors.depth.assumed_atmosphere_Pa) / (s.sensors.depth.assumed_density_kg_m3 * kG);
}

}  // namespace

TEST_GROUP(DeviceEmulator){};

TEST(DeviceEmulator, EverySyncIsAnsweredWithEverySensorFrame) {
  EmulatorBench b;
  for (int k = 0; k < 20; ++k) {
    b.sync();
    CHECK(b.emulator.answer_sync(std::chrono::milliseconds{1}) == SyncWait::kAnswered);
    b.collect();
    CHECK_TEXT(b.ap.cycle_complete(), "a sensor frame did not come");
    LONGS_EQUAL(0, b.ap.missing_this_cycle());
    b.send_plane(0.0);
    b.send_rpm(1500.0);
    b.emulator.complete_cycle();
    b.ap_clock.advance_by(std::chrono::milliseconds{20});
  }
  LONGS_EQUAL(20, b.emulator.step());
  // Every frame passed the autopilot's checks (counters, ranges, status): none rejected.
  LONGS_EQUAL(0, b.ap.pressure.statistics().rejected());
  LONGS_EQUAL(0, b.ap.attitude.statistics().rejected());
  LONGS_EQUAL(0, b.ap.stern_servo.statistics().rejected());
  LONGS_EQUAL(0, b.ap.thruster.statistics().rejected());
  LONGS_EQUAL(0, b.ap.speed_log.statistics().rejected());
  LONGS_EQUAL(20, b.ap.pressure.statistics().valid);
  LONGS_EQUAL(20, b.ap.speed_log.statistics().valid);
}

TEST(DeviceEmulator, FramesDecodeBackToTheSensorOutputsOfTheSimulation) {
  EmulatorBench b;
  for (int k = 0; k < 30; ++k) b.cycle(0.05, 1500.0);  // plane down: depth, pitch, rate all move
  b.sync();
  (void)b.emulator.answer_sync(std::chrono::milliseconds{1});
  b.collect();
  const SensorSuite& s = b.sim.sensors();
  // Pressure carries 1 Pa steps: 1 / (1025 · 9.81) = 0.1 mm of depth.
  DOUBLES_EQUAL(s.depth().reading().value, depth_from_pressure(b.scenario, b.ap.pressure.latest().pressure_pa), 1.1e-4);
  CHECK(b.sim.truth().depth_m > 5.0);  // it did dive: the comparison is not at a trivial point
  DOUBLES_EQUAL(s.pitch().value, b.ap.attitude.latest().pitch_rad, 0.5e-4);
  DOUBLES_EQUAL(s.pitch_rate().reading().value, b.ap.attitude.latest().pitch_rate_rad_s, 0.5e-4);
  CHECK(std::fabs(b.ap.attitude.latest().pitch_rate_rad_s) > 1e-3);
  DOUBLES_EQUAL(s.plane().value, b.ap.stern_servo.feedback().angle_rad, 0.5e-4);
  DOUBLES_EQUAL(s.rpm().value, b.ap.thruster.feedback().speed_rpm, 0.5);
  // Echo sounders: seabed at 40 m under a vehicle near 5 m, both with a lock.
  DOUBLES_EQUAL(s.echo(kEchoDown).reading().value, b.ap.echo_down.latest().range_m, 0.5e-2);
  DOUBLES_EQUAL(s.echo(kEchoAhead).reading().value, b.ap.echo_ahead.latest().range_m, 0.5e-2);
  CHECK(b.ap.echo_down.latest().quality_percent > 0.0);
  // Speed log: the speed through the water, in 1 mm/s steps, near the 1.55 m/s of 1500 rpm.
  DOUBLES_EQUAL(s.speed().value, b.ap.speed_log.latest().speed_m_s, 0.5e-3);
  CHECK(b.ap.speed_log.latest().speed_m_s > 1.0);
  // Stamped with the autopilot's clock at delivery: the lockstep time of this cycle.
  CHECK(b.ap.pressure.latest().stamp == b.ap_clock.now());
}

// Which beam each echo-sounder frame carries, against the simulator's geometry: the sounder's beam
// is tilted forward of body-down by its beam angle and pitched with the vehicle, nose up positive
// (physics/echo_sounder.hpp), so over a flat seabed the range is altitude / cos(beam angle + pitch).
// Flat seabed at 40 m, the vehicle at 10 m (altitude 30 m), pitched +-0.1 rad, noise-free sounders:
// the frame with COB-ID 0x1B0 must carry the straight-down beam's 30 / cos(theta) (30.150 m), the
// one with 0x1B1 the 30 deg beam's 30 / cos(30 deg + theta) (36.956 m nose up, 32.909 m nose down),
// to the frames' 1 cm resolution (+-5 mm). The ranges are read from the raw bytes (bytes 0-1,
// little-endian, 0.01 m), so the check does not rest on the names it is there to check.
TEST(DeviceEmulator, EachEchoSounderFrameCarriesTheBeamItIsNamedFor) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  constexpr double kSeabed_m = 40.0;
  for (const double theta : {0.1, -0.1}) {
    Scenario s = load_scenario(sil_path(kClosedLoopScenario));
    // The shipped scenario's beams (the loader's defaults): down 0 deg, ahead 30 deg.
    DOUBLES_EQUAL(0.0, s.sensors.echo[kEchoDown].beam_angle_rad, 0.0);
    DOUBLES_EQUAL(30.0 * kDeg, s.sensors.echo[kEchoAhead].beam_angle_rad, 1e-15);
    s.seabed = Seabed({{-1000.0, kSeabed_m}, {1000.0, kSeabed_m}});
    s.initial_state[state_index::z] = 10.0;
    s.initial_state[state_index::theta] = theta;
    for (EchoSounderConfig& e : s.sensors.echo) e.channel = SensorChannelConfig{};  // exact, every step
    EmulatorBench b(std::move(s));
    const std::array<hal::CanFilter, 2> ids{hal::CanFilter{0x1B0, hal::CanFrame::kStandardIdMask},
                                            hal::CanFilter{0x1B1, hal::CanFrame::kStandardIdMask}};
    hal::memory::MemoryCanPort listener(b.bus, b.ap_clock, ids);
    CHECK(listener.attached());
    b.sync();
    CHECK(b.emulator.answer_sync(std::chrono::milliseconds{1}) == SyncWait::kAnswered);
    b.collect();

    std::map<std::uint32_t, double> range_m;
    hal::CanFrame f{};
    while (listener.receive(f, b.ap_clock.now()) == hal::ReceiveStatus::kFrame) {
      range_m[f.id] = 0.01 * static_cast<double>(f.data[0] | (f.data[1] << 8U));
    }
    LONGS_EQUAL(2, range_m.size());
    const double altitude = kSeabed_m - b.sim.truth().depth_m;
    DOUBLES_EQUAL(30.0, altitude, 1e-12);
    DOUBLES_EQUAL(theta, b.sim.truth().pitch_rad, 1e-12);
    const double down = altitude / std::cos(theta);
    const double ahead = altitude / std::cos(30.0 * kDeg + theta);
    DOUBLES_EQUAL(down, range_m[0x1B0], 0.005 + 1e-9);
    DOUBLES_EQUAL(ahead, range_m[0x1B1], 0.005 + 1e-9);
    // The names say the same: ECHO_SOUNDER_DOWN is 0x1B0, ECHO_SOUNDER_AHEAD 0x1B1, and the
    // autopilot's drivers of those names decode these ranges.
    UNSIGNED_LONGS_EQUAL(0x1B0, can::kEchoSounderDown.cob_id());
    UNSIGNED_LONGS_EQUAL(0x1B1, can::kEchoSounderAhead.cob_id());
    DOUBLES_EQUAL(down, b.ap.echo_down.latest().range_m, 0.005 + 1e-9);
    DOUBLES_EQUAL(ahead, b.ap.echo_ahead.latest().range_m, 0.005 + 1e-9);
  }
}

// The altitude the autopilot's health monitor makes of the beam ahead alone (r cos(beam angle +
// pitch), safety/health_monitor.cpp), flown: the simulated REMUS 100 over a flat seabed at 30 m,
// from 10 m, 40 s of plane +-0.1 rad (nose down, then up, then down), the down sounder left out
// (its frames are not given to the monitor), noise-free sounders and attitude. Every cycle:
//  - the simulator's exact slant range times cos(30 deg + theta) is the true altitude to 1e-9 m;
//  - the monitor's altitude, from the frames as the autopilot decodes them, is the true altitude to
//    7.5 mm: the range's 1 cm steps (+-5 mm) plus the pitch's 1e-4 rad steps (+-0.5e-4 rad, times
//    r sin(30 deg + theta) < 50 m: +-2.5 mm).
// Both pitch signs are flown (beyond +-0.1 rad); the other sign convention, cos(30 deg - theta),
// would be metres off there. Seen: pitch -0.80 .. +0.71 rad, altitude 11.2 .. 20.4 m, worst 1.2e-14 m
// exact and 5.0 mm through the frames; cos(30 deg - theta) 29 m off at worst.
TEST(DeviceEmulator, TheBeamAheadTimesCosOfBeamAngleAndPitchIsTheAltitudeInFlight) {
  constexpr double kBeam = 30.0 * 3.14159265358979323846 / 180.0;
  constexpr double kSeabed_m = 30.0;
  Scenario s = load_scenario(sil_path(kClosedLoopScenario));
  DOUBLES_EQUAL(kBeam, s.sensors.echo[kEchoAhead].beam_angle_rad, 1e-15);
  s.seabed = Seabed({{-1000.0, kSeabed_m}, {1000.0, kSeabed_m}});
  s.initial_state[state_index::z] = 10.0;
  for (EchoSounderConfig& e : s.sensors.echo) e.channel = SensorChannelConfig{};
  s.sensors.pitch = SensorChannelConfig{};
  EmulatorBench b(std::move(s));

  safety::HealthConfig cfg = safety::HealthMonitor::default_config();
  DOUBLES_EQUAL(kBeam, cfg.echo_ahead_beam_angle_rad, 1e-15);  // the configuration's default agrees
  safety::HealthMonitor hm;
  hm.init(cfg, 1025.0, 101325.0, kG);
  autopilot::Inputs in{};
  const safety::CoreObservations obs{};

  double min_pitch = 0.0, max_pitch = 0.0, worst_exact = 0.0, worst_monitor = 0.0, worst_other_sign = 0.0;
  double min_altitude = kSeabed_m, max_altitude = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.02 * k;
    b.sync();
    CHECK(b.emulator.answer_sync(std::chrono::milliseconds{1}) == SyncWait::kAnswered);
    b.collect();
    const double altitude = kSeabed_m - b.sim.truth().depth_m;
    const double theta = b.sim.truth().pitch_rad;
    const double r_exact = b.sim.sensors().echo(kEchoAhead).true_range_m();
    CHECK_TEXT(r_exact > 0.0, "the beam ahead has a return");
    worst_exact = std::fmax(worst_exact, std::fabs(r_exact * std::cos(kBeam + theta) - altitude));
    worst_other_sign = std::fmax(worst_other_sign, std::fabs(r_exact * std::cos(kBeam - theta) - altitude));

    in.time_s = t;
    in.attitude = {b.ap.attitude.latest().pitch_rad, b.ap.attitude.latest().pitch_rate_rad_s, t};
    in.echo_ahead = {b.ap.echo_ahead.latest().range_m, b.ap.echo_ahead.latest().quality_percent, t};
    const safety::HealthReport& r = hm.update(in, obs);
    CHECK_TEXT(r.attitude_valid, "the pitch is valid");
    CHECK_TEXT(r.altitude_valid, "an altitude from the beam ahead");
    worst_monitor = std::fmax(worst_monitor, std::fabs(r.altitude_m - altitude));
    min_pitch = std::fmin(min_pitch, theta);
    max_pitch = std::fmax(max_pitch, theta);
    min_altitude = std::fmin(min_altitude, altitude);
    max_altitude = std::fmax(max_altitude, altitude);

    b.send_plane(k < 500 || k >= 1500 ? 0.1 : -0.1);  // +delta: nose down
    b.send_rpm(1500.0);
    b.emulator.complete_cycle();
    b.ap_clock.advance_by(std::chrono::milliseconds{20});
  }
  std::printf("\n  beam ahead in flight: pitch %.3f .. %.3f rad, altitude %.2f .. %.2f m; |r cos(a + theta) - altitude| "
              "<= %.2g m exact, %.2g m through the frames and the monitor; cos(a - theta): %.2f m\n",
              min_pitch, max_pitch, min_altitude, max_altitude, worst_exact, worst_monitor, worst_other_sign);
  CHECK(min_pitch < -0.1);
  CHECK(max_pitch > 0.1);
  CHECK(worst_exact < 1e-9);
  CHECK(worst_monitor < 0.0075);
  CHECK(worst_other_sign > 1.0);
}

TEST(DeviceEmulator, CommandsAreAppliedToTheSimulation) {
  EmulatorBench b;
  b.cycle(0.1, 1200.0);
  DOUBLES_EQUAL(0.1, b.emulator.applied().plane_rad, 1e-4);
  DOUBLES_EQUAL(1200.0, b.emulator.applied().rpm, 0.5);
  // The servo moved towards 0.1 rad over one step (lag 0.1 s, rate 60 deg/s: 0.02 rad in 20 ms).
  CHECK(b.sim.plane_rad() > 0.005);
  CHECK(b.sim.rpm() < 1500.0);  // the thruster slows towards 1200
  LONGS_EQUAL(1, b.nodes.commands().counters().plane_applied);
  LONGS_EQUAL(0, b.nodes.commands().counters().plane_missing);
}

TEST(DeviceEmulator, AMissingCommandHoldsTheLastOneAndIsCounted) {
  EmulatorBench b;
  b.cycle(0.1, 1400.0);
  b.sync();
  (void)b.emulator.answer_sync(std::chrono::milliseconds{1});
  b.collect();
  b.send_rpm(1300.0);  // no plane command this cycle
  b.emulator.complete_cycle();
  DOUBLES_EQUAL(0.1, b.emulator.applied().plane_rad, 1e-4);  // held
  DOUBLES_EQUAL(1300.0, b.emulator.applied().rpm, 0.5);     // the one that came is applied
  LONGS_EQUAL(1, b.nodes.commands().counters().plane_missing);
  LONGS_EQUAL(0, b.nodes.commands().counters().rpm_missing);
  LONGS_EQUAL(1, b.emulator.counters().command_timeouts);
}

TEST(DeviceEmulator, ACorruptedCommandIsRejectedLikeTheRealServoWould) {
  EmulatorBench b;
  b.cycle(0.1, 1500.0);
  b.sync();
  (void)b.emulator.answer_sync(std::chrono::milliseconds{1});
  b.collect();
  hal::CanFrame f{};
  (void)b.ap.stern_servo.encode(hal::SternServoCommand{{}, -0.2}, f);
  f.data[0] ^= 0x01U;  // one bit flipped on the wire: the CRC no longer matches
  b.ap_port.send(f);
  b.send_rpm(1500.0);
  b.emulator.complete_cycle();
  DOUBLES_EQUAL(0.1, b.emulator.applied().plane_rad, 1e-4);
  LONGS_EQUAL(1, b.nodes.commands().counters().plane_rejected);
  LONGS_EQUAL(1, b.nodes.commands().plane_statistics().bad_crc);
  LONGS_EQUAL(0, b.emulator.counters().command_timeouts);  // it answered: no wait for the bound
}

TEST(DeviceEmulator, NoSyncTimesOutAndAStoppedAutopilotIsRecognised) {
  EmulatorBench b;
  CHECK(b.emulator.answer_sync(std::chrono::milliseconds{1}) == SyncWait::kTimeout);
  b.ap_port.send(hal::drivers::heartbeat_frame(can::Node::kAutopilot, hal::drivers::NmtState::kStopped));
  CHECK(b.emulator.answer_sync(std::chrono::milliseconds{1}) == SyncWait::kAutopilotStopped);
  // An operational heartbeat is not a stop.
  b.ap_port.send(hal::drivers::heartbeat_frame(can::Node::kAutopilot, hal::drivers::NmtState::kOperational));
  CHECK(b.emulator.answer_sync(std::chrono::milliseconds{1}) == SyncWait::kTimeout);
}

TEST(DeviceEmulator, ASyncWhileWaitingForCommandsEndsTheCycleAndIsAnsweredNext) {
  EmulatorBench b;
  b.sync();
  (void)b.emulator.answer_sync(std::chrono::milliseconds{1});
  b.collect();
  b.sync();  // the autopilot gave up on this cycle and moved on without commands
  b.emulator.complete_cycle();
  LONGS_EQUAL(1, b.emulator.counters().early_syncs);
  LONGS_EQUAL(1, b.nodes.commands().counters().plane_missing);
  // The next answer needs no wait: the SYNC is already in.
  CHECK(b.emulator.answer_sync(std::chrono::milliseconds{1}) == SyncWait::kAnswered);
  b.collect();
  CHECK(b.ap.cycle_complete());
  LONGS_EQUAL(0, b.nodes.counters().sync_gaps);
}

TEST(DeviceEmulator, LeftOutDevicesSendNothing) {
  devices::DeviceSet set = devices::DeviceSet::all();
  set.remove(Device::kPressure);
  EmulatorBench b(kClosedLoopScenario, set);
  b.cycle(0.0, 1500.0);
  CHECK_FALSE(b.ap.pressure.has_value());
  LONGS_EQUAL(1U << static_cast<unsigned>(hal::drivers::AutopilotDevices::Device::kPressure), b.ap.missing_this_cycle());
}

TEST_GROUP(MissionComputerEmulator){};

TEST(MissionComputerEmulator, PlaysTheScenarioSetpointsAtTenHertz) {
  EmulatorBench b;  // mission: 5 m from t = 0, 15 m from t = 5 s
  std::map<int, double> depth_at_cycle;
  std::uint32_t last_valid = 0;
  for (int k = 0; k < 300; ++k) {  // 6 s
    b.cycle(0.0, 1500.0);
    const std::uint32_t valid = b.ap.mission.setpoint_statistics().valid;
    if (valid != last_valid) depth_at_cycle[k] = b.ap.mission.setpoints().depth_m;
    last_valid = valid;
  }
  LONGS_EQUAL(60, static_cast<long>(depth_at_cycle.size()));  // 10 Hz over 6 s
  for (const auto& [k, depth] : depth_at_cycle) {
    LONGS_EQUAL(0, k % 5);  // every fifth cycle, from cycle 0
    DOUBLES_EQUAL(k < 250 ? 5.0 : 15.0, depth, 1e-9);
  }
  DOUBLES_EQUAL(1.5, b.ap.mission.setpoints().speed_m_s, 1e-9);
  CHECK(b.ap.mission.has_mode_request());
  // This scripted autopilot never sends AUTOPILOT_STATUS: the mission computer keeps asking to arm
  // (bus_faults_test.cpp has the whole arming exchange).
  CHECK(b.ap.mission.mode_request().mode == hal::ModeRequestCode::kArm);
  LONGS_EQUAL(60, b.ap.mission.mode_statistics().valid);
  LONGS_EQUAL(0, b.ap.mission.setpoint_statistics().rejected());  // alive counter + CRC right
}

TEST(MissionComputerEmulator, EveryEmulatedNodeSendsAHeartbeatEverySecond) {
  EmulatorBench b;
  const std::array<hal::CanFilter, 1> heartbeats{{{0x700U, 0x780U}}};
  hal::memory::MemoryCanPort monitor(b.bus, b.ap_clock, heartbeats);
  for (int k = 0; k < 150; ++k) b.cycle(0.0, 1500.0);  // 3 s: heartbeats at cycles 0, 50, 100
  std::map<std::uint32_t, int> count;
  hal::CanFrame f{};
  while (monitor.receive(f, b.ap_clock.now()) == hal::ReceiveStatus::kFrame) {
    ++count[f.id];
    LONGS_EQUAL(5, f.data[0]);  // operational
  }
  LONGS_EQUAL(8, static_cast<long>(count.size()));
  for (std::uint32_t id : {0x710U, 0x711U, 0x712U, 0x720U, 0x721U, 0x730U, 0x731U, 0x740U}) LONGS_EQUAL(3, count[id]);
}
