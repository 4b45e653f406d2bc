#include <chrono>

#include "devices/realtime_emulator.hpp"
#include "emulator_bench.hpp"

#include <CppUTest/TestHarness.h>

// Real-time mode of the emulators: SYNC only triggers the sensor frames; commands are latched
// whenever they come and act from the next integration step. (No timing is asserted: the periods
// here are 1 ms of wall time only so that the test does not wait.)

using namespace divepilot;
using namespace divepilot::sil;
using namespace divepilot::sil::test;
using devices::PeriodResult;

TEST_GROUP(RealtimeEmulator){};

TEST(RealtimeEmulator, SyncTriggersTheSensorFramesAndLatchedCommandsAreApplied) {
  EmulatorBench b;
  devices::RealtimeEmulator rt(b.sim, b.nodes, b.sim_port, b.wall);
  CHECK_FALSE(rt.wait_for_first_sync(b.wall.now() + std::chrono::milliseconds{1}));  // nobody there yet
  b.sync();
  CHECK(rt.wait_for_first_sync(b.wall.now() + std::chrono::milliseconds{1}));
  b.collect();
  CHECK(b.ap.cycle_complete());
  b.send_plane(-0.1);
  b.send_rpm(1400.0);
  CHECK(rt.run_period(b.wall.now() + std::chrono::milliseconds{1}) == PeriodResult::kOk);
  LONGS_EQUAL(1, rt.step());
  DOUBLES_EQUAL(-0.1, rt.applied().plane_rad, 1e-4);
  DOUBLES_EQUAL(1400.0, rt.applied().rpm, 0.5);
  CHECK(b.sim.plane_rad() < 0.0);
  // A period without SYNC integrates anyway (the wall clock drives it), holding the commands.
  CHECK(rt.run_period(b.wall.now() + std::chrono::milliseconds{1}) == PeriodResult::kOk);
  LONGS_EQUAL(2, rt.step());
  DOUBLES_EQUAL(0.04, b.sim.time_s(), 1e-12);
  // The next SYNC closes the first cycle, which had both commands: nothing counted missing.
  b.sync();
  CHECK(rt.run_period(b.wall.now() + std::chrono::milliseconds{1}) == PeriodResult::kOk);
  LONGS_EQUAL(0, b.nodes.commands().counters().plane_missing);
  b.ap_port.send(hal::drivers::heartbeat_frame(hal::can::Node::kAutopilot, hal::drivers::NmtState::kStopped));
  CHECK(rt.run_period(b.wall.now() + std::chrono::milliseconds{1}) == PeriodResult::kAutopilotStopped);
}
