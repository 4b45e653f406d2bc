#include "control/nmp/inverse_servo_law.hpp"

namespace divepilot::control {

void InverseServoLaw::read(LawSection& s, Params& p) noexcept {
  s.numbers("poles_per_s", p.depth.poles.data(), 4, kRealPoleMin, kRealPoleMax, kRealPoles);
  s.number_or_word("servo_omega_rad_s", p.depth.servo_omega_rad_s, p.depth.servo_auto, "auto", 0.0, 10.0,
                   "0 (servocompensator off) .. 10 rad/s, the encounter frequency, or \"auto\" (measured on line)");
  s.number("servo_auto_min_rad_s", p.depth.wave.min_rad_s, 0.05, 5.0, "0.05 .. 5 rad/s, below servo_auto_max_rad_s");
  s.number("servo_auto_max_rad_s", p.depth.wave.max_rad_s, 0.05, 5.0, "0.05 .. 5 rad/s, above servo_auto_min_rad_s");
  if (!(p.depth.wave.max_rad_s > p.depth.wave.min_rad_s)) {
    s.fail("servo_auto_max_rad_s", "not above servo_auto_min_rad_s", "servo_auto_min_rad_s < servo_auto_max_rad_s");
  }
  s.number("servo_auto_min_amplitude_rad", p.depth.wave.min_amplitude, 1e-4, 0.5,
           "1e-4 .. 0.5 rad of plane motion at which a sea is felt");
  s.number("servo_weight", p.depth.servo_weight, 1e-6, 1e6, "1e-6 .. 1e6 (LQR weight on the error, its integral, the servo states)");
  s.number("servo_effort", p.depth.servo_effort, 1e-6, 1e6, "1e-6 .. 1e6 (LQR weight on v)");
  read_redefined_output_common(s, p.pitch, p.offset_feedforward, p.plane_filter_s);
}

core::DesignStatus InverseServoLaw::make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept {
  return make_redefined_output_law(ctx, p, out);
}

}  // namespace divepilot::control
