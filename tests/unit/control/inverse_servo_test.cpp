// Chockalingam's inverse control with integral action and servocompensator
// (control/nmp/inverse_servo.hpp) on REMUS 100's 4-state Jacobian at 1.54 m/s (308 N, as
// `divepilot-design --vehicle sil/vehicles/remus100.toml --speed 1.54` prints it), flown on that
// linear model itself with the exact state.
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include <Eigen/Eigenvalues>

#include "control/nmp/inverse_servo.hpp"
#include "nmp_flight.hpp"
#include "remus100_jacobian.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;
using divepilot::test::remus100_jacobian_154;

using divepilot::test::Flight;
using divepilot::test::fly_step;
using divepilot::test::kDt;

TEST_GROUP(InverseServo){};

// The closed loop on the linear model, [x; ∫ξ̃1] with the law's δ, has the four designed poles
// and the zero dynamics: Ha's stable zero (-2.32 1/s), which the inversion leaves in place.
TEST(InverseServo, ClosedLoopEigenvaluesAreTheDesignedPolesAndTheStableZero) {
  const model::HeavePitchModel m = remus100_jacobian_154();
  InverseServo law;
  InverseServoParams p;
  p.poles = {-0.5, -0.7, -0.9, -1.1};
  const core::DesignStatus st = law.init(m, p, kDt);
  CHECK_TEXT(st.ok(), st.message);
  const model::HeavePitchRow c = law.redefinition().c;
  const std::array<double, 4> k = law.polynomial();  // p0 .. p3
  const model::HeavePitchRow feedback = -(c * m.a * m.a * m.a + k[3] * c * m.a * m.a + k[2] * c * m.a + k[1] * c);
  Eigen::Matrix<double, 5, 5> cl = Eigen::Matrix<double, 5, 5>::Zero();
  cl.topLeftCorner<4, 4>() = m.a + m.b * feedback / law.b_star();
  cl.topRightCorner<4, 1>() = -m.b * k[0] / law.b_star();
  cl.bottomLeftCorner<1, 4>() = c;
  const Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> es(cl);
  const double expected[5] = {-0.5, -0.7, -0.9, -1.1, law.redefinition().stable_zero};
  for (const double e : expected) {
    double best = 1e9;
    for (int i = 0; i < 5; ++i) best = std::fmin(best, std::abs(es.eigenvalues()(i) - std::complex<double>(e, 0.0)));
    CHECK_TEXT(best < 1e-6, std::to_string(e).c_str());
  }
}

// A shaped 5 m step on a vehicle whose trim needs -0.1 rad of plane the law does not know: the
// depth reaches 15 m with no steady error, the integral finds the trim (mean plane +0.1 rad:
// the plant's input plane + d0 is 0 at rest), and the wrong-way start of the non-minimum-phase
// response is there but small (measured: 0.029 m).
TEST(InverseServo, TracksAStepWithoutSteadyErrorAndFindsTheTrim) {
  InverseServo law;
  CHECK(law.init(remus100_jacobian_154(), InverseServoParams{}, kDt).ok());
  const Flight f = fly_step(law, -0.1, 0.0, 0.0);
  DOUBLES_EQUAL(15.0, f.final_z, 1e-3);
  DOUBLES_EQUAL(0.1, f.mean_plane_late, 1e-3);
  CHECK_TEXT(f.wrong_way_m > 0.0 && f.wrong_way_m < 0.1, std::to_string(f.wrong_way_m).c_str());
}

// A heave disturbance at the servocompensator's frequency (0.657 rad/s, the encounter frequency
// of a 0.6 rad/s head sea at 1.55 m/s): with the servocompensator the depth oscillation left
// after the transient is a small fraction of the one without it (measured: 0.045 m without, 0.0008 m
// with, 1.7 %).
TEST(InverseServo, TheServocompensatorRejectsADisturbanceAtItsFrequency) {
  const double w0 = 0.657;
  InverseServo off;
  CHECK(off.init(remus100_jacobian_154(), InverseServoParams{}, kDt).ok());
  InverseServoParams p;
  p.servo_omega_rad_s = w0;
  InverseServo on;
  const core::DesignStatus st = on.init(remus100_jacobian_154(), p, kDt);
  CHECK_TEXT(st.ok(), st.message);
  const Flight a = fly_step(off, 0.0, 0.05, w0);
  const Flight b = fly_step(on, 0.0, 0.05, w0);
  const std::string msg = "off " + std::to_string(a.late_amplitude) + " m, on " + std::to_string(b.late_amplitude) + " m";
  CHECK_TEXT(a.late_amplitude > 0.01, msg.c_str());
  CHECK_TEXT(b.late_amplitude < 0.05 * a.late_amplitude, msg.c_str());
}

