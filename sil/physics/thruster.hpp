#pragma once
// The simulated vehicle's thruster: the firmware's shaft model (control::shaft_step, Jia2012
// eq. 8, one set of parameters and defaults for both sides) stepped per RK4 sub-step, with a
// lost motor on top. The thrust it makes is the vehicle's n|n| law.

#include "control/actuator_model/thruster_shaft.hpp"

namespace divepilot::sil {

class Thruster {
 public:
  explicit Thruster(const control::ThrusterShaftParams& p, double initial_rpm = 0.0) noexcept;

  // Exact solution of the lag over h with the command held.
  void step(double command_rpm, double h) noexcept;
  [[nodiscard]] double rpm() const noexcept { return rpm_; }
  [[nodiscard]] double shaft_speed_rad_s() const noexcept;

  // Fault (physics/actuator_faults.hpp): a lost motor makes no torque, so the shaft runs down
  // through the same lag towards 0 whatever the command (and whatever rpm_min).
  void set_lost(bool lost) noexcept { lost_ = lost; }
  [[nodiscard]] bool lost() const noexcept { return lost_; }

 private:
  control::ThrusterShaftParams p_;
  double rpm_;
  double h_ = 0.0;    // the sub-step lag_ was computed for
  double lag_ = 1.0;  // control::shaft_lag_fraction(T_M, h_)
  bool lost_ = false;
};

}  // namespace divepilot::sil
