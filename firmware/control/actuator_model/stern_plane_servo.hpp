#pragma once
// Expected stern-plane angle: the servo as the core believes it moves (Jia2012, eq. 9:
// T_E delta' + delta = K_E delta_r) with the position limit, the slew-rate limit and an optional
// deadband of real servos. Used to feed observers/identification with the angle actually flown,
// for anti-windup of integrating laws, and by the health monitor to detect a jammed or slow servo
// against its feedback (safety/health_monitor.cpp).

namespace divepilot::control {

struct SternPlaneServoParams {
  double limit_rad{0.4};
  double rate_limit_rad_per_s{0.35};  // 0: no rate limit
  double time_constant_s{0.1};        // T_E; 0: no lag
  double gain{1.0};                   // K_E
  double deadband_rad{0.0};           // the servo does not move for position errors below this
};

class SternPlaneServo {
 public:
  SternPlaneServo(const SternPlaneServoParams& params, double period_s, double initial_rad = 0.0) noexcept;

  /// One cycle with the command held: returns the predicted angle at the end of the cycle.
  /// Within the rate limit the lag is integrated exactly (1 - e^(-T/T_E)); a non-finite command
  /// holds the current angle.
  double step(double command_rad) noexcept;
  void reset(double angle_rad) noexcept { angle_ = angle_rad; }
  [[nodiscard]] double angle() const noexcept { return angle_; }
  [[nodiscard]] bool rate_limited() const noexcept { return rate_limited_; }

 private:
  SternPlaneServoParams p_;
  double period_;
  double lag_fraction_;
  double angle_;
  bool rate_limited_{false};
};

}  // namespace divepilot::control
