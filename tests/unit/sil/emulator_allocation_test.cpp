#include "emulator_bench.hpp"

#include <CppUTest/TestHarness.h>
#include <CppUTest/TestMemoryAllocator.h>

using namespace divepilot::sil;
using namespace divepilot::sil::test;

TEST_GROUP(EmulatorAllocation){};

// After start-up a lockstep cycle of the emulators (answer SYNC with 6 sensor frames, mission and
// heartbeat frames when due, receive and check the commands, integrate) allocates nothing.
TEST(EmulatorAllocation, ALockstepCycleAllocatesNothing) {
  EmulatorBench b;
  b.cycle(0.02, 1500.0);
  MemoryAccountant accountant;
  TestMemoryAllocator* const original_new = getCurrentNewAllocator();
  TestMemoryAllocator* const original_array = getCurrentNewArrayAllocator();
  TestMemoryAllocator* const original_malloc = getCurrentMallocAllocator();
  AccountingTestMemoryAllocator count_new(accountant, original_new);
  AccountingTestMemoryAllocator count_array(accountant, original_array);
  AccountingTestMemoryAllocator count_malloc(accountant, original_malloc);
  setCurrentNewAllocator(&count_new);
  setCurrentNewArrayAllocator(&count_array);
  setCurrentMallocAllocator(&count_malloc);
  for (int k = 0; k < 300; ++k) b.cycle(0.02, 1500.0);  // 6 s: mission and heartbeat frames included
  setCurrentNewAllocator(original_new);
  setCurrentNewArrayAllocator(original_array);
  setCurrentMallocAllocator(original_malloc);
  LONGS_EQUAL(0, accountant.totalAllocations());
  LONGS_EQUAL(301, b.emulator.step());
}
