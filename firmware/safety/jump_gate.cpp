#include "safety/jump_gate.hpp"

#include <cmath>

namespace divepilot::safety {

bool JumpGate::is_jump(double value, double stamp_s) const noexcept {
  if (!have_reference_ || max_rate_per_s_ <= 0.0) return false;
  // A stamp older than the reference (clock step) allows no motion beyond the allowance.
  const double dt = std::fmax(stamp_s - reference_stamp_s_, 0.0);
  return std::fabs(value - reference_) > max_rate_per_s_ * dt + allowance_;
}

void JumpGate::accept(double value, double stamp_s) noexcept {
  reference_ = value;
  reference_stamp_s_ = stamp_s;
  have_reference_ = true;
}

}  // namespace divepilot::safety
