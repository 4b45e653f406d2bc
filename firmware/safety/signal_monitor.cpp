#include "safety/signal_monitor.hpp"

#include <cmath>

namespace divepilot::safety {

std::uint8_t SignalMonitor::evaluate(double value, double stamp_s, double now_s) noexcept {
  std::uint8_t failed = 0;
  if (stamp_s < 0.0 || now_s - stamp_s > limits_.stale_after_s) failed |= kStale;
  if (stamp_s < 0.0) return failed;
  if (!std::isfinite(value)) return static_cast<std::uint8_t>(failed | kNonFinite);
  if (value < limits_.min || value > limits_.max) failed |= kOutOfRange;

  const bool fresh = stamp_s != last_stamp_s_;
  if (fresh && have_last_) {
    const double dt = stamp_s - last_stamp_s_;
    if (limits_.max_rate_per_s > 0.0 && dt > 0.0 &&
        std::fabs(value - last_value_) > limits_.max_rate_per_s * dt + limits_.rate_noise_allowance) {
      failed |= kRate;
    }
  }
  if (fresh) {
    if (!have_last_ || std::fabs(value - reference_value_) > limits_.stuck_epsilon) {
      reference_value_ = value;
      unchanged_since_s_ = stamp_s;
    }
    last_stamp_s_ = stamp_s;
    last_value_ = value;
    have_last_ = true;
  }
  if (limits_.stuck_after_s > 0.0 && (failed & kStale) == 0 &&
      stamp_s - unchanged_since_s_ > limits_.stuck_after_s) {
    failed |= kStuck;
  }
  return failed;
}

}  // namespace divepilot::safety
