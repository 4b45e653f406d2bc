#pragma once
// Expected thruster shaft speed (Jia2012, eq. 8: T_M N' + N = K_M N_r) with the rpm limits.

namespace divepilot::control {

struct ThrusterShaftParams {
  double time_constant_s{0.5};  // T_M; 0: no lag
  double gain{1.0};             // K_M
  double rpm_min{0.0};
  double rpm_max{1500.0};
};

class ThrusterShaft {
 public:
  ThrusterShaft(const ThrusterShaftParams& params, double period_s, double initial_rpm = 0.0) noexcept;

  /// One cycle with the command held (exact first-order response); returns the predicted rpm.
  /// The command and the speed are both held inside [rpm_min, rpm_max]; NaN holds the speed.
  double step(double command_rpm) noexcept;
  void reset(double rpm) noexcept { rpm_ = rpm; }
  [[nodiscard]] double rpm() const noexcept { return rpm_; }

 private:
  ThrusterShaftParams p_;
  double lag_fraction_;
  double rpm_;
};

}  // namespace divepilot::control
