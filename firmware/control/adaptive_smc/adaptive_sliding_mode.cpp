#include "control/adaptive_smc/adaptive_sliding_mode.hpp"

#include <cmath>

#include "core/left_null_vector.hpp"
#include "core/pole_placement.hpp"
#include "core/saturation.hpp"

namespace divepilot::control {

using core::DesignError;
using core::DesignStatus;

DesignStatus design_adaptive_smc(const model::DivePlaneModel& m, const core::Poles<3>& poles,
                                 AdaptiveSmcDesign& out) noexcept {
  if (!m.finite()) return DesignStatus::failure(DesignError::not_finite, "model is not finite");
  if (poles[0].imag() != 0.0 || !(poles[0].real() < 0.0)) {
    return DesignStatus::failure(DesignError::bad_argument,
                                 "first pole (lambda of the surface) must be real and negative");
  }
  AdaptiveSmcDesign d;
  d.b = m.b_vector();
  const model::StateMatrix a = m.a_matrix();
  if (const auto st = core::place_poles<3>(a, d.b, poles, d.k_nominal); !st.ok()) return st;
  d.am = a - d.b * d.k_nominal;
  d.lambda = poles[0].real();
  model::StateVector s;
  const model::StateMatrix shifted = d.am - d.lambda * model::StateMatrix::Identity();
  if (const auto st = core::left_null_vector<3>(shifted, s); !st.ok()) return st;
  if (!(std::abs(s(model::kPitchRate)) > 1e-12)) {
    return DesignStatus::failure(DesignError::not_controllable, "s^T b = 0: surface not reachable");
  }
  s /= std::abs(s(model::kPitchRate));
  if (s.dot(d.b) < 0.0) s = -s;
  d.s = s;
  d.s_t_b = s.dot(d.b);
  out = d;
  return DesignStatus::success();
}

AdaptiveSlidingModeController::AdaptiveSlidingModeController(const AdaptiveSmcDesign& design,
                                                             const AdaptiveSmcGains& gains,
                                                             double period_s) noexcept
    : design_(design), gains_(gains), period_(period_s), k_hat_(design.k_nominal) {
  k_hat_ = k_hat_.cwiseMax(gains_.k_lower).cwiseMin(gains_.k_upper);
}

double AdaptiveSlidingModeController::step(const model::StateVector& x) noexcept {
  if (!x.allFinite()) {
    sigma_ = 0.0;
    return 0.0;
  }
  sigma_ = design_.s.dot(x);
  const double raw = -k_hat_.dot(x) - gains_.kn * core::satsgn(sigma_, gains_.phi);
  // Anti-windup: eq. 31 assumes delta is applied as computed. While the plane is at its limit the
  // gradient mu sigma x (large: x holds the whole depth error) would adapt K_hat to a law that is
  // not being flown, so K_hat holds then.
  const bool limited = std::abs(raw) > gains_.plane_limit_rad;
  if (!limited) {
    k_hat_ += period_ * gains_.mu * sigma_ * x.transpose();
    k_hat_ = k_hat_.cwiseMax(gains_.k_lower).cwiseMin(gains_.k_upper);  // the projection (header)
  }
  return core::saturate(raw, gains_.plane_limit_rad);
}

double AdaptiveSlidingModeController::lyapunov(const model::StateVector& x,
                                               const model::StateRow& k_true) const noexcept {
  const double sigma = design_.s.dot(x);
  return 0.5 * (sigma * sigma + design_.s_t_b / gains_.mu * (k_true - k_hat_).squaredNorm());
}

}  // namespace divepilot::control
