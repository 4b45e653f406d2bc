#pragma once
// Yang2016's fast smooth second-order sliding mode with the RHNN disturbance observer as an entry
// of the law registry (control/law_context.hpp).

#include <optional>

#include "control/law_context.hpp"
#include "control/law_section.hpp"
#include "control/sosm/sosm_rhnn.hpp"

namespace divepilot::control {

struct SosmRhnnLaw {
  using Controller = SosmRhnn;
  using Params = SosmRhnnParams;
  static constexpr LawInfo info{
      "sosm_rhnn",
      "Yang2016: fast smooth second-order sliding mode, depth -> pitch -> pitch rate, RHNN disturbance observer",
      "sosm_rhnn"};
  static void read(LawSection& s, Params& p) noexcept;
  static core::DesignStatus make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept;
};

}  // namespace divepilot::control
