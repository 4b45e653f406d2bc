#include <cmath>

#include "physics/stern_plane_servo.hpp"
#include "physics/thruster.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;

TEST_GROUP(SternPlaneServo){};

// A 2° step is below the rate limit's reach (60 °/s · 0.1 s): pure lag, 1 − e⁻¹ = 63.2 % at T.
TEST(SternPlaneServo, SmallStepFollowsTheFirstOrderLag) {
  SternPlaneServo s(SternPlaneServoConfig{});
  const double cmd = 2.0 * 3.141592653589793 / 180.0;
  for (int k = 0; k < 100; ++k) s.step(cmd, 0.001);
  DOUBLES_EQUAL(cmd * (1.0 - std::exp(-1.0)), s.angle_rad(), 1e-12);
}

// A 10° step starts faster than 60 °/s (10°/0.1 s = 100 °/s), so it ramps at 60 °/s first.
TEST(SternPlaneServo, LargeStepIsRateLimited) {
  SternPlaneServo s(SternPlaneServoConfig{});
  for (int k = 0; k < 50; ++k) s.step(10.0 * 3.141592653589793 / 180.0, 0.001);
  DOUBLES_EQUAL(1.0472 * 0.05, s.angle_rad(), 1e-9);
}

TEST(SternPlaneServo, PositionLimitHoldsAndNanHoldsTheLastAngle) {
  SternPlaneServo s(SternPlaneServoConfig{});
  for (int k = 0; k < 5000; ++k) s.step(1.0, 0.001);
  DOUBLES_EQUAL(0.2618, s.angle_rad(), 1e-12);
  s.step(std::nan(""), 0.001);
  DOUBLES_EQUAL(0.2618, s.angle_rad(), 1e-12);
}

TEST(SternPlaneServo, ResultDoesNotDependOnTheSubStepInsideTheLinearRange) {
  SternPlaneServo a(SternPlaneServoConfig{}), b(SternPlaneServoConfig{});
  for (int k = 0; k < 10; ++k) a.step(0.01, 0.02);
  for (int k = 0; k < 200; ++k) b.step(0.01, 0.001);
  DOUBLES_EQUAL(a.angle_rad(), b.angle_rad(), 1e-12);
}

TEST_GROUP(Thruster){};

// T_M Ṅ + N = K_M N_r from rest: N(T_M) = (1 − e⁻¹)·1500 = 948.2 rpm.
TEST(Thruster, ShaftSpeedIsFirstOrderWithTheJia2012TimeConstant) {
  Thruster t(ThrusterConfig{});
  for (int k = 0; k < 50; ++k) t.step(1500.0, 0.02);
  DOUBLES_EQUAL(1500.0 * (1.0 - std::exp(-1.0)), t.rpm(), 1e-9);
  DOUBLES_EQUAL(t.rpm() * 2.0 * 3.141592653589793 / 60.0, t.shaft_speed_rad_s(), 1e-12);
}

TEST(Thruster, CommandIsClippedToTheRpmLimit) {
  Thruster t(ThrusterConfig{});
  for (int k = 0; k < 2000; ++k) t.step(5000.0, 0.02);
  DOUBLES_EQUAL(1525.0, t.rpm(), 1e-9);
}
