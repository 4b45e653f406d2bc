#pragma once
// Cristi1990's adaptive sliding-mode law (sec. IV) as an entry of the law registry
// (control/law_context.hpp).

#include <optional>

#include "control/adaptive_smc/adaptive_sliding_mode.hpp"
#include "control/law_context.hpp"
#include "control/law_section.hpp"

namespace divepilot::control {

struct AdaptiveSmcParams {
  core::Poles<3> poles{-0.5, -0.25, -0.27};  // the first is lambda, the surface's decay rate
  AdaptiveSmcGains gains{};                  // its plane limit is the autopilot's (LawContext)
};

struct AdaptiveSmcLaw {
  using Controller = AdaptiveSlidingModeController;
  using Params = AdaptiveSmcParams;
  static constexpr LawInfo info{"adaptive_smc", "sliding-mode control with gains adapted on line (Cristi1990 sec. IV)",
                                "adaptive_smc"};
  static void read(LawSection& s, Params& p) noexcept;
  static core::DesignStatus make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept;
};

}  // namespace divepilot::control
