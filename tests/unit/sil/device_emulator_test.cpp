#include <cmath>
#include <cstdint>
#include <map>

#include "devices/bus_devices.hpp"
#include "devices/lockstep_emulator.hpp"
#include "divepilot/hal/can/crc8.hpp"
#include "divepilot/hal/can/message_set.hpp"
#include "emulator_bench.hpp"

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
