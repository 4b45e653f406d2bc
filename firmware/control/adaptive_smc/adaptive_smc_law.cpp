#include "control/adaptive_smc/adaptive_smc_law.hpp"

namespace divepilot::control {

void AdaptiveSmcLaw::read(LawSection& s, Params& p) noexcept {
  constexpr double kBig = 1e6;
  AdaptiveSmcGains& g = p.gains;
  s.poles("poles_per_s", p.poles.data(), 3);
  s.number("kn_rad", g.kn, 0.0, 100.0, "0 .. 100 rad");
  s.number("phi", g.phi, 0.0, kBig, ">= 0");
  s.number("mu", g.mu, 0.0, kBig, ">= 0");
  s.numbers("k_lower", g.k_lower.data(), 3, -kBig, kBig, "array of 3 numbers [q, theta, z]");
  s.numbers("k_upper", g.k_upper.data(), 3, -kBig, kBig, "array of 3 numbers, >= k_lower");
  if ((g.k_upper.array() < g.k_lower.array()).any()) s.fail("k_upper", "below k_lower", "k_upper >= k_lower per entry");
}

core::DesignStatus AdaptiveSmcLaw::make(const LawContext& ctx, const Params& p,
                                        std::optional<Controller>& out) noexcept {
  AdaptiveSmcDesign ad;
  if (auto st = design_adaptive_smc(ctx.model, p.poles, ad); !st.ok()) return st;
  AdaptiveSmcGains g = p.gains;
  g.plane_limit_rad = ctx.plane_limit_rad();
  out.emplace(ad, g, ctx.period_s);
  return core::DesignStatus::success();
}

}  // namespace divepilot::control
