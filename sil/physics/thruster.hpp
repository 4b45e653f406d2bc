#pragma once
// Thruster shaft-speed dynamics, Jia2012 eq. 8: T_M Ṅ + N = K_M N_r, with the commanded speed
// clipped to ±rpm_max. Defaults: T_M = 1 s and 1525 rpm are the propeller time constant and rpm
// limit of Fossen's REMUS 100 model (PVS); the thrust it makes is the vehicle's n|n| law.

namespace divepilot::sil {

struct ThrusterConfig {
  double time_constant_s = 1.0;
  double gain = 1.0;  // K_M
  double rpm_max = 1525.0;
};

class Thruster {
 public:
  explicit Thruster(const ThrusterConfig& c, double initial_rpm = 0.0) noexcept;

  // Exact solution of the lag over h with the command held.
  void step(double command_rpm, double h) noexcept;
  [[nodiscard]] double rpm() const noexcept { return rpm_; }
  [[nodiscard]] double shaft_speed_rad_s() const noexcept;

  // Fault (physics/actuator_faults.hpp): a lost motor makes no torque, so the shaft runs down
  // through the same lag towards 0 whatever the command.
  void set_lost(bool lost) noexcept { lost_ = lost; }
  [[nodiscard]] bool lost() const noexcept { return lost_; }

 private:
  ThrusterConfig c_;
  double rpm_;
  bool lost_ = false;
};

}  // namespace divepilot::sil
