#include <cmath>

#include "control/actuator_model/stern_plane_servo.hpp"
#include "control/actuator_model/thruster_shaft.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::control;

TEST_GROUP(ActuatorModel){};

TEST(ActuatorModel, ServoLagIsExactFirstOrder) {
  // T_E delta' + delta = K_E delta_r (Jia2012 eq. 9), T_E = 0.1 s, K_E = 0.9, no rate limit.
  SternPlaneServo servo({0.4, 0.0, 0.1, 0.9, 0.0}, 0.02);
  for (int k = 1; k <= 20; ++k) {
    const double got = servo.step(0.2);
    DOUBLES_EQUAL(0.9 * 0.2 * (1.0 - std::exp(-k * 0.02 / 0.1)), got, 1e-14);
  }
}

TEST(ActuatorModel, ServoRateLimitBindsOnLargeSteps) {
  // 0.35 rad/s at 50 Hz: at most 0.007 rad per cycle; a 0.4 rad step takes 0.4/0.35 = 1.14 s.
  SternPlaneServo servo({0.4, 0.35, 0.0, 1.0, 0.0}, 0.02);
  DOUBLES_EQUAL(0.007, servo.step(0.4), 1e-15);
  CHECK(servo.rate_limited());
  for (int k = 0; k < 56; ++k) servo.step(0.4);
  DOUBLES_EQUAL(0.399, servo.angle(), 1e-12);  // 57 x 0.007
  DOUBLES_EQUAL(0.4, servo.step(0.4), 1e-15);
}

TEST(ActuatorModel, ServoPositionLimitAndDeadband) {
  SternPlaneServo servo({0.4, 0.0, 0.0, 1.0, 0.01}, 0.02);
  DOUBLES_EQUAL(0.4, servo.step(1.0), 0.0);     // command beyond the limit
  DOUBLES_EQUAL(0.4, servo.step(0.395), 0.0);   // inside the 0.01 rad deadband: no motion
  DOUBLES_EQUAL(0.3, servo.step(0.3), 1e-15);
}

TEST(ActuatorModel, ThrusterShaftSpeedFirstOrderAndLimits) {
  // T_M N' + N = K_M N_r (Jia2012 eq. 8), T_M = 0.5 s, K_M = 1, limits 0..1500 rpm.
  ThrusterShaft shaft({0.5, 1.0, 0.0, 1500.0}, 0.02);
  for (int k = 1; k <= 25; ++k) DOUBLES_EQUAL(1000.0 * (1.0 - std::exp(-k * 0.04)), shaft.step(1000.0), 1e-9);
  for (int k = 0; k < 2000; ++k) shaft.step(5000.0);
  DOUBLES_EQUAL(1500.0, shaft.rpm(), 1e-9);  // the command is clipped to rpm_max first
  const double held = shaft.rpm();
  DOUBLES_EQUAL(held, shaft.step(std::nan("")), 0.0);
}
