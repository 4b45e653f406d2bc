#include "core/saturation.hpp"

namespace divepilot::core {

double clamp(double x, double lo, double hi) noexcept {
  if (!(x >= lo)) return lo;  // also catches NaN
  if (x > hi) return hi;
  return x;
}

double saturate(double x, double limit) noexcept { return clamp(x, -limit, limit); }

double satsgn(double sigma, double phi) noexcept {
  if (phi <= 0.0) {
    if (sigma > 0.0) return 1.0;
    if (sigma < 0.0) return -1.0;
    return 0.0;
  }
  return clamp(sigma / phi, -1.0, 1.0);
}

}  // namespace divepilot::core
