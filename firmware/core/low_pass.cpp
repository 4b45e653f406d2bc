#include "core/low_pass.hpp"

#include <cmath>

namespace divepilot::core {

LowPass::LowPass(double time_constant_s, double period_s, double initial) noexcept
    : alpha_((time_constant_s > 0.0 && period_s > 0.0) ? -std::expm1(-period_s / time_constant_s)
                                                         : 1.0),
      y_(initial) {}

double LowPass::step(double input) noexcept {
  if (!std::isfinite(input)) return y_;
  y_ += alpha_ * (input - y_);
  return y_;
}

}  // namespace divepilot::core
