#include "control/csmc/csmc_law.hpp"

namespace divepilot::control {

void CsmcLaw::read(LawSection& s, Params& p) noexcept {
  s.number("k_depth_m_s", p.k_depth_m_s, 0.0, 10.0, "0 .. 10 m/s");
  s.number("k_pitch_rad_s", p.k_pitch_rad_s, 0.0, 10.0, "0 .. 10 rad/s");
  s.number("k_rate_rad_s2", p.k_rate_rad_s2, 0.0, 100.0, "0 .. 100 rad/s^2");
  s.number("c_depth_per_s", p.c_depth, 0.0, 10.0, "0 .. 10 1/s");
  s.number("c_pitch_per_s", p.c_pitch, 0.0, 10.0, "0 .. 10 1/s");
  s.number("c_rate_per_s", p.c_rate, 0.0, 10.0, "0 .. 10 1/s");
}

core::DesignStatus CsmcLaw::make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept {
  const model::DivePlaneModel& m = ctx.model;
  if (!m.finite() || m.b == 0.0 || !(m.u0 > 0.0)) {
    return core::DesignStatus::failure(core::DesignError::bad_argument, "csmc needs a design model with b != 0 and u0 > 0");
  }
  if (!(ctx.plane_limit_rad() > 0.0) || !(ctx.max_pitch_rad > 0.0)) {
    return core::DesignStatus::failure(core::DesignError::bad_argument, "csmc needs a plane limit and a pitch limit > 0");
  }
  out.emplace(p, m, SosmLimits{ctx.plane_limit_rad(), ctx.max_pitch_rad});
  return core::DesignStatus::success();
}

}  // namespace divepilot::control
