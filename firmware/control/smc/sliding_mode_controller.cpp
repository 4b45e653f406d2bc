#include "control/smc/sliding_mode_controller.hpp"

#include "core/saturation.hpp"

namespace divepilot::control {

SlidingModeController::SlidingModeController(const SlidingModeDesign& design,
                                             const SlidingModeGains& gains) noexcept
    : design_(design), gains_(gains), trim_(dive_trim(design)) {}

SlidingModeController::SlidingModeController(const SlidingModeDesign& design, const SlidingModeGains& gains,
                                             const DiveTrim& trim) noexcept
    : design_(design), gains_(gains), trim_(trim) {}

double SlidingModeController::step(const LawInput& in) noexcept {
  if (!(gains_.reference_feedforward > 0.0) || !in.depth_style) return step(in.error, 0.0);
  const ReferenceState r = reference_state(design_, trim_, in.reference);
  const double f = gains_.reference_feedforward;
  return step(in.error - f * r.offset, f * r.plane_rad);
}

double SlidingModeController::step(const model::StateVector& x, double feedforward_rad) noexcept {
  if (!x.allFinite()) {
    sigma_ = 0.0;
    raw_ = 0.0;
    limited_ = false;
    return 0.0;
  }
  sigma_ = design_.s.dot(x);
  const double direction = design_.s_t_b < 0.0 ? -1.0 : 1.0;
  raw_ = feedforward_rad - design_.k.dot(x) - direction * gains_.kn * core::satsgn(sigma_, gains_.phi);
  const double delta = core::saturate(raw_, gains_.plane_limit_rad);
  limited_ = delta != raw_;
  return delta;
}

}  // namespace divepilot::control
