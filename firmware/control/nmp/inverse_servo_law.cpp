#include "control/nmp/inverse_servo_law.hpp"

#include "control/nmp/redefined_output_config.hpp"

namespace divepilot::control {
void InverseServoLaw::read(LawSection& s, Params& p) noexcept {
  s.numbers("poles_per_s", p.depth.poles.data(), 4, kRealPoleMin, kRealPoleMax, kRealPoles);
  s.number("servo_omega_rad_s", p.depth.servo_omega_rad_s, 0.0, 10.0,
           "0 (servocompensator off) .. 10 rad/s, the encounter frequency");
  s.number("servo_weight", p.depth.servo_weight, 1e-6, 1e6, "1e-6 .. 1e6 (LQR weight on the error, its integral, the servo states)");
  s.number("servo_effort", p.depth.servo_effort, 1e-6, 1e6, "1e-6 .. 1e6 (LQR weight on v)");
  read_redefined_output_common(s, p.pitch, p.offset_feedforward, p.plane_filter_s);
}

core::DesignStatus InverseServoLaw::make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept {
  if (!ctx.heave_pitch.finite() || ctx.heave_pitch.b.isZero(0.0)) {
    return core::DesignStatus::failure(core::DesignError::bad_argument,
                                       "inverse_servo needs [vehicle.heave_pitch_model] (the 4-state model)");
  }
  // It inverts the chain from the plane to ⃛ya: a step in the reference would ask for an
  // impulse (and, clipped, leave an open-loop unstable pitch to itself).
  if (!ctx.guidance) {
    return core::DesignStatus::failure(core::DesignError::bad_argument,
                                       "inverse_servo needs guidance.enabled (the reference and its three derivatives)");
  }
  InverseServoParams dp = p.depth;
  dp.plane_limit_rad = ctx.plane_limit_rad();
  InverseServo depth;
  if (const auto st = depth.init(ctx.heave_pitch, dp, ctx.period_s); !st.ok()) return st;
  PitchHold pitch;
  if (const auto st = make_pitch_hold(ctx, p.pitch, pitch); !st.ok()) return st;
  out.emplace(depth, pitch, p.offset_feedforward, p.plane_filter_s, ctx.period_s);
  return core::DesignStatus::success();
}

}  // namespace divepilot::control
