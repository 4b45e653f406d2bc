// Chockalingam's output redefinition (Lemma 2.1, control/nmp/output_redefinition.hpp) on REMUS
// 100's 4-state Jacobian at 1.54 m/s with the vehicle file's 308 N of buoyancy (as
// `divepilot-design --vehicle sil/vehicles/remus100.toml --speed 1.54` prints it, 5 decimals):
// its depth-from-plane zeros are -2.3178 and +7.1336 1/s (that tool, from the unrounded matrices).
#include <cmath>
#include <complex>
#include <limits>

#include "control/nmp/output_redefinition.hpp"
#include "remus100_jacobian.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;
using divepilot::test::remus100_jacobian_154;

namespace {

std::complex<double> poly(const std::array<double, 4>& c, std::complex<double> s) {
  return c[0] + s * (c[1] + s * (c[2] + s * c[3]));
}

}  // namespace

TEST_GROUP(OutputRedefinition){};

TEST(OutputRedefinition, FindsRemusZerosAndDropsTheUnstableOne) {
  OutputRedefinition r;
  const core::DesignStatus st = redefine_depth_output(remus100_jacobian_154(), r);
  CHECK_TEXT(st.ok(), st.message);
  DOUBLES_EQUAL(7.1336, r.unstable_zero, 2e-3);
  DOUBLES_EQUAL(-2.3178, r.stable_zero, 2e-3);
  DOUBLES_EQUAL(-0.29686, r.high_frequency_gain, 1e-5);  // c A b = 0.99853 * -0.29730
  // The DC gain is kept: the numerators agree at s = 0.
  DOUBLES_EQUAL(r.h_numerator[0], r.ha_numerator[0], 1e-12 * std::fabs(r.h_numerator[0]));
}

// C (sI − A)⁻¹ b is Ha(s) = −μ k (s − z1) / det(sI − A) at 20 frequencies from 0.01 to 100 rad/s,
// and H(s) = Ha(s) (1 − s/μ) there too.
TEST(OutputRedefinition, TheNewOutputHasTheApproximateTransferFunction) {
  const model::HeavePitchModel m = remus100_jacobian_154();
  OutputRedefinition r;
  CHECK(redefine_depth_output(m, r).ok());
  model::HeavePitchRow depth = model::HeavePitchRow::Zero();
  depth(model::kHpDepth) = 1.0;
  const std::array<double, 4> den{r.denominator[0], r.denominator[1], r.denominator[2], r.denominator[3]};
  for (int i = 0; i < 20; ++i) {
    const double w = 0.01 * std::pow(10.0, 4.0 * i / 19.0);
    const std::complex<double> s(0.0, w);
    const std::complex<double> det = poly(den, s) + s * s * s * s;
    const std::complex<double> ha = poly(r.ha_numerator, s) / det;
    const std::complex<double> got = transfer_at(m.a, m.b, r.c, s);
    CHECK_TEXT(std::abs(got - ha) <= 1e-9 * std::abs(ha), std::to_string(w).c_str());
    const std::complex<double> h = transfer_at(m.a, m.b, depth, s);
    CHECK_TEXT(std::abs(h - ha * (1.0 - s / r.unstable_zero)) <= 1e-9 * std::abs(h), std::to_string(w).c_str());
  }
}

// z = ya − ẏa/μ holds for every state, not only in transfer functions: c = C (I − A/μ) and C b = 0
// (ẏa = C A x). ya has relative degree 3: C b = C A b = 0, C A² b ≠ 0 (the inverse law's b*).
// A flight from rest under a plane doublet shows the same in time.
TEST(OutputRedefinition, DepthIsTheNewOutputMinusItsRateOverMu) {
  const model::HeavePitchModel m = remus100_jacobian_154();
  OutputRedefinition r;
  CHECK(redefine_depth_output(m, r).ok());
  const double mu = r.unstable_zero;
  model::HeavePitchRow depth = model::HeavePitchRow::Zero();
  depth(model::kHpDepth) = 1.0;
  const model::HeavePitchRow identity = r.c * (model::HeavePitchMatrix::Identity() - m.a / mu);
  CHECK((identity - depth).cwiseAbs().maxCoeff() < 1e-9);
  DOUBLES_EQUAL(0.0, (r.c * m.b)(0), 1e-12);
  DOUBLES_EQUAL(0.0, (r.c * m.a * m.b)(0), 1e-12);
  CHECK(std::fabs((r.c * m.a * m.a * m.b)(0)) > 0.1);

  model::HeavePitchVector x = model::HeavePitchVector::Zero();
  const double dt = 1e-3;
  double worst = 0.0, largest_z = 0.0;
  for (int k = 0; k < 6000; ++k) {
    const double t = k * dt;
    const double delta = t < 1.0 ? 0.1 : t < 2.0 ? -0.1 : 0.0;
    const model::HeavePitchVector xdot = m.a * x + m.b * delta;
    const double ya = (r.c * x)(0);
    const double ya_dot = (r.c * xdot)(0);
    worst = std::fmax(worst, std::fabs(x(model::kHpDepth) - (ya - ya_dot / mu)));
    largest_z = std::fmax(largest_z, std::fabs(x(model::kHpDepth)));
    x += xdot * dt;
  }
  CHECK(largest_z > 0.1);        // the doublet moved the vehicle
  CHECK_TEXT(worst < 1e-12, std::to_string(worst).c_str());  // an identity: rounding only
}

TEST(OutputRedefinition, ModelsOutsideItsCaseAreRefused) {
  model::HeavePitchModel m = remus100_jacobian_154();
  m.a(3, 2) = 1.54227;  // z' = w + U θ: both zeros now in the left half plane
  OutputRedefinition r;
  CHECK(redefine_depth_output(m, r).code == core::DesignError::bad_argument);
  m = remus100_jacobian_154();
  m.b(model::kHpDepth) = 0.1;  // a direct plane term in z': relative degree 1
  CHECK(redefine_depth_output(m, r).code == core::DesignError::bad_argument);
  m = remus100_jacobian_154();
  m.a(0, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK(redefine_depth_output(m, r).code == core::DesignError::not_finite);
}
