#pragma once
// The one list of control laws. Everything that names laws reads it: the configuration loader
// (autopilot.law, failsafe.fallback_law), --law and --list-laws of the binaries, the scenario
// loader, tools/sil. Adding a law: its folder under control/ (a class with step(const LawInput&),
// reset(const LawInput&, double plane_now_rad) and diagnostic()), its alternative in ControlLaw's
// variant (control_law.hpp), one line here and its factory in law_table.cpp.

#include <array>
#include <cstdint>
#include <string_view>

#include "core/design_status.hpp"

namespace divepilot::autopilot {

enum class Law : std::uint8_t { smc, adaptive_smc, self_tuning_smc, pid_cascade };

struct AutopilotConfig;
class ControlLaw;
/// Designs the law from the configuration into `law` (at init only: may take its time).
using LawFactory = core::DesignStatus (*)(const AutopilotConfig& config, ControlLaw& law) noexcept;

core::DesignStatus make_smc(const AutopilotConfig& config, ControlLaw& law) noexcept;
core::DesignStatus make_adaptive_smc(const AutopilotConfig& config, ControlLaw& law) noexcept;
core::DesignStatus make_self_tuning_smc(const AutopilotConfig& config, ControlLaw& law) noexcept;
core::DesignStatus make_pid_cascade(const AutopilotConfig& config, ControlLaw& law) noexcept;

struct LawEntry {
  Law id;
  std::string_view name;            // autopilot.law, --law
  std::string_view description;     // one line, for --list-laws
  std::string_view config_section;  // the configuration table holding its parameters
  LawFactory make;
};

inline constexpr std::array<LawEntry, 4> kLaws{{
    {Law::smc, "smc", "sliding-mode control designed by pole placement (Cristi1990), measured or observed states",
     "smc", &make_smc},
    {Law::adaptive_smc, "adaptive_smc", "sliding-mode control with gains adapted on line (Cristi1990 sec. IV)",
     "adaptive_smc", &make_adaptive_smc},
    {Law::self_tuning_smc, "self_tuning_smc",
     "SMC re-designed on line from the RLS/IV identification of the pitch ARX model (Cristi1990)", "identification",
     &make_self_tuning_smc},
    {Law::pid_cascade, "pid_cascade",
     "baseline: depth PID -> pitch set point -> pitch PID -> plane, as DUNE, MOOS-IvP and Fossen's simulator fly",
     "pid_cascade", &make_pid_cascade},
}};

[[nodiscard]] constexpr const LawEntry* find_law(std::string_view name) noexcept {
  for (const LawEntry& e : kLaws) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

[[nodiscard]] constexpr const LawEntry& law_entry(Law id) noexcept {
  for (const LawEntry& e : kLaws) {
    if (e.id == id) return e;
  }
  return kLaws[0];
}

[[nodiscard]] constexpr const char* to_string(Law l) noexcept { return law_entry(l).name.data(); }

}  // namespace divepilot::autopilot
