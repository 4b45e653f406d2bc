#pragma once
// Chockalingam's inverse control of the redefined depth output with integral action and its
// servocompensator (inverse_servo.hpp) as an entry of the law registry (control/law_context.hpp).
// It designs on [vehicle.heave_pitch_model] and flies on the full-order observer's estimate.

#include <optional>

#include "control/law_context.hpp"
#include "control/law_section.hpp"
#include "control/nmp/inverse_servo.hpp"
#include "control/nmp/redefined_output_config.hpp"
#include "control/nmp/redefined_output_law.hpp"

namespace divepilot::control {

struct InverseServoLaw {
  using Controller = RedefinedOutputLaw<InverseServo>;
  using Params = RedefinedOutputLawParams<InverseServoParams>;
  static constexpr LawInfo info{
      "inverse_servo",
      "Chockalingam: inverse control of the redefined (minimum-phase) depth output, integral action, "
      "servocompensator against waves",
      "inverse_servo", true};
  static void read(LawSection& s, Params& p) noexcept;
  static core::DesignStatus make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept;
};

}  // namespace divepilot::control
