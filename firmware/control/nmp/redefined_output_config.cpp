#include "control/nmp/redefined_output_config.hpp"

namespace divepilot::control {

void read_redefined_output_common(LawSection& s, PitchHoldParams& pitch, double& offset_feedforward,
                                  double& plane_filter_s) noexcept {
  s.numbers("pitch_poles_per_s", pitch.poles.data(), 3, kRealPoleMin, kRealPoleMax, kRealPoles);
  s.number("offset_feedforward", offset_feedforward, 0.0, 1.0,
           "0 (off) .. 1 (all of the 4-state observer's plane offset)");
  s.number("plane_filter_s", plane_filter_s, 0.0, 10.0, "0 (off) .. 10 s");
}

core::DesignStatus make_pitch_hold(const LawContext& ctx, PitchHoldParams p, PitchHold& out) noexcept {
  p.plane_limit_rad = ctx.plane_limit_rad();
  return out.init(ctx.heave_pitch, p, ctx.period_s);
}

}  // namespace divepilot::control
