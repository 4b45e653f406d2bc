#include <algorithm>
#include <cmath>
#include <cstdio>

#include "closed_loop.hpp"
#include "control/adaptive_smc/adaptive_sliding_mode.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;

namespace {
const model::DivePlaneModel kNominal{0.7, 0.03, -0.035, 6.0};
constexpr double kPeriod = 0.02;
// Am has lambda = -0.5 (the rate sigma decays) and the surface motion of Fig. 3, (-0.25, -0.27).
const core::Poles<3> kAdaptivePoles{-0.5, -0.25, -0.27};

AdaptiveSmcGains gains_for(const AdaptiveSmcDesign& d, double plane_limit) {
  AdaptiveSmcGains g;
  g.kn = 0.1;
  g.phi = 0.4;
  g.mu = 0.5;
  // Bounds: the nominal gain +-(|k| + 2) per component -- wide enough for a2 x 3 (K2 moves by
  // 0.06/0.035 = 1.71) and tight enough that a wild estimate cannot flip a gain's sign by much.
  g.k_lower = d.k_nominal - (d.k_nominal.cwiseAbs().array() + 2.0).matrix();
  g.k_upper = d.k_nominal + (d.k_nominal.cwiseAbs().array() + 2.0).matrix();
  g.plane_limit_rad = plane_limit;
  return g;
}
}  // namespace

TEST_GROUP(AdaptiveSmc){};

TEST(AdaptiveSmc, DesignGivesLeftEigenvectorWithPositiveSTb) {
  AdaptiveSmcDesign d;
  CHECK(design_adaptive_smc(kNominal, kAdaptivePoles, d).ok());
  CHECK(d.s_t_b > 0.0);
  CHECK((d.s.transpose() * d.am - d.lambda * d.s.transpose()).norm() < 1e-12);
  // Pole placement with c(s) = (s+0.5)(s+0.25)(s+0.27) = s^3 + 1.02 s^2 + 0.3275 s + 0.03375:
  // a1 + b k1 = 1.02, a2 + b k2 = 0.3275, -b U0 k3 = 0.03375.
  DOUBLES_EQUAL((1.02 - 0.7) / -0.035, d.k_nominal(0), 1e-9);
  DOUBLES_EQUAL((0.3275 - 0.03) / -0.035, d.k_nominal(1), 1e-9);
  DOUBLES_EQUAL(-0.03375 / (-0.035 * 6.0), d.k_nominal(2), 1e-9);
}

TEST(AdaptiveSmc, ComplexLambdaIsRejected) {
  AdaptiveSmcDesign d;
  const core::Poles<3> complex_first{std::complex<double>(-0.5, 0.1), std::complex<double>(-0.5, -0.1), -0.27};
  CHECK(design_adaptive_smc(kNominal, complex_first, d).code ==
        core::DesignError::bad_argument);
}

// Plant restoring moment 3x the design (a2 = 0.09): the mismatch is matched (it enters through b),
// K_true = k_m + [0, -(0.09 - 0.03)/b, 0].
TEST(AdaptiveSmc, MismatchedA2GainsStayInBoundsAndSigmaConverges) {
  const model::DivePlaneModel plant{0.7, 0.09, -0.035, 6.0};
  AdaptiveSmcDesign d;
  CHECK(design_adaptive_smc(kNominal, kAdaptivePoles, d).ok());
  const AdaptiveSmcGains g = gains_for(d, 0.4);
  AdaptiveSlidingModeController asmc(d, g, kPeriod);
  bool inside = true;
  double late_sigma = 0.0;
  const auto r = test::fly_depth_step(plant, 100.0, 300.0, kPeriod, 2.0, [&](const model::StateVector& x, int k) {
    const double delta = asmc.step(x - model::StateVector(0.0, 0.0, 100.0));
    const auto& kh = asmc.gains_estimate();
    inside = inside && (kh.array() >= g.k_lower.array()).all() && (kh.array() <= g.k_upper.array()).all();
    if (k > 250 * 50) late_sigma = std::max(late_sigma, std::abs(asmc.sigma()));
    return delta;
  });
  std::printf("\n  adaptive, a2 x 3: settling %.1f s overshoot %.2f %% final error %.3f max|sigma| after 250 s %.2e end %.2e K %.3f %.3f %.3f",
              r.settling_time_s, r.overshoot_pct, r.final_error, late_sigma, asmc.sigma(), asmc.gains_estimate()(0), asmc.gains_estimate()(1), asmc.gains_estimate()(2));
  CHECK(inside);
  CHECK(!r.diverged);
  CHECK(late_sigma < 1e-3);
}

