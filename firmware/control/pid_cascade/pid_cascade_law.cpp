#include "control/pid_cascade/pid_cascade_law.hpp"

namespace divepilot::control {

// All gains >= 0: the signs come from the design model (pid_cascade.hpp).
void PidCascadeLaw::read(LawSection& s, Params& p) noexcept {
  s.number("depth_kp_rad_per_m", p.depth.kp, 0.0, 100.0, "0 .. 100 rad/m");
  s.number("depth_ki_rad_per_m_s", p.depth.ki, 0.0, 100.0, "0 .. 100 rad/(m s)");
  s.number("depth_kd_rad_s_per_m", p.depth.kd, 0.0, 100.0, "0 .. 100 rad s/m");
  s.number("pitch_kp", p.pitch.kp, 0.0, 100.0, "0 .. 100 rad/rad");
  s.number("pitch_ki_per_s", p.pitch.ki, 0.0, 100.0, "0 .. 100 1/s");
  s.number("pitch_kd_s", p.pitch.kd, 0.0, 100.0, "0 .. 100 s");
}

core::DesignStatus PidCascadeLaw::make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept {
  if (!(ctx.period_s > 0.0)) {
    return core::DesignStatus::failure(core::DesignError::bad_argument, "cycle period must be > 0");
  }
  Params g = p;
  g.plane_limit_rad = ctx.plane_limit_rad();
  g.max_pitch_rad = ctx.max_pitch_rad;
  out.emplace(g, ctx.model.b, ctx.period_s);
  return core::DesignStatus::success();
}

}  // namespace divepilot::control
