#include "physics/scenario.hpp"
#include "physics/simulation.hpp"
#include "remus100_fixture.hpp"

#include "allocation_scope.hpp"

#include <CppUTest/TestHarness.h>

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
  divepilot::test::AllocationScope allocations;
  for (int k = 0; k < 500; ++k) sim.step(Commands{0.02, 1500.0});
  allocations.stop();
  LONGS_EQUAL(0, allocations.count());
  // Sanity: the accountant does see an allocation made while installed.
  divepilot::test::AllocationScope probe_scope;
  int* probe = new int(3);
  delete probe;  // freed through the allocator that made it
  probe_scope.stop();
  LONGS_EQUAL(1, probe_scope.count());
}

// The physical faults are set on the actuators each step without allocating.
TEST(SimulationAllocation, StepWithActuatorFaultsAllocatesNothing) {
  Scenario s = load_scenario(sil_path("scenarios/waves-remus100.toml"));
  for (FaultKind k : {FaultKind::servo_jam, FaultKind::servo_slow, FaultKind::thruster_loss}) {
    FaultSpec f;
    f.kind = k;
    f.start_s = 2.0;
    f.end_s = 6.0;
    f.factor = 4.0;
    s.faults.push_back(f);
  }
  Simulation sim(s);
  sim.step(Commands{0.02, 1500.0});
  divepilot::test::AllocationScope allocations;
  for (int k = 0; k < 500; ++k) sim.step(Commands{0.02, 1500.0});
  allocations.stop();
  LONGS_EQUAL(0, allocations.count());
  CHECK_FALSE(sim.thruster().lost());  // t = 10 s: the window is over
}
