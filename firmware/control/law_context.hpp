#pragma once
// What every law's design is given besides its own parameters, and how a law describes itself
// to the registry (autopilot/laws.hpp). A law folder provides one descriptor struct:
//
//   struct XLaw {
//     using Controller = ...;                // step(const LawInput&), reset(...), diagnostic()
//     using Params = ...;                    // its configuration table, with defaults
//     static constexpr LawInfo info{...};
//     static void read(LawSection&, Params&) noexcept;      // its table's keys (law_section.hpp)
//     static core::DesignStatus make(const LawContext&, const Params&,
//                                    std::optional<Controller>&) noexcept;  // at init
//   };

#include <string_view>

#include "control/smc/smc_params.hpp"
#include "model/dive_plane_model.hpp"
#include "model/heave_pitch_model.hpp"

namespace divepilot::control {

struct LawInfo {
  std::string_view name;         // autopilot.law, failsafe.fallback_law, --law
  std::string_view description;  // one line, for --list-laws
  std::string_view section;      // the configuration table its read() reads
  // It flies on the 4-state estimate (LawInput::heave_pitch_state): observer.model = "auto" then
  // runs the full-order observer, and the configuration needs [vehicle.heave_pitch_model].
  bool needs_heave_pitch_state{false};
};

struct LawContext {
  const model::DivePlaneModel& model;  // the 3-state design model, SI
  const model::HeavePitchModel& heave_pitch;  // the 4-state one ([vehicle.heave_pitch_model]; zero if absent)
  double period_s;                     // the cycle period
  double max_pitch_rad;                // guidance.max_pitch_deg, never beyond envelope.max_pitch_deg
  bool guidance;                       // guidance.enabled: the reference comes with its derivatives
  // The plain SMC's parameters: every law shares its plane limit, and the self-tuning law starts
  // from its design.
  const SmcParams& smc;

  /// smc.plane_limit_rad: the autopilot's limit, every law's.
  [[nodiscard]] double plane_limit_rad() const noexcept { return smc.gains.plane_limit_rad; }
};

}  // namespace divepilot::control
