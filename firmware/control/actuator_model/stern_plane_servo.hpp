#pragma once
// The stern-plane servo (Jia2012, eq. 9: T_E delta' + delta = K_E delta_r) with the position
// limit, the slew-rate limit and an optional deadband of real servos. One model for both sides:
// the core steps it once per cycle to know the angle actually flown (observers, identification,
// anti-windup, the health monitor's jam/slow checks against the feedback); the simulator steps
// the same servo_step() per RK4 sub-step as the vehicle's servo, with its faults on top
// (sil/physics/stern_plane_servo.hpp).
// The defaults are generic (a 0.4 rad plane slewing at 20 deg/s); a vehicle's configuration and
// scenario set its own (sil/scenarios/remus100-default.autopilot.toml: REMUS 100's, with sources).

namespace divepilot::control {

struct SternPlaneServoParams {
  double limit_rad{0.4};
  double rate_limit_rad_per_s{0.35};  // 0: no rate limit
  double time_constant_s{0.1};        // T_E; 0: no lag
  double gain{1.0};                   // K_E
  double deadband_rad{0.0};  // the servo does not move for position errors below this
};

/// The part of the lag's error removed over a step h with the command held: 1 - e^(-h/T_E)
/// (1 without lag), the exact solution of the first-order lag.
[[nodiscard]] double servo_lag_fraction(double time_constant_s, double h_s) noexcept;

struct ServoStep {
  double angle_rad;
  bool rate_limited;
};

/// One step of length h from `angle_rad` with the command held: the command is clipped to the
/// limit and scaled by K_E, the lag moves `lag_fraction` of the way there (servo_lag_fraction), the
/// move is clipped to rate_limit_rad_per_s * h (0: no limit) and the angle to the limit. Errors
/// within the deadband and non-finite commands hold the angle.
[[nodiscard]] ServoStep servo_step(const SternPlaneServoParams& p, double lag_fraction, double rate_limit_rad_per_s,
                                   double angle_rad, double command_rad, double h_s) noexcept;

/// The core's servo: servo_step at the control period.
class SternPlaneServo {
 public:
  SternPlaneServo(const SternPlaneServoParams& params, double period_s, double initial_rad = 0.0) noexcept;

  /// One cycle with the command held: returns the predicted angle at the end of the cycle.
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
