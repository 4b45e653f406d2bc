#pragma once
// What the two laws of the redefined depth output (inverse_servo_law.hpp, integral_smc_law.hpp)
// share in their configuration tables and design: their real poles' range, the pitch hold's poles
// and the plane-offset feed-forward.

#include <optional>
#include <string_view>

#include "control/law_context.hpp"
#include "control/law_section.hpp"
#include "control/nmp/pitch_hold.hpp"
#include "control/nmp/redefined_output_law.hpp"
#include "core/design_status.hpp"

namespace divepilot::control {

inline constexpr double kRealPoleMin = -20.0;
inline constexpr double kRealPoleMax = -0.01;
inline constexpr std::string_view kRealPoles = "each -20 .. -0.01 1/s (real)";

/// A law's table: its depth core's parameters (their plane_limit_rad is the autopilot's, from the
/// LawContext) and what both laws share.
template <class CoreParams>
struct RedefinedOutputLawParams {
  CoreParams depth{};
  PitchHoldParams pitch{};
  double offset_feedforward{1.0};
  double plane_filter_s{0.0};  // redefined_output_law.hpp
};

/// pitch_poles_per_s, offset_feedforward and plane_filter_s.
void read_redefined_output_common(LawSection& s, PitchHoldParams& pitch, double& offset_feedforward,
                                  double& plane_filter_s) noexcept;
/// The pitch hold on the context's 4-state model, with the autopilot's plane limit.
[[nodiscard]] core::DesignStatus make_pitch_hold(const LawContext& ctx, PitchHoldParams p, PitchHold& out) noexcept;
/// Refuses a context without the 4-state model or without guidance (see make_redefined_output_law).
[[nodiscard]] core::DesignStatus check_redefined_output_context(const LawContext& ctx) noexcept;

/// Designs `Core` (InverseServo, IntegralSmc: init(model, params, period)) and the pitch hold on the
/// context's 4-state model, into the law's controller.
template <class Core, class CoreParams>
[[nodiscard]] core::DesignStatus make_redefined_output_law(const LawContext& ctx,
                                                           const RedefinedOutputLawParams<CoreParams>& p,
                                                           std::optional<RedefinedOutputLaw<Core>>& out) noexcept {
  if (const auto st = check_redefined_output_context(ctx); !st.ok()) return st;
  CoreParams dp = p.depth;
  dp.plane_limit_rad = ctx.plane_limit_rad();
  Core depth;
  if (const auto st = depth.init(ctx.heave_pitch, dp, ctx.period_s); !st.ok()) return st;
  PitchHold pitch;
  if (const auto st = make_pitch_hold(ctx, p.pitch, pitch); !st.ok()) return st;
  out.emplace(depth, pitch, p.offset_feedforward, p.plane_filter_s, ctx.period_s);
  return core::DesignStatus::success();
}

}  // namespace divepilot::control
