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

core::DesignStatus check_redefined_output_context(const LawContext& ctx) noexcept {
  if (!ctx.heave_pitch.finite() || ctx.heave_pitch.b.isZero(0.0)) {
    return core::DesignStatus::failure(core::DesignError::bad_argument,
                                       "inverse_servo and ismc need [vehicle.heave_pitch_model] (the 4-state model)");
  }
  // They invert the chain from the plane to ⃛ya: a step in the reference would ask for an impulse
  // (and, clipped, leave an open-loop unstable pitch to itself: the allocation test's REMUS ran away).
  if (!ctx.guidance) {
    return core::DesignStatus::failure(core::DesignError::bad_argument,
                                       "inverse_servo and ismc need guidance.enabled (the reference and its three derivatives)");
  }
  return core::DesignStatus::success();
}

}  // namespace divepilot::control
