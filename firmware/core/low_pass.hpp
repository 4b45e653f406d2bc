#pragma once
// First-order low-pass filter tau dy/dt + y = u, discretised exactly for a held input (ZOH).

namespace divepilot::core {

class LowPass {
 public:
  /// time_constant_s <= 0 gives a pass-through. period_s > 0.
  LowPass(double time_constant_s, double period_s, double initial = 0.0) noexcept;

  /// y(k+1) = y(k) + (1 - e^(-T/tau)) (u - y(k)). A non-finite input holds the output, so one bad
  /// sample cannot poison the state for ever.
  double step(double input) noexcept;
  void reset(double value) noexcept { y_ = value; }
  [[nodiscard]] double value() const noexcept { return y_; }
  [[nodiscard]] double alpha() const noexcept { return alpha_; }

 private:
  double alpha_;
  double y_;
};

}  // namespace divepilot::core
