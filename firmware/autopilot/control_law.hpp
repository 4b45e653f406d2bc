#pragma once
// One control law of the table (law_table.hpp), held by value: a std::variant of the law classes,
// so selecting a law costs no heap and no virtual call, and every law is stepped through the
// same input (control/law_input.hpp).

#include <variant>

#include "control/adaptive_smc/adaptive_sliding_mode.hpp"
#include "control/law_input.hpp"
#include "control/pid_cascade/pid_cascade.hpp"
#include "control/self_tuning/self_tuning_smc.hpp"
#include "control/smc/sliding_mode_controller.hpp"

namespace divepilot::autopilot {

class ControlLaw {
 public:
  template <class L, class... Args>
  void emplace(Args&&... args) noexcept {
    law_.template emplace<L>(static_cast<Args&&>(args)...);
  }
  [[nodiscard]] bool designed() const noexcept { return !std::holds_alternative<std::monostate>(law_); }
  /// The law's own pointer, or nullptr if another law (or none) is held.
  template <class L>
  [[nodiscard]] const L* get() const noexcept {
    return std::get_if<L>(&law_);
  }

  /// The plane command, rad (before the autopilot's limit); 0 if no law is designed.
  double step(const control::LawInput& in) noexcept;
  /// A fresh start without a bump: on a mode change and when this law takes over from another.
  void reset(const control::LawInput& in, double plane_now_rad) noexcept;
  /// The law's own diagnostic for the log (the surface sigma of the SMC laws, the pitch set point
  /// offset of the PID cascade).
  [[nodiscard]] double diagnostic() const noexcept;

 private:
  std::variant<std::monostate, control::SlidingModeController, control::AdaptiveSlidingModeController,
               control::SelfTuningSmc, control::PidCascade>
      law_;
};

}  // namespace divepilot::autopilot
