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
