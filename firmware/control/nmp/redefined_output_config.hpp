#pragma once
// What the two laws of the redefined depth output (inverse_servo_law.hpp, integral_smc_law.hpp)
// share in their configuration tables and design: their real poles' range, the pitch hold's poles
// and the plane-offset feed-forward.

#include <string_view>

#include "control/law_context.hpp"
#include "control/law_section.hpp"
#include "control/nmp/pitch_hold.hpp"
#include "core/design_status.hpp"

namespace divepilot::control {

inline constexpr double kRealPoleMin = -20.0;
inline constexpr double kRealPoleMax = -0.01;
inline constexpr std::string_view kRealPoles = "each -20 .. -0.01 1/s (real)";

/// pitch_poles_per_s, offset_feedforward and plane_filter_s.
void read_redefined_output_common(LawSection& s, PitchHoldParams& pitch, double& offset_feedforward,
                                  double& plane_filter_s) noexcept;
/// The pitch hold on the context's 4-state model, with the autopilot's plane limit.
[[nodiscard]] core::DesignStatus make_pitch_hold(const LawContext& ctx, PitchHoldParams p, PitchHold& out) noexcept;

}  // namespace divepilot::control
