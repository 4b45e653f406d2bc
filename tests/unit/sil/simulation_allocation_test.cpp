#include "physics/scenario.hpp"
#include "physics/simulation.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>
#include <CppUTest/TestMemoryAllocator.h>

using namespace divepilot::sil;
using namespace divepilot::sil::test;

TEST_GROUP(SimulationAllocation){};

// Everything is allocated at load: 500 steps with waves (30 components), current, perturbation
// and all sensors make no new/new[]/malloc call. CppUTest routes all three through its
// allocators, so an accounting allocator sees every one.
TEST(SimulationAllocation, StepAllocatesNothing) {
  const Scenario s = load_scenario(sil_path("scenarios/waves-remus100.toml"));
  Simulation sim(s);
  sim.step(Commands{0.02, 1500.0});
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
  for (int k = 0; k < 500; ++k) sim.step(Commands{0.02, 1500.0});
  setCurrentNewAllocator(original_new);
  setCurrentNewArrayAllocator(original_array);
  setCurrentMallocAllocator(original_malloc);
  LONGS_EQUAL(0, accountant.totalAllocations());
  // Sanity: the accountant does see an allocation made while installed.
  setCurrentNewAllocator(&count_new);
  int* probe = new int(3);
  setCurrentNewAllocator(original_new);
  LONGS_EQUAL(1, accountant.totalAllocations());
  setCurrentNewAllocator(&count_new);
  delete probe;
  setCurrentNewAllocator(original_new);
}
