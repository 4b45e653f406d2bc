#pragma once
// Cristi1990's sliding-mode law as an entry of the law registry (control/law_context.hpp).

#include <optional>

#include "control/law_context.hpp"
#include "control/law_section.hpp"
#include "control/smc/sliding_mode_controller.hpp"
#include "control/smc/smc_params.hpp"

namespace divepilot::control {

struct SmcLaw {
  using Controller = SlidingModeController;
  using Params = SmcParams;
  static constexpr LawInfo info{
      "smc", "sliding-mode control designed by pole placement (Cristi1990), measured or observed states", "smc"};
  // smc.state_source is the autopilot's (which state every law flies on), read with the common keys.
  static void read(LawSection& s, Params& p) noexcept;
  static core::DesignStatus make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept;
};

}  // namespace divepilot::control
