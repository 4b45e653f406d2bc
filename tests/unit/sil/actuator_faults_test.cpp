#include <cmath>

#include "physics/actuator_faults.hpp"
#include "physics/scenario.hpp"
#include "physics/simulation.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

// The physical faults in the Simulation: numbers from the actuator models' own equations.

using namespace divepilot::sil;
using namespace divepilot::sil::test;

namespace {

FaultSpec fault(FaultKind k, double start_s, double end_s) {
  FaultSpec f;
  f.kind = k;
  f.start_s = start_s;
  f.end_s = end_s;
  return f;
}

Scenario scenario_with(const FaultSpec& f) {
  Scenario s = load_scenario(sil_path("scenarios/remus100-5-to-15m.toml"));
  s.faults.push_back(f);
  return s;
}

}  // namespace

TEST_GROUP(ActuatorFaults){};

// Jammed from t = 1 s (step 50) to 3 s: commanded to 0.2 rad, the plane stays at its 1 s angle to
// 1e-12, and moves again after.
TEST(ActuatorFaults, AJammedPlaneStaysAtItsStartAngleWhileCommandedElsewhere) {
  Simulation sim(scenario_with(fault(FaultKind::servo_jam, 1.0, 3.0)));
  for (int k = 0; k < 50; ++k) sim.step(Commands{-0.1, 1500.0});
  const double at_start = sim.plane_rad();
  CHECK(at_start < -0.09);  // it had reached the first command (lag 0.1 s)
  for (int k = 0; k < 100; ++k) {
    sim.step(Commands{0.2, 1500.0});
    DOUBLES_EQUAL(at_start, sim.plane_rad(), 1e-12);
    // The feedback sensor samples the true (jammed) angle; 1 mrad quantum in this scenario.
    DOUBLES_EQUAL(at_start, sim.sensors().plane().value, 0.5e-3 + 1e-12);
  }
  sim.step(Commands{0.2, 1500.0});  // t = 3 s: free again
  CHECK(sim.plane_rad() > at_start + 0.01);
}

// Rate limit 60 deg/s divided by 20: 3 deg/s = 0.05236 rad/s, so 20 ms moves 1.047 mrad.
TEST(ActuatorFaults, ASlowServoMovesAtTheRateDividedByTheFactor) {
  FaultSpec f = fault(FaultKind::servo_slow, 0.0, kFaultForever);
  f.factor = 20.0;
  const Scenario s = scenario_with(f);
  Simulation sim(s);
  const double p0 = sim.plane_rad();
  sim.step(Commands{0.2, 1500.0});
  DOUBLES_EQUAL(s.servo.rate_limit_rad_per_s / 20.0, sim.servo().rate_limit_rad_s(), 1e-15);
  DOUBLES_EQUAL(60.0 * 3.141592653589793 / 180.0 / 20.0 * 0.02, sim.plane_rad() - p0, 1e-6);
  DOUBLES_EQUAL(s.servo.rate_limit_rad_per_s / 20.0 * 0.02, sim.plane_rad() - p0, 1e-12);
}

// No torque from t = 2 s: N(t) = N(2 s) e^-(t - 2)/T with T = 1 s, to 1e-9 rpm, whatever the command.
TEST(ActuatorFaults, ALostThrusterSpinsDownWithItsTimeConstant) {
  const Scenario s = scenario_with(fault(FaultKind::thruster_loss, 2.0, kFaultForever));
  Simulation sim(s);
  for (int k = 0; k < 100; ++k) sim.step(Commands{0.0, 1500.0});
  const double n0 = sim.rpm();
  CHECK(n0 > 1400.0);
  for (int k = 1; k <= 250; ++k) {
    sim.step(Commands{0.0, 1500.0});
    const double t = k * 0.02;
    DOUBLES_EQUAL(n0 * std::exp(-t / s.thruster.time_constant_s), sim.rpm(), 1e-9);
  }
  CHECK(sim.thruster().lost());
}

TEST(ActuatorFaults, OnlyThePhysicalKindsAreKept) {
  FaultSchedule sch;
  sch.push_back(fault(FaultKind::sensor_dropout, 0.0, 1.0));
  sch.push_back(fault(FaultKind::servo_jam, 0.0, 1.0));
  CHECK_FALSE(ActuatorFaults(sch).empty());
  sch.pop_back();
  CHECK(ActuatorFaults(sch).empty());
}