TEST(AdaptiveSmc, LyapunovFunctionDoesNotGrowWithoutDisturbance) {
  // Matched a2 mismatch, small step so the plane limit never acts (eq. 30-31 assume the law is
  // applied unsaturated). V must not increase beyond the O(T^2) discretisation error per step.
  const model::DivePlaneModel plant{0.7, 0.09, -0.035, 6.0};
  AdaptiveSmcDesign d;
  CHECK(design_adaptive_smc(kNominal, kAdaptivePoles, d).ok());
  const AdaptiveSmcGains g = gains_for(d, 10.0);
  AdaptiveSlidingModeController asmc(d, g, kPeriod);
  model::StateRow k_true = d.k_nominal;
  k_true(1) += -(0.09 - 0.03) / -0.035;
  model::StateVector x(0.0, 0.0, -5.0);  // 5 ft above the command (error coordinates)
  double v_prev = asmc.lyapunov(x, k_true);
  const double v0 = v_prev;
  double worst_growth = 0.0;
  double max_delta = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double delta = asmc.step(x);
    max_delta = std::max(max_delta, std::abs(delta));
    for (int i = 0; i < 4; ++i) x = test::rk4(plant, x, delta, kPeriod / 4.0);
    const double v = asmc.lyapunov(x, k_true);
    worst_growth = std::max(worst_growth, v - v_prev);
    v_prev = v;
  }
  std::printf("\n  V0 %.4e  V(400 s) %.4e  worst one-step growth %.2e  max|delta| %.3f rad", v0, v_prev,
              worst_growth, max_delta);
  CHECK(max_delta < 10.0);
  CHECK(worst_growth < 2e-6 * v0);  // measured 8.0e-8 = 0.77e-6 V0 (the O(T^2) RK4/ZOH mismatch)
  CHECK(v_prev < v0);
}

// The projection at work: a constant state error keeps sigma x constant, so the gradient
// mu sigma x moves K_hat at a constant rate (0.02 s x 0.5 x sigma x_theta per step) until the
// bound; there it is held exactly, never beyond, while the other components keep moving.
TEST(AdaptiveSmc, ProjectionHoldsAnEstimateThatWouldLeaveTheBoxOnItsBound) {
  AdaptiveSmcDesign d;
  CHECK(design_adaptive_smc(kNominal, kAdaptivePoles, d).ok());
  AdaptiveSmcGains g = gains_for(d, 0.4);
  g.k_lower(1) = d.k_nominal(1) - 0.01;
  g.k_upper(1) = d.k_nominal(1) + 0.01;
  AdaptiveSlidingModeController asmc(d, g, kPeriod);
  const model::StateVector x(0.0, 0.02, 0.0);  // 0.02 rad pitch error, held (plane inside its limit)
  const double sigma = d.s.dot(x);
  const double step_k2 = kPeriod * g.mu * sigma * x(1);
  CHECK(std::abs(step_k2) > 0.0);
  const double bound = step_k2 > 0.0 ? g.k_upper(1) : g.k_lower(1);
  const int steps_to_bound = static_cast<int>(std::ceil(0.01 / std::abs(step_k2)));
  double worst_excess = 0.0;
  for (int k = 0; k < 3 * steps_to_bound; ++k) {
    (void)asmc.step(x);
    const double k2 = asmc.gains_estimate()(1);
    worst_excess = std::max({worst_excess, k2 - g.k_upper(1), g.k_lower(1) - k2});
    if (k == steps_to_bound / 2) DOUBLES_EQUAL(d.k_nominal(1) + (k + 1) * step_k2, k2, 1e-12);
  }
  DOUBLES_EQUAL(bound, asmc.gains_estimate()(1), 0.0);
  DOUBLES_EQUAL(0.0, worst_excess, 0.0);
}
