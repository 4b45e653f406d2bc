#pragma once
// One PID element with the guards of PX4's PID library (src/lib/pid): a non-finite input gives
// zero output and leaves the state alone; the derivative acts on the measured rate, not on the
// error (no kick on a set-point step); the integral is kept only while finite and, while the
// output is saturated, may only shrink (conditional integration, the anti-windup of Astrom &
// Hagglund, "Advanced PID Control", 2006, sec. 3.5). Plain values, no heap.

namespace divepilot::control {

struct PidGains {
  double kp{0.0};  // output units per error unit
  double ki{0.0};  // output units per error unit and second
  double kd{0.0};  // output units per measured-rate unit
};

class Pid {
 public:
  Pid() = default;
  Pid(const PidGains& gains, double output_limit) noexcept : gains_(gains), limit_(output_limit) {}

  /// u = sat(kp e + I - kd rate), I' = ki e (not while that would deepen a saturation).
  /// Returns 0 and changes nothing when e, rate or dt is not finite (or dt <= 0).
  double step(double error, double measured_rate, double dt) noexcept;

  /// Bumpless transfer: the integral that makes the output `u` for this error and rate.
  void preset(double u, double error, double measured_rate) noexcept;
  void reset() noexcept { integral_ = 0.0; }

  [[nodiscard]] double integral() const noexcept { return integral_; }
  [[nodiscard]] bool saturated() const noexcept { return saturated_; }
  [[nodiscard]] const PidGains& gains() const noexcept { return gains_; }
  [[nodiscard]] double limit() const noexcept { return limit_; }

 private:
  PidGains gains_{};
  double limit_{0.0};
  double integral_{0.0};  // in output units
  bool saturated_{false};
};

}  // namespace divepilot::control
