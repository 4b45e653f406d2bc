#include "control/smc/smc_law.hpp"

#include "control/smc/sliding_mode_design.hpp"

namespace divepilot::control {

void SmcLaw::read(LawSection& s, Params& p) noexcept {
  s.poles("poles_per_s", p.poles.data(), 3);
  s.number("kn_rad", p.gains.kn, 0.0, 100.0, "0 .. 100 rad");
  s.number("phi", p.gains.phi, 0.0, 1e6, ">= 0 (0: pure sign)");
  s.number("plane_limit_rad", p.gains.plane_limit_rad, 0.0, 1.6, "0 .. 1.6 rad");
  s.number("reference_feedforward", p.gains.reference_feedforward, 0.0, 1.0,
           "0 .. 1 (0: regulate to the reference's depth, Cristi1990; 1: track the reference's state)");
  s.number("plane_filter_s", p.gains.plane_filter_s, 0.0, 10.0, "0 .. 10 s (0: no filter, Cristi1990)");
  s.number("integral_pole_per_s", p.integral_pole_per_s, -10.0, 0.0,
           "-10 .. 0 1/s (0: no integral action, Cristi1990; < 0: the depth error's integral on the surface, with this pole)");
}

core::DesignStatus SmcLaw::make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept {
  SlidingModeDesign sd;
  const auto st = p.integral_pole_per_s < 0.0
                       ? design_sliding_mode_integral(ctx.model, p.poles, p.integral_pole_per_s, sd)
                       : design_sliding_mode(ctx.model, p.poles, sd);
  if (!st.ok()) return st;
  // The 4-state model's trim where it is the model of the depth loop's speed (so in its units too;
  // an absent table has an empty speed range).
  DiveTrim trim = dive_trim(sd);
  if (DiveTrim four; ctx.heave_pitch.valid_at(ctx.model.u0) && dive_trim(ctx.heave_pitch, four)) trim = four;
  out.emplace(sd, p.gains, trim);
  return core::DesignStatus::success();
}

}  // namespace divepilot::control
