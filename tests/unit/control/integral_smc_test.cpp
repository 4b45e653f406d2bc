// Chockalingam's sliding mode on the redefined depth output (control/nmp/integral_smc.hpp), on
// REMUS 100's 4-state Jacobian at 1.54 m/s flown with the exact state (nmp_flight.hpp).
#include <array>
#include <cmath>
#include <complex>
#include <string>

#include <Eigen/Eigenvalues>

#include "control/nmp/integral_smc.hpp"
#include "nmp_flight.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;
using divepilot::test::kDt;
using divepilot::test::remus100_jacobian_154;

TEST_GROUP(IntegralSmc){};

// s³ + λ2 s² + λ1 s + λ0 from the poles: (s + 1)(s + 2)(s + 3) = s³ + 6 s² + 11 s + 6.
TEST(IntegralSmc, TheSurfaceComesFromThePoles) {
  IntegralSmcParams p;
  p.poles = {-1.0, -2.0, -3.0};
  IntegralSmc law;
  CHECK(law.init(remus100_jacobian_154(), p, kDt).ok());
  const std::array<double, 3> l = law.lambdas();
  DOUBLES_EQUAL(6.0, l[0], 1e-12);
  DOUBLES_EQUAL(11.0, l[1], 1e-12);
  DOUBLES_EQUAL(6.0, l[2], 1e-12);
}

// Inside the boundary layer (|S| < ε) the law is linear, v = −λ2ξ3 − λ1ξ2 − λ0ξ1 − K S with
// K = k1 + k2/ε: the closed loop [x; ∫ξ1] has the three surface poles, the reaching pole −K and the
// zero dynamics (Ha's stable zero).
TEST(IntegralSmc, InsideTheBoundaryLayerTheClosedLoopHasTheSurfacePolesTheReachingPoleAndTheStableZero) {
  const model::HeavePitchModel m = remus100_jacobian_154();
  IntegralSmcParams p;
  p.poles = {-0.5, -0.7, -0.9};
  p.k1_per_s = 0.6;
  p.k2_m_s3 = 0.02;
  p.epsilon_m_s2 = 0.04;  // K = 1.1
  IntegralSmc law;
  CHECK(law.init(m, p, kDt).ok());
  const double k = p.k1_per_s + p.k2_m_s3 / p.epsilon_m_s2;
  const auto [l0, l1, l2] = law.lambdas();
  const model::HeavePitchRow c = law.normal_form().redefinition().c;
  const double bs = law.normal_form().b_star();
  // v on x: −(λ2 + K) CA² − (λ1 + K λ2) CA − (λ0 + K λ1) C, and −K λ0 on the integral.
  const model::HeavePitchRow v_x = -((l2 + k) * c * m.a * m.a + (l1 + k * l2) * c * m.a + (l0 + k * l1) * c);
  Eigen::Matrix<double, 5, 5> cl = Eigen::Matrix<double, 5, 5>::Zero();
  cl.topLeftCorner<4, 4>() = m.a + m.b * (v_x - c * m.a * m.a * m.a) / bs;
  cl.topRightCorner<4, 1>() = -m.b * k * l0 / bs;
  cl.bottomLeftCorner<1, 4>() = c;
  const Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> es(cl);
  const double expected[5] = {-0.5, -0.7, -0.9, -k, law.normal_form().redefinition().stable_zero};
  for (const double e : expected) {
    double best = 1e9;
    for (int i = 0; i < 5; ++i) best = std::fmin(best, std::abs(es.eigenvalues()(i) - std::complex<double>(e, 0.0)));
    CHECK_TEXT(best < 1e-6, std::to_string(e).c_str());
  }
}

// The shaped 5 m step with a −0.1 rad trim the law does not know: 15 m without steady error, the
// integral finds the trim, and the non-minimum-phase wrong way is small.
TEST(IntegralSmc, TracksAStepWithoutSteadyErrorAndFindsTheTrim) {
  IntegralSmc law;
  CHECK(law.init(remus100_jacobian_154(), IntegralSmcParams{}, kDt).ok());
  const test::Flight f = test::fly_step(law, -0.1, 0.0, 0.0);
  DOUBLES_EQUAL(15.0, f.final_z, 1e-3);
  DOUBLES_EQUAL(0.1, f.mean_plane_late, 1e-3);
  CHECK_TEXT(f.wrong_way_m > 0.0 && f.wrong_way_m < 0.1, std::to_string(f.wrong_way_m).c_str());
}

// reset_to makes the same inputs fly the plane given, inside and outside the boundary layer.
TEST(IntegralSmc, ResetToFliesThePlaneGivenWithTheSameInputs) {
  IntegralSmc law;
  CHECK(law.init(remus100_jacobian_154(), IntegralSmcParams{}, kDt).ok());
  model::HeavePitchVector x;
  x << 0.05, -0.01, 0.03, 12.0;
  for (const double plane : {0.07, -0.2, 0.0}) {
    law.reset_to(x, 12.4, 0.2, 0.01, 0.0, -0.05, plane);
    DOUBLES_EQUAL(plane, law.step(x, 12.4, 0.2, 0.01, 0.0, -0.05), 1e-12);
  }
}

TEST(IntegralSmc, BadInputIsANeutralPlaneAndBadParametersAreRefused) {
  IntegralSmc law;
  CHECK(law.init(remus100_jacobian_154(), IntegralSmcParams{}, kDt).ok());
  model::HeavePitchVector x = model::HeavePitchVector::Zero();
  x(model::kHpHeave) = std::nan("");
  DOUBLES_EQUAL(0.0, law.step(x, 10.0, 0.0, 0.0, 0.0), 0.0);
  x.setZero();
  DOUBLES_EQUAL(0.0, law.step(x, 10.0, 0.0, 0.0, 0.0, INFINITY), 0.0);
  for (int bad = 0; bad < 4; ++bad) {
    IntegralSmcParams p;
    if (bad == 0) p.poles[1] = 0.0;
    if (bad == 1) p.k1_per_s = 0.0;
    if (bad == 2) p.epsilon_m_s2 = -1.0;
    if (bad == 3) p.k2_m_s3 = std::nan("");
    CHECK_TEXT(law.init(remus100_jacobian_154(), p, kDt).code == core::DesignError::bad_argument, std::to_string(bad).c_str());
  }
  CHECK(law.init(remus100_jacobian_154(), IntegralSmcParams{}, 0.0).code == core::DesignError::bad_argument);
}
