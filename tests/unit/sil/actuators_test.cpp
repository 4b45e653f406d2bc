#include <cmath>

#include "control/actuator_model/stern_plane_servo.hpp"
#include "control/actuator_model/thruster_shaft.hpp"
#include "physics/stern_plane_servo.hpp"
#include "physics/thruster.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;
using divepilot::control::SternPlaneServoParams;
using divepilot::control::ThrusterShaftParams;

namespace {
// REMUS-class, as sil/scenarios/default.toml: T_E 0.1 s, 60 deg/s, 15 deg; T_M 1 s, 1525 rpm.
const SternPlaneServoParams kServo{0.2617993877991494, 1.0471975511965976, 0.1, 1.0, 0.0};
const ThrusterShaftParams kShaft{1.0, 1.0, 0.0, 1525.0};
}  // namespace

TEST_GROUP(SternPlaneServo){};

// A 2° step is below the rate limit's reach (60 °/s · 0.1 s): pure lag, 1 − e⁻¹ = 63.2 % at T.
TEST(SternPlaneServo, SmallStepFollowsTheFirstOrderLag) {
  SternPlaneServo s(kServo);
  const double cmd = 2.0 * 3.141592653589793 / 180.0;
  for (int k = 0; k < 100; ++k) s.step(cmd, 0.001);
  DOUBLES_EQUAL(cmd * (1.0 - std::exp(-1.0)), s.angle_rad(), 1e-12);
}

// A 10° step starts faster than 60 °/s (10°/0.1 s = 100 °/s), so it ramps at 60 °/s first.
TEST(SternPlaneServo, LargeStepIsRateLimited) {
  SternPlaneServo s(kServo);
  for (int k = 0; k < 50; ++k) s.step(10.0 * 3.141592653589793 / 180.0, 0.001);
  DOUBLES_EQUAL(kServo.rate_limit_rad_per_s * 0.05, s.angle_rad(), 1e-12);
}

TEST(SternPlaneServo, PositionLimitHoldsAndNanHoldsTheLastAngle) {
  SternPlaneServo s(kServo);
  for (int k = 0; k < 5000; ++k) s.step(1.0, 0.001);
  DOUBLES_EQUAL(kServo.limit_rad, s.angle_rad(), 1e-12);  // approached through the lag
  s.step(std::nan(""), 0.001);
  DOUBLES_EQUAL(kServo.limit_rad, s.angle_rad(), 1e-12);  // approached through the lag
}

TEST(SternPlaneServo, ResultDoesNotDependOnTheSubStepInsideTheLinearRange) {
  SternPlaneServo a(kServo), b(kServo);
  for (int k = 0; k < 10; ++k) a.step(0.01, 0.02);
  for (int k = 0; k < 200; ++k) b.step(0.01, 0.001);
  DOUBLES_EQUAL(a.angle_rad(), b.angle_rad(), 1e-12);
}

TEST_GROUP(Thruster){};

// T_M Ṅ + N = K_M N_r from rest: N(T_M) = (1 − e⁻¹)·1500 = 948.2 rpm.
TEST(Thruster, ShaftSpeedIsFirstOrderWithTheJia2012TimeConstant) {
  Thruster t(kShaft);
  for (int k = 0; k < 50; ++k) t.step(1500.0, 0.02);
  DOUBLES_EQUAL(1500.0 * (1.0 - std::exp(-1.0)), t.rpm(), 1e-9);
  DOUBLES_EQUAL(t.rpm() * 2.0 * 3.141592653589793 / 60.0, t.shaft_speed_rad_s(), 1e-12);
}

TEST(Thruster, CommandIsClippedToTheRpmLimit) {
  Thruster t(kShaft);
  for (int k = 0; k < 2000; ++k) t.step(5000.0, 0.02);
  DOUBLES_EQUAL(1525.0, t.rpm(), 1e-9);
}

// One model on both sides (control/actuator_model/): the simulator's servo and thruster, stepped
// at the core's period with the core's parameters (gains other than 1, commands beyond the
// limits, rate-limited slews, a deadband, NaN), fly the trajectory the core expects.
TEST_GROUP(OneActuatorModel){};

TEST(OneActuatorModel, TheSimulatorsServoFliesTheCoresExpectedAngle) {
  const SternPlaneServoParams p{0.3, 0.5, 0.15, 0.8, 0.002};
  const double period = 0.02;
  divepilot::control::SternPlaneServo core(p, period);
  SternPlaneServo sim(p);
  for (int k = 0; k < 1500; ++k) {
    const double t = k * period;
    double cmd = 0.45 * std::sin(0.7 * t) + (k % 200 < 100 ? 0.2 : -0.2);  // beyond +-0.3 at times
    if (k == 700) cmd = std::nan("");
    sim.step(cmd, period);
    DOUBLES_EQUAL(core.step(cmd), sim.angle_rad(), 1e-9);
  }
}

TEST(OneActuatorModel, TheSimulatorsThrusterFliesTheCoresExpectedRpm) {
  const ThrusterShaftParams p{0.8, 0.9, 100.0, 1400.0};
  const double period = 0.02;
  divepilot::control::ThrusterShaft core(p, period, 100.0);
  Thruster sim(p, 100.0);
  for (int k = 0; k < 1500; ++k) {
    const double cmd = k < 500 ? 1800.0 : (k < 1000 ? 600.0 : -50.0);  // above, inside, below
    sim.step(cmd, period);
    DOUBLES_EQUAL(core.step(cmd), sim.rpm(), 1e-9);
  }
}
