#pragma once
// Slew-rate limiter: the output follows the input but moves at most rate*dt per step.

namespace divepilot::core {

class RateLimiter {
 public:
  /// max_rate in units/s (> 0), period in s (> 0). Non-positive values make the limiter a pass-through.
  RateLimiter(double max_rate, double period_s, double initial = 0.0) noexcept;

  /// Advance one step towards `target`. A NaN target holds the last output.
  double step(double target) noexcept;
  void reset(double value) noexcept { y_ = value; }
  [[nodiscard]] double value() const noexcept { return y_; }

 private:
  double max_step_;
  double y_;
};

}  // namespace divepilot::core
