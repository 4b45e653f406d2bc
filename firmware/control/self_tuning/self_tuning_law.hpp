#pragma once
// The self-tuning SMC (Cristi1990: RLS/IV identification and on-line re-design) as an entry of
// the law registry (control/law_context.hpp). Its table is [identification]; it starts from the
// plain SMC's design and flies the plain SMC's gains.

#include <optional>

#include "control/law_context.hpp"
#include "control/law_section.hpp"
#include "control/self_tuning/self_tuning_smc.hpp"

namespace divepilot::control {

struct SelfTuningSmcLaw {
  using Controller = SelfTuningSmc;
  // period_s, u0, poles and initial follow the cycle, the design model and [smc] (make()).
  using Params = SelfTuningConfig;
  static constexpr LawInfo info{
      "self_tuning_smc", "SMC re-designed on line from the RLS/IV identification of the pitch ARX model (Cristi1990)",
      "identification"};
  static void read(LawSection& s, Params& p) noexcept;
  static core::DesignStatus make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept;
};

}  // namespace divepilot::control
