#pragma once
// Thruster shaft speed (Jia2012, eq. 8: T_M N' + N = K_M N_r) with the rpm limits. One model for
// both sides: the core steps it per cycle (the expected rpm the health monitor checks the
// feedback against), the simulator per RK4 sub-step (sil/physics/thruster.hpp, a lost motor on
// top). Generic defaults (no reverse); a vehicle's files set its own.

namespace divepilot::control {

struct ThrusterShaftParams {
  double time_constant_s{0.5};  // T_M; 0: no lag
  double gain{1.0};             // K_M
  double rpm_min{0.0};
  double rpm_max{1500.0};
};

/// 1 - e^(-h/T_M) (1 without lag): the exact first-order response over h with the command held.
[[nodiscard]] double shaft_lag_fraction(double time_constant_s, double h_s) noexcept;

/// One step from `rpm`: the command is held inside [rpm_min, rpm_max] and scaled by K_M, the lag
/// moves `lag_fraction` of the way there, the speed stays inside the limits; NaN holds the speed.
[[nodiscard]] double shaft_step(const ThrusterShaftParams& p, double lag_fraction, double rpm,
                                double command_rpm) noexcept;

/// The core's thruster: shaft_step at the control period.
class ThrusterShaft {
 public:
  ThrusterShaft(const ThrusterShaftParams& params, double period_s, double initial_rpm = 0.0) noexcept;

  /// One cycle with the command held; returns the predicted rpm.
  double step(double command_rpm) noexcept;
  void reset(double rpm) noexcept { rpm_ = rpm; }
  [[nodiscard]] double rpm() const noexcept { return rpm_; }

 private:
  ThrusterShaftParams p_;
  double lag_fraction_;
  double rpm_;
};

}  // namespace divepilot::control
