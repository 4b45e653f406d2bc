#pragma once
// Yang2016's conventional sliding mode controller ("control scheme 1") as an entry of the law
// registry (control/law_context.hpp).

#include <optional>

#include "control/csmc/csmc.hpp"
#include "control/law_context.hpp"
#include "control/law_section.hpp"

namespace divepilot::control {

struct CsmcLaw {
  using Controller = Csmc;
  using Params = CsmcParams;
  static constexpr LawInfo info{
      "csmc", "Yang2016's comparison: first-order sliding mode on the same loops, sign switching (chattering plane)",
      "csmc"};
  static void read(LawSection& s, Params& p) noexcept;
  static core::DesignStatus make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept;
};

}  // namespace divepilot::control
