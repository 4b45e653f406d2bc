#include "control/sosm/fast_smooth_sosm.hpp"

#include <cmath>

namespace divepilot::control {
namespace {

// sgn(x) |x|^p, 0 at x = 0 (also for p = 0, where pow gives 1).
double signed_power(double x, double p) noexcept {
  return x == 0.0 ? 0.0 : std::copysign(std::pow(std::fabs(x), p), x);
}

}  // namespace

double FastSmoothSosm::rate(double sigma) const noexcept {
  return -g_.k1 * signed_power(sigma, (g_.m - 1.0) / g_.m) - g_.k2 * sigma + y_;
}

void FastSmoothSosm::advance(double sigma, double dt_s, bool hold) noexcept {
  const double dy = -g_.k3 * signed_power(sigma, (g_.m - 2.0) / g_.m) * dt_s;
  if (!hold || dy * y_ < 0.0) y_ += dy;  // held: only unwinding steps
}

}  // namespace divepilot::control