TEST(InverseServo, BadInputIsANeutralPlaneAndBadParametersAreRefused) {
  InverseServo law;
  CHECK(law.init(remus100_jacobian_154(), InverseServoParams{}, kDt).ok());
  model::HeavePitchVector x = model::HeavePitchVector::Zero();
  x(model::kHpPitch) = std::numeric_limits<double>::quiet_NaN();
  DOUBLES_EQUAL(0.0, law.step(x, 10.0, 0.0, 0.0, 0.0), 0.0);
  x.setZero();
  DOUBLES_EQUAL(0.0, law.step(x, std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.0), 0.0);
  InverseServoParams p;
  p.poles[2] = 0.1;
  CHECK(law.init(remus100_jacobian_154(), p, kDt).code == core::DesignError::bad_argument);
  p = InverseServoParams{};
  p.servo_omega_rad_s = 0.6;
  p.servo_effort = 0.0;
  CHECK(law.init(remus100_jacobian_154(), p, kDt).code == core::DesignError::bad_argument);
  CHECK(law.init(remus100_jacobian_154(), InverseServoParams{}, 0.0).code == core::DesignError::bad_argument);
}

// reset_to sets the integral so that the same inputs fly the plane given (bumpless transfer), with
// and without the servocompensator and with a plane offset; the step after it carries on from there.
TEST(InverseServo, ResetToFliesThePlaneGivenWithTheSameInputs) {
  for (const double w0 : {0.0, 0.657}) {
    InverseServoParams p;
    p.servo_omega_rad_s = w0;
    InverseServo law;
    CHECK(law.init(remus100_jacobian_154(), p, kDt).ok());
    model::HeavePitchVector x;
    x << 0.05, -0.01, 0.03, 12.0;
    law.reset_to(x, 12.4, 0.2, 0.01, 0.0, -0.05, 0.07);
    DOUBLES_EQUAL(0.07, law.step(x, 12.4, 0.2, 0.01, 0.0, -0.05), 1e-12);
  }
}

// servo_auto on the linear model with a heave disturbance at 0.657 rad/s from t = 0: the
// servocompensator comes on by itself at the measured frequency (within 2 % of 0.657), the plane
// does not jump when it does, and the oscillation left is a small fraction of the one without it.
// In calm water it never comes on.
TEST(InverseServo, AutoFindsTheSeaAndSwitchesOnWithoutABump) {
  const model::HeavePitchModel m = remus100_jacobian_154();
  InverseServoParams p;
  p.servo_auto = true;
  p.servo_weight = 0.003;
  for (const double a : {0.05, 0.0}) {
    InverseServo law;
    CHECK(law.init(m, p, kDt).ok());
    model::HeavePitchVector x = model::HeavePitchVector::Zero();
    x(model::kHpDepth) = 10.0;
    double plane = 0.0, prev = 0.0, late = 0.0, on_at = -1.0, jump = 0.0;
    for (int k = 0; k * kDt < 400.0; ++k) {
      const double t = k * kDt;
      law.observe_plane(plane);
      const bool was_on = law.servo_omega() > 0.0;
      prev = plane;
      plane = law.step(x, 10.0, 0.0, 0.0, 0.0);
      if (!was_on && law.servo_omega() > 0.0 && on_at < 0.0) {
        on_at = t;
        jump = std::fabs(plane - prev);
      }
      for (int i = 0; i < 20; ++i) {
        model::HeavePitchVector xdot = m.a * x + m.b * plane;
        xdot(model::kHpHeave) += a * std::sin(0.657 * (t + i * 1e-3));
        x += xdot * 1e-3;
      }
      if (t >= 300.0) late = std::fmax(late, std::fabs(x(model::kHpDepth) - 10.0));
    }
    if (a == 0.0) {
      DOUBLES_EQUAL(-1.0, on_at, 0.0);
      continue;
    }
    const std::string msg = "on at " + std::to_string(on_at) + " s, omega " + std::to_string(law.servo_omega()) +
                            ", jump " + std::to_string(jump) + ", late " + std::to_string(late);
    CHECK_TEXT(on_at > 0.0 && on_at < 150.0, msg.c_str());
    DOUBLES_EQUAL_TEXT(0.657, law.servo_omega(), 0.02 * 0.657, msg.c_str());
    CHECK_TEXT(jump < 0.005, msg.c_str());
    CHECK_TEXT(late < 0.2 * 0.045, msg.c_str());  // 0.045 m: the servocompensator off (test above)
  }
}
