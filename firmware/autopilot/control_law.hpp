#pragma once
// One control law of the registry (laws.hpp), held by value: a std::variant of the law classes,
// so selecting a law costs no heap and no virtual call, and every law is stepped through the
// same input (control/law_input.hpp).

#include <variant>

#include "autopilot/laws.hpp"
#include "control/law_input.hpp"

namespace divepilot::autopilot {

class ControlLaw {
 public:
  /// Holds `L`'s controller (a law of the registry, laws.hpp).
  template <class L>
  void emplace(typename L::Controller&& controller) noexcept {
    law_.template emplace<kLawIndex<L> + 1>(static_cast<typename L::Controller&&>(controller));
  }
  [[nodiscard]] bool designed() const noexcept { return !std::holds_alternative<std::monostate>(law_); }
  /// `L`'s controller, or nullptr if another law (or none) is held.
  template <class L>
  [[nodiscard]] const typename L::Controller* get() const noexcept {
    return std::get_if<kLawIndex<L> + 1>(&law_);
  }

  /// The plane command, rad (before the autopilot's limit); 0 if no law is designed.
  double step(const control::LawInput& in) noexcept;
  /// A fresh start without a bump: on a mode change and when this law takes over from another.
  void reset(const control::LawInput& in, double plane_now_rad) noexcept;
  /// The law's own diagnostic for the log (the surface sigma of the SMC laws, the pitch set point
  /// offset of the PID cascade).
  [[nodiscard]] double diagnostic() const noexcept;

 private:
  Laws::Controllers law_;
};

}  // namespace divepilot::autopilot
