#include "control/smc/sliding_mode_controller.hpp"

#include <algorithm>
#include <cmath>

#include "core/saturation.hpp"

namespace divepilot::control {

SlidingModeController::SlidingModeController(const SlidingModeDesign& design,
                                             const SlidingModeGains& gains) noexcept
    : design_(design), gains_(gains), trim_(dive_trim(design)) {}

SlidingModeController::SlidingModeController(const SlidingModeDesign& design, const SlidingModeGains& gains,
                                             const DiveTrim& trim) noexcept
    : design_(design), gains_(gains), trim_(trim) {}

double SlidingModeController::step(const LawInput& in) noexcept {
  const double delta = unfiltered_step(in);
  if (!(gains_.plane_filter_s > 0.0)) return delta;
  if (!filter_primed_) {
    filtered_ = std::isfinite(in.previous_plane_rad) ? in.previous_plane_rad : 0.0;
    filter_primed_ = true;
  }
  // Exact ZOH of tau y' = u - y; the dt is the input's (fixed in flight).
  filtered_ += (1.0 - std::exp(-in.dt_s / gains_.plane_filter_s)) * (delta - filtered_);
  return filtered_;
}

double SlidingModeController::unfiltered_step(const LawInput& in) noexcept {
  model::StateVector x = in.error;
  double feedforward = 0.0;
  if (gains_.reference_feedforward > 0.0 && in.depth_style) {
    const ReferenceState r = reference_state(design_, trim_, in.reference);
    const double f = gains_.reference_feedforward;
    x -= f * r.offset;
    feedforward = f * r.plane_rad;
  }
  if (design_.s_integral == 0.0) return step(x, feedforward);
  if (!in.depth_style) {
    // PITCH style regulates no depth: zeta is out of sigma, and taken up afresh on return.
    integrating_ = false;
    zeta_ = 0.0;
    return step(x, feedforward);
  }
  if (!integrating_) {
    const double plane = reset_pending_ ? plane_at_reset_ : in.previous_plane_rad;
    zeta_ = zeta_flying(x, feedforward, plane);
    integrating_ = true;
    reset_pending_ = false;
  }
  const double delta = step(x, feedforward);
  if (!limited_ && x.allFinite()) zeta_ += x(model::kDepth) * in.dt_s;
  return delta;
}

void SlidingModeController::reset(const LawInput&, double plane_now_rad) noexcept {
  filtered_ = std::isfinite(plane_now_rad) ? plane_now_rad : 0.0;
  filter_primed_ = true;
  integrating_ = false;
  reset_pending_ = true;
  plane_at_reset_ = plane_now_rad;
}

double SlidingModeController::zeta_flying(const model::StateVector& x, double feedforward_rad,
                                          double plane_rad) const noexcept {
  // Inside the layer the law is linear in zeta: ff - k x - dir kn (s^T x + s_i zeta) / phi = plane.
  if (!(gains_.kn > 0.0) || !(gains_.phi > 0.0) || !x.allFinite() || !std::isfinite(plane_rad)) return 0.0;
  const double direction = design_.s_t_b < 0.0 ? -1.0 : 1.0;
  const double g =
      std::clamp((feedforward_rad - design_.k.dot(x) - plane_rad) / (direction * gains_.kn), -1.0, 1.0);
  return (g * gains_.phi - design_.s.dot(x)) / design_.s_integral;
}

double SlidingModeController::step(const model::StateVector& x, double feedforward_rad) noexcept {
  if (!x.allFinite()) {
    sigma_ = 0.0;
    raw_ = 0.0;
    limited_ = false;
    return 0.0;
  }
  sigma_ = design_.s.dot(x) + design_.s_integral * zeta_;
  const double direction = design_.s_t_b < 0.0 ? -1.0 : 1.0;
  raw_ = feedforward_rad - design_.k.dot(x) - direction * gains_.kn * core::satsgn(sigma_, gains_.phi);
  const double delta = core::saturate(raw_, gains_.plane_limit_rad);
  limited_ = delta != raw_;
  return delta;
}

}  // namespace divepilot::control
