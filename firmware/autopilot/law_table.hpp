#pragma once
// The table of control laws, generated from the registry (laws.hpp). Everything that names laws
// reads it: the configuration loader (autopilot.law, failsafe.fallback_law, each law's table),
// --law and --list-laws of the binaries, the scenario loader, tools/sil (through --list-laws).

#include <array>
#include <optional>
#include <string_view>

#include "autopilot/autopilot_config.hpp"
#include "autopilot/control_law.hpp"
#include "autopilot/laws.hpp"
#include "control/law_context.hpp"
#include "control/law_section.hpp"
#include "core/design_status.hpp"

namespace divepilot::autopilot {

/// What every law's design is given from the configuration besides its own table.
[[nodiscard]] inline control::LawContext law_context(const AutopilotConfig& c) noexcept {
  const control::SmcParams& smc = c.params<control::SmcLaw>();
  return {c.model, c.heave_pitch_model, c.cycle_period_s, c.depth_loop_max_pitch_rad(), c.guidance.enabled, smc};
}

/// Designs `L` from the configuration into `law` (at init only: may take its time).
template <class L>
core::DesignStatus design_law(const AutopilotConfig& c, ControlLaw& law) noexcept {
  std::optional<typename L::Controller> made;
  const core::DesignStatus st = L::make(law_context(c), c.params<L>(), made);
  if (st.ok()) law.emplace<L>(std::move(*made));
  return st;
}

/// Reads `L`'s table into the configuration.
template <class L>
void read_law(control::LawSection& s, AutopilotConfig& c) noexcept {
  L::read(s, c.params<L>());
}

using LawFactory = core::DesignStatus (*)(const AutopilotConfig& config, ControlLaw& law) noexcept;
using LawReader = void (*)(control::LawSection& section, AutopilotConfig& config) noexcept;

struct LawEntry {
  Law id;
  std::string_view name;            // autopilot.law, --law
  std::string_view description;     // one line, for --list-laws
  std::string_view config_section;  // the configuration table holding its parameters
  bool needs_heave_pitch_state;     // flies on the 4-state observer's estimate (control::LawInfo)
  LawFactory make;
  LawReader read;
};

template <class... L>
[[nodiscard]] constexpr std::array<LawEntry, sizeof...(L)> make_law_table(LawList<L...> /*laws*/) noexcept {
  return {{LawEntry{law_id<L>, L::info.name, L::info.description, L::info.section, L::info.needs_heave_pitch_state, &design_law<L>, &read_law<L>}...}};
}

inline constexpr std::array<LawEntry, Laws::size> kLaws = make_law_table(Laws{});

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

/// Whether the full-order observer runs: observer.model = "4state", or "auto" with a law or the
/// fallback that flies on its estimate.
[[nodiscard]] constexpr bool runs_four_state_observer(const AutopilotConfig& c) noexcept {
  if (c.observer_model != ObserverModel::automatic) return c.observer_model == ObserverModel::four_state;
  return law_entry(c.law).needs_heave_pitch_state || law_entry(c.fallback_law).needs_heave_pitch_state;
}

}  // namespace divepilot::autopilot
