#include "emulator_bench.hpp"

#include "allocation_scope.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;
using namespace divepilot::sil::test;

TEST_GROUP(EmulatorAllocation){};

// After start-up a lockstep cycle of the emulators (answer SYNC with 6 sensor frames, mission and
// heartbeat frames when due, receive and check the commands, integrate) allocates nothing.
TEST(EmulatorAllocation, ALockstepCycleAllocatesNothing) {
  EmulatorBench b;
  b.cycle(0.02, 1500.0);
  divepilot::test::AllocationScope allocations;
  for (int k = 0; k < 300; ++k) b.cycle(0.02, 1500.0);  // 6 s: mission and heartbeat frames included
  allocations.stop();
  LONGS_EQUAL(0, allocations.count());
  LONGS_EQUAL(301, b.emulator.step());
}

// With faults acting (noise, a stuck sensor, a flood, bad CRCs on a fraction, an EMCY, a bus-off
// servo and a jammed plane), a lockstep cycle still allocates nothing.
TEST(EmulatorAllocation, ALockstepCycleWithFaultsAllocatesNothing) {
  Scenario s = load_scenario(sil_path(kClosedLoopScenario));
  auto add = [&](FaultKind k, FaultNode n) -> FaultSpec& {
    FaultSpec f;
    f.kind = k;
    f.node = n;
    f.start_s = 0.5;
    f.end_s = 5.0;
    f.seed = 5;
    s.faults.push_back(f);
    return s.faults.back();
  };
  add(FaultKind::noise_burst, FaultNode::attitude).channel = FaultChannel::pitch_rate;
  s.faults.back().noise_sd = 0.01;
  add(FaultKind::stuck_value, FaultNode::pressure);
  FaultSpec& flood = add(FaultKind::frame_flood, FaultNode::none);
  flood.frames_per_s = 500.0;
  flood.ids = {0x600, 0x601};
  add(FaultKind::bad_crc, FaultNode::mission).fraction = 0.5;
  add(FaultKind::emcy, FaultNode::thruster).error_code = 0x4210;
  add(FaultKind::bus_off, FaultNode::stern_servo);
  add(FaultKind::servo_jam, FaultNode::stern_servo);
  add(FaultKind::nan_payload, FaultNode::echo_down).channel = FaultChannel::range;
  EmulatorBench b(s);
  b.cycle(0.02, 1500.0);
  divepilot::test::AllocationScope allocations;
  for (int k = 0; k < 300; ++k) {
    b.cycle(0.02, 1500.0);
    b.collect();  // the flood's frames, so the autopilot's queue never overflows
  }
  allocations.stop();
  LONGS_EQUAL(0, allocations.count());
  CHECK(b.nodes.faults().counters().flood_frames > 2000);
}
