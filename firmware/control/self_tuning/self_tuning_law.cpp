#include "control/self_tuning/self_tuning_law.hpp"

#include <cmath>

#include "control/smc/sliding_mode_design.hpp"

namespace divepilot::control {

namespace {

// A [lo, hi] pair of the identification's plausible continuous models.
void model_range(LawSection& s, std::string_view key, double& lo, double& hi, std::string_view accepted) noexcept {
  double v[2]{lo, hi};
  s.numbers(key, v, 2, -1e6, 1e6, accepted);
  lo = v[0];
  hi = v[1];
}

}  // namespace

void SelfTuningSmcLaw::read(LawSection& s, Params& p) noexcept {
  constexpr double kBig = 1e6;
  s.integer("decimation", p.decimation, 1, 10000, "1 .. 10000 cycles");
  s.number("forgetting", p.rls.forgetting, 0.5, 1.0, "0.5 .. 1");
  s.number("initial_covariance", p.rls.initial_covariance, 1e-12, 1e15, "1e-12 .. 1e15");
  s.number("trace_ceiling", p.rls.trace_ceiling, 1e-12, 1e16, "1e-12 .. 1e16");
  s.number("excitation_forgetting", p.rls.excitation_forgetting, 0.0, 0.999999, "0 .. 0.999999");
  s.number("excitation_threshold", p.rls.excitation_threshold, 0.0, kBig, ">= 0");
  s.numbers("arx_lower", p.rls.lower.data(), 4, -kBig, kBig, "array of 4 numbers [a1, a2, b1, b2]");
  s.numbers("arx_upper", p.rls.upper.data(), 4, -kBig, kBig, "array of 4 numbers, >= arx_lower");
  s.integer("min_samples", p.min_samples, 0, 100000000, "0 .. 1e8");
  // The file states an RMS (rad/s); the identification compares mean squares.
  double residual_rms = std::sqrt(p.residual_ms_max);
  s.number("residual_rms_max_rad_per_s", residual_rms, 0.0, 10.0, "0 .. 10 rad/s");
  p.residual_ms_max = residual_rms * residual_rms;
  model_range(s, "a1_range_per_s", p.continuous_lower.a1, p.continuous_upper.a1, "[lo, hi], 1/s");
  model_range(s, "a2_range_per_s2", p.continuous_lower.a2, p.continuous_upper.a2, "[lo, hi], 1/s^2");
  model_range(s, "b_range_per_s2_rad", p.continuous_lower.b, p.continuous_upper.b, "[lo, hi], 1/(s^2 rad)");
}

core::DesignStatus SelfTuningSmcLaw::make(const LawContext& ctx, const Params& p,
                                          std::optional<Controller>& out) noexcept {
  SelfTuningConfig id = p;
  id.period_s = ctx.period_s;
  id.u0 = ctx.model.u0;
  id.poles = ctx.smc.poles;
  // RLS starts from the design model's ZOH equivalent at the identification period.
  if (auto st = model::continuous_to_arx(ctx.model, id.period_s * id.decimation, id.initial); !st.ok()) return st;
  SlidingModeDesign sd;
  if (auto st = design_sliding_mode(ctx.model, ctx.smc.poles, sd); !st.ok()) return st;
  out.emplace(sd, ctx.smc.gains, id);
  return core::DesignStatus::success();
}

}  // namespace divepilot::control
