#include "control/nmp/integral_smc_law.hpp"

#include "control/nmp/redefined_output_config.hpp"

namespace divepilot::control {

void IntegralSmcLaw::read(LawSection& s, Params& p) noexcept {
  s.numbers("poles_per_s", p.depth.poles.data(), 3, kRealPoleMin, kRealPoleMax, kRealPoles);
  s.number("k1_per_s", p.depth.k1_per_s, 1e-3, 100.0, "0.001 .. 100 1/s");
  s.number("k2_m_s3", p.depth.k2_m_s3, 0.0, 100.0, "0 .. 100 m/s^3");
  s.number("epsilon_m_s2", p.depth.epsilon_m_s2, 1e-6, 100.0, "1e-6 .. 100 m/s^2");
  read_redefined_output_common(s, p.pitch, p.offset_feedforward, p.plane_filter_s);
}

core::DesignStatus IntegralSmcLaw::make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept {
  if (!ctx.heave_pitch.finite() || ctx.heave_pitch.b.isZero(0.0)) {
    return core::DesignStatus::failure(core::DesignError::bad_argument,
                                       "ismc needs [vehicle.heave_pitch_model] (the 4-state model)");
  }
  // It inverts the chain from the plane to ⃛ya: a step in the reference would ask for an
  // impulse (and, clipped, leave an open-loop unstable pitch to itself).
  if (!ctx.guidance) {
    return core::DesignStatus::failure(core::DesignError::bad_argument,
                                       "ismc needs guidance.enabled (the reference and its three derivatives)");
  }
  IntegralSmcParams dp = p.depth;
  dp.plane_limit_rad = ctx.plane_limit_rad();
  IntegralSmc depth;
  if (const auto st = depth.init(ctx.heave_pitch, dp, ctx.period_s); !st.ok()) return st;
  PitchHold pitch;
  if (const auto st = make_pitch_hold(ctx, p.pitch, pitch); !st.ok()) return st;
  out.emplace(depth, pitch, p.offset_feedforward, p.plane_filter_s, ctx.period_s);
  return core::DesignStatus::success();
}

}  // namespace divepilot::control
