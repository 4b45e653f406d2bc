#pragma once
// The registry: the control laws of this build, one entry each in `Laws`. Everything else that
// knows laws is generated from it: their identities (law_id), their parameters in the
// configuration (AutopilotConfig::laws), the variant a law is held in (ControlLaw) and the table
// of names, sections, readers and factories (law_table.hpp). Adding a law: its folder under
// control/ with its descriptor (control/law_context.hpp) and test, its sources in
// control/CMakeLists.txt, its entry here and its table in app/config/example_autopilot.toml.

#include <array>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <variant>

#include "control/adaptive_smc/adaptive_smc_law.hpp"
#include "control/csmc/csmc_law.hpp"
#include "control/nmp/integral_smc_law.hpp"
#include "control/nmp/inverse_servo_law.hpp"
#include "control/pid_cascade/pid_cascade_law.hpp"
#include "control/self_tuning/self_tuning_law.hpp"
#include "control/smc/smc_law.hpp"
#include "control/sosm/sosm_rhnn_law.hpp"

namespace divepilot::autopilot {

template <class... L>
struct LawList {
  static constexpr std::size_t size = sizeof...(L);
  using Params = std::tuple<typename L::Params...>;
  // By index, not by type: two laws may fly the same controller class.
  using Controllers = std::variant<std::monostate, typename L::Controller...>;
};

using Laws = LawList<control::SmcLaw, control::AdaptiveSmcLaw, control::SelfTuningSmcLaw, control::PidCascadeLaw,
                     control::SosmRhnnLaw, control::CsmcLaw, control::InverseServoLaw, control::IntegralSmcLaw>;

// A law's identity: its place in Laws (so there is no enumeration to keep in step with the list).
enum class Law : std::uint8_t {};

template <class L, class... Ls>
[[nodiscard]] constexpr std::size_t index_in(LawList<Ls...> /*laws*/) noexcept {
  constexpr std::array<bool, sizeof...(Ls)> same{std::is_same_v<L, Ls>...};
  std::size_t i = 0;
  while (i < same.size() && !same[i]) ++i;
  return i;
}

template <class L>
inline constexpr std::size_t kLawIndex = index_in<L>(Laws{});

template <class L>
inline constexpr Law law_id = [] {
  static_assert(kLawIndex<L> < Laws::size, "not a law of the registry");
  return static_cast<Law>(kLawIndex<L>);
}();

}  // namespace divepilot::autopilot
