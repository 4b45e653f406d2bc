#pragma once
// Chockalingam's sliding mode control of the redefined depth output (integral_smc.hpp) as an entry
// of the law registry (control/law_context.hpp). Designs on [vehicle.heave_pitch_model] and flies
// on the full-order observer's estimate, as inverse_servo does.

#include <optional>

#include "control/law_context.hpp"
#include "control/law_section.hpp"
#include "control/nmp/integral_smc.hpp"
#include "control/nmp/redefined_output_config.hpp"
#include "control/nmp/redefined_output_law.hpp"

namespace divepilot::control {

struct IntegralSmcLaw {
  using Controller = RedefinedOutputLaw<IntegralSmc>;
  using Params = RedefinedOutputLawParams<IntegralSmcParams>;
  static constexpr LawInfo info{
      "ismc", "Chockalingam: integral sliding mode on the redefined (minimum-phase) depth output, sat(S/eps)",
      "ismc", true};
  static void read(LawSection& s, Params& p) noexcept;
  static core::DesignStatus make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept;
};

}  // namespace divepilot::control
