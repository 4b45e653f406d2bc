// The pitch hold of the redefined-output laws (control/nmp/pitch_hold.hpp) on REMUS 100's 4-state
// Jacobian at 1.54 m/s, flown on that linear model with the exact state.
#include <cmath>
#include <complex>
#include <string>

#include <Eigen/Eigenvalues>

#include "control/nmp/pitch_hold.hpp"
#include "remus100_jacobian.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;
using divepilot::test::remus100_jacobian_154;

namespace {
constexpr double kDt = 0.02;
}

TEST_GROUP(PitchHold){};

// The zero dynamics are the heave's with the plane that inverts the pitch substituted:
// a_ww − b_w a_qw / b_q = −1.13918 − (−0.29730 × 4.76480) / (−1.68206) = −1.98135 1/s; the closed
// loop on [w, q, θ, ∫θ̃] has the three designed poles and that one.
TEST(PitchHold, ClosedLoopEigenvaluesAreTheDesignedPolesAndTheHeavesZeroDynamics) {
  const model::HeavePitchModel m = remus100_jacobian_154();
  PitchHoldParams p;
  p.poles = {-0.8, -1.0, -1.2};
  PitchHold law;
  CHECK(law.init(m, p, kDt).ok());
  DOUBLES_EQUAL(-1.98135, law.zero_dynamics(), 1e-5);
  // v = −p2 q − p1 θ − p0 I with (s + 0.8)(s + 1)(s + 1.2) = s³ + 3 s² + 2.96 s + 0.96.
  const double p2 = 3.0, p1 = 2.96, p0 = 0.96;
  Eigen::Matrix4d cl = Eigen::Matrix4d::Zero();  // [w, q, θ, I]; z is left out (nothing feeds it back)
  Eigen::RowVector4d v_minus_aq;                 // v − A_q x on [w, q, θ, I]
  v_minus_aq << -m.a(1, 0), -p2 - m.a(1, 1), -p1 - m.a(1, 2), -p0;
  const Eigen::RowVector4d delta = v_minus_aq / m.b(1);
  for (int i = 0; i < 3; ++i) {
    cl.row(i).head<3>() = m.a.row(i).head<3>();
    cl.row(i) += m.b(i) * delta;
  }
  cl(3, 2) = 1.0;
  const Eigen::EigenSolver<Eigen::Matrix4d> es(cl);
  for (const double e : {-0.8, -1.0, -1.2, law.zero_dynamics()}) {
    double best = 1e9;
    for (int i = 0; i < 4; ++i) best = std::fmin(best, std::abs(es.eigenvalues()(i) - std::complex<double>(e, 0.0)));
    CHECK_TEXT(best < 1e-6, std::to_string(e).c_str());
  }
}

// A 0.1 rad pitch target on a vehicle needing −0.1 rad of trim plane it does not know: the pitch
// settles on the target, the integral finds the trim; reset_to continues from the plane given.
TEST(PitchHold, HoldsAPitchTargetAndFindsTheTrim) {
  const model::HeavePitchModel m = remus100_jacobian_154();
  PitchHold law;
  CHECK(law.init(m, PitchHoldParams{}, kDt).ok());
  model::HeavePitchVector x = model::HeavePitchVector::Zero();
  double plane = 0.0;
  for (int k = 0; k * kDt < 60.0; ++k) {
    plane = law.step(x, 0.1);
    for (int i = 0; i < 20; ++i) x += (m.a * x + m.b * (plane - 0.1)) * 1e-3;
  }
  DOUBLES_EQUAL(0.1, x(model::kHpPitch), 1e-4);
  DOUBLES_EQUAL(0.1 + (m.a(1, 0) * x(0) + m.a(1, 2) * 0.1) / -m.b(1), plane, 1e-3);  // q' = 0
  law.reset_to(x, 0.1, 0.02, -0.05);
  DOUBLES_EQUAL(-0.05, law.step(x, 0.1, 0.02), 1e-12);
}

TEST(PitchHold, BadInputIsANeutralPlaneAndBadParametersAreRefused) {
  PitchHold law;
  CHECK(law.init(remus100_jacobian_154(), PitchHoldParams{}, kDt).ok());
  model::HeavePitchVector x = model::HeavePitchVector::Zero();
  DOUBLES_EQUAL(0.0, law.step(x, std::nan("")), 0.0);
  PitchHoldParams p;
  p.poles[0] = 0.2;
  CHECK(law.init(remus100_jacobian_154(), p, kDt).code == core::DesignError::bad_argument);
  model::HeavePitchModel no_plane = remus100_jacobian_154();
  no_plane.b(1) = 0.0;
  CHECK(law.init(no_plane, PitchHoldParams{}, kDt).code == core::DesignError::bad_argument);
  model::HeavePitchModel unstable = remus100_jacobian_154();
  unstable.a(0, 0) = 2.0;  // heave zero dynamics 2 − 0.84 > 0
  CHECK(law.init(unstable, PitchHoldParams{}, kDt).code == core::DesignError::bad_argument);
}
