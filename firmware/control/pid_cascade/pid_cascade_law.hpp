#pragma once
// The PID-cascade baseline as an entry of the law registry (control/law_context.hpp).

#include <optional>

#include "control/law_context.hpp"
#include "control/law_section.hpp"
#include "control/pid_cascade/pid_cascade.hpp"

namespace divepilot::control {

struct PidCascadeLaw {
  using Controller = PidCascade;
  // Its pitch set point limit and plane limit are the autopilot's (LawContext), not its table's.
  using Params = PidCascadeGains;
  static constexpr LawInfo info{
      "pid_cascade",
      "baseline: depth PID -> pitch set point -> pitch PID -> plane, as DUNE, MOOS-IvP and Fossen's simulator fly",
      "pid_cascade"};
  static void read(LawSection& s, Params& p) noexcept;
  static core::DesignStatus make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept;
};

}  // namespace divepilot::control
