#include "control/sosm/sosm_rhnn_law.hpp"

#include <array>
#include <cmath>

namespace divepilot::control {
namespace {

void gains(LawSection& s, std::string_view key, SosmGains& g) noexcept {
  std::array<double, 3> k{g.k1, g.k2, g.k3};
  s.numbers(key, k.data(), 3, 0.0, 100.0, "[k1, k2, k3], each 0 .. 100");
  g.k1 = k[0];
  g.k2 = k[1];
  g.k3 = k[2];
}

}  // namespace

void SosmRhnnLaw::read(LawSection& s, Params& p) noexcept {
  gains(s, "depth_gains", p.depth);
  gains(s, "pitch_gains", p.pitch);
  gains(s, "rate_gains", p.rate);
  double m = p.depth.m;
  s.number("m", m, 2.0, 10.0, "2 .. 10");
  p.depth.m = p.pitch.m = p.rate.m = m;
  s.number("c_depth_per_s", p.c_depth, 0.0, 10.0, "0 .. 10 1/s");
  s.number("c_pitch_per_s", p.c_pitch, 0.0, 10.0, "0 .. 10 1/s");
  s.number("c_rate_per_s", p.c_rate, 0.0, 10.0, "0 .. 10 1/s");
  s.number("max_pitch_rate_rad_s", p.max_pitch_rate_rad_s, 0.0, 10.0, "0 (no limit) .. 10 rad/s");
  s.number("plane_filter_s", p.plane_filter_s, 0.0, 10.0, "0 (off) .. 10 s");
  RhnnParams& o = p.observer;
  s.number("observer_lambda_per_s", o.lambda, 0.1, 100.0, "0.1 .. 100 1/s");
  s.number("observer_beta_p", o.beta_p, 0.0, 100.0, "0 .. 100");
  s.number("observer_beta_i", o.beta_i, 0.0, 100.0, "0 .. 100");
  s.number("observer_max_weight", o.max_weight, 0.0, 1e3, "0 .. 1000 rad/s^2");
  s.number("observer_b1_per_s", o.b1, 0.0, 10.0, "0 .. 10 1/s");
  s.number("observer_b2", o.b2, 0.0, 100.0, "0 .. 100");
  s.number("observer_max_bound", o.max_bound, 0.0, 100.0, "0 .. 100 rad/s^2");
}

core::DesignStatus SosmRhnnLaw::make(const LawContext& ctx, const Params& p, std::optional<Controller>& out) noexcept {
  const model::DivePlaneModel& m = ctx.model;
  if (!m.finite() || m.b == 0.0 || !(m.u0 > 0.0)) {
    return core::DesignStatus::failure(core::DesignError::bad_argument,
                                       "sosm_rhnn needs a design model with b != 0 and u0 > 0");
  }
  if (!(ctx.period_s > 0.0) || !(ctx.plane_limit_rad() > 0.0) || !(ctx.max_pitch_rad > 0.0)) {
    return core::DesignStatus::failure(core::DesignError::bad_argument,
                                       "sosm_rhnn needs a period, a plane limit and a pitch limit > 0");
  }
  // The observer's forward-Euler step is stable for lambda * period < 2 and free of sign-
  // alternating (oscillating) error below 1: the law asks for the latter.
  if (p.observer.lambda * ctx.period_s >= 1.0) {
    return core::DesignStatus::failure(core::DesignError::bad_argument,
                                       "sosm_rhnn.observer_lambda_per_s times the cycle period must be < 1");
  }
  out.emplace(p, m, SosmLimits{ctx.plane_limit_rad(), ctx.max_pitch_rad});
  return core::DesignStatus::success();
}

}  // namespace divepilot::control
