#include "core/rate_limiter.hpp"

#include <cmath>

#include "core/saturation.hpp"

namespace divepilot::core {

RateLimiter::RateLimiter(double max_rate, double period_s, double initial) noexcept
    : max_step_((max_rate > 0.0 && period_s > 0.0) ? max_rate * period_s : 0.0), y_(initial) {}

double RateLimiter::step(double target) noexcept {
  if (std::isnan(target)) return y_;
  if (max_step_ <= 0.0) {
    y_ = target;
    return y_;
  }
  y_ += saturate(target - y_, max_step_);
  return y_;
}

}  // namespace divepilot::core
