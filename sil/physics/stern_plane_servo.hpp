#pragma once
// Stern-plane servo: commanded angle → actual angle through a first-order lag (Jia2012 eq. 9,
// T_E δ̇ + δ = K_E δ_r), a rate limit and a position limit.
//
// REMUS-class defaults: T = 0.1 s is the lag of Fossen's REMUS 100 models (PVS/MSS); ±15° is the
// PVS REMUS 100 fin limit (MSS uses 20°). No public REMUS source gives a fin rate (vehicles.toml:
// "not found"), so 60 °/s is a reasoned default: the no-load speed class of the small sealed
// servos in 20 cm AUV tail cones, and fast enough that the 0.1 s lag, not the rate, shapes steps
// below 6°. Override all three in the scenario for a measured actuator.

namespace divepilot::sil {

struct SternPlaneServoConfig {
  double time_constant_s = 0.1;
  double gain = 1.0;                  // K_E
  double rate_limit_rad_s = 1.0472;   // 60 °/s
  double limit_rad = 0.2618;          // 15°
};

class SternPlaneServo {
 public:
  explicit SternPlaneServo(const SternPlaneServoConfig& c, double initial_rad = 0.0) noexcept;

  // Advances by h with the command held: the lag is solved exactly over h (so the result does not
  // depend on the sub-step), then the change is clipped to rate·h and the angle to the limit.
  void step(double command_rad, double h) noexcept;
  [[nodiscard]] double angle_rad() const noexcept { return angle_; }

  // Faults (physics/actuator_faults.hpp): a jammed servo does not move whatever the command; a
  // slow one has its rate limit divided by `divisor` (>= 1; 1 is the healthy servo).
  void set_jammed(bool jammed) noexcept { jammed_ = jammed; }
  void set_rate_divisor(double divisor) noexcept { rate_divisor_ = divisor >= 1.0 ? divisor : 1.0; }
  [[nodiscard]] bool jammed() const noexcept { return jammed_; }
  [[nodiscard]] double rate_limit_rad_s() const noexcept { return c_.rate_limit_rad_s / rate_divisor_; }

 private:
  SternPlaneServoConfig c_;
  double angle_;
  bool jammed_ = false;
  double rate_divisor_ = 1.0;
};

}  // namespace divepilot::sil
