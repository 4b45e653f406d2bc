#include "control/smc/sliding_mode_controller.hpp"

#include "core/saturation.hpp"

namespace divepilot::control {

SlidingModeController::SlidingModeController(const SlidingModeDesign& design,
                                             const SlidingModeGains& gains) noexcept
    : design_(design), gains_(gains) {}

double SlidingModeController::step(const model::StateVector& x) noexcept {
  if (!x.allFinite()) {
    sigma_ = 0.0;
    raw_ = 0.0;
    limited_ = false;
    return 0.0;
  }
  sigma_ = design_.s.dot(x);
  const double direction = design_.s_t_b < 0.0 ? -1.0 : 1.0;
  raw_ = -design_.k.dot(x) - direction * gains_.kn * core::satsgn(sigma_, gains_.phi);
  const double delta = core::saturate(raw_, gains_.plane_limit_rad);
  limited_ = delta != raw_;
  return delta;
}

}  // namespace divepilot::control
