#include "control/self_tuning/self_tuning_smc.hpp"

#include <cmath>

namespace divepilot::control {

namespace {
core::Rls<4>::Vec arx_vector(const model::ArxModel& m) noexcept {
  return core::Rls<4>::Vec(m.a1, m.a2, m.b1, m.b2);
}
bool inside(const model::DivePlaneModel& m, const model::DivePlaneModel& lo,
            const model::DivePlaneModel& hi) noexcept {
  return m.a1 >= lo.a1 && m.a1 <= hi.a1 && m.a2 >= lo.a2 && m.a2 <= hi.a2 && m.b >= lo.b && m.b <= hi.b;
}
}  // namespace

SelfTuningSmc::SelfTuningSmc(const SlidingModeDesign& initial_design, const SlidingModeGains& gains,
                             const SelfTuningConfig& config) noexcept
    : cfg_(config), smc_(initial_design, gains), rls_(config.rls, arx_vector(config.initial)) {}

void SelfTuningSmc::identify(double q_measured, double previous_delta) noexcept {
  if (!std::isfinite(q_measured) || !std::isfinite(previous_delta)) return;
  delta_sum_ += previous_delta;
  const int decimation = cfg_.decimation > 0 ? cfg_.decimation : 1;
  if (++phase_ < decimation) return;
  // An identification instant j: delta_bar(j-1) is the mean plane angle over (j-1, j].
  const double delta_bar = delta_sum_ / decimation;
  delta_sum_ = 0.0;
  phase_ = 0;
  d2_ = d1_;
  d1_ = delta_bar;
  if (history_ >= 2) {
    // phi(j) = [q(j-1), q(j-2), delta(j-1), delta(j-2)]
    const core::Rls<4>::Vec phi(q1_, q2_, d1_, d2_);
    const core::Rls<4>::Vec zeta(qa1_, qa2_, d1_, d2_);
    double q_aux = zeta.dot(rls_.estimate());
    // A wild early estimate can make the auxiliary model diverge: restart it from the data.
    if (!std::isfinite(q_aux) || std::abs(q_aux) > cfg_.aux_limit) q_aux = q_measured;
    const bool use_iv = cfg_.instrumental_variables && samples_ >= cfg_.iv_start_samples;
    const bool updated = use_iv ? rls_.update_instrumental(phi, zeta, q_measured)
                                : rls_.update(phi, q_measured);
    qa2_ = qa1_;
    qa1_ = use_iv ? q_aux : q_measured;
    if (updated) {
      ++samples_;
      const double e = rls_.prediction_error();
      residual_ms_ = cfg_.residual_forgetting * residual_ms_ + (1.0 - cfg_.residual_forgetting) * e * e;
      fresh_ = true;
    }
  } else {
    ++history_;
  }
  q2_ = q1_;
  q1_ = q_measured;
}

void SelfTuningSmc::try_redesign() noexcept {
  if (!fresh_) return;  // judged on identification instants; the verdict holds until the next
  fresh_ = false;
  trusted_ = false;
  if (samples_ < cfg_.min_samples || !rls_.persistently_excited() || residual_ms_ > cfg_.residual_ms_max) {
    return;
  }
  const auto& th = rls_.estimate();
  model::ContinuousFromArx c;
  if (!model::arx_to_continuous({th(0), th(1), th(2), th(3)}, identification_period(), cfg_.u0, c).ok()) {
    return;
  }
  if (!inside(c.model, cfg_.continuous_lower, cfg_.continuous_upper)) return;
  SlidingModeDesign d;
  if (!design_sliding_mode(c.model, cfg_.poles, d).ok()) return;
  identified_ = c.model;
  smc_.set_design(d);
  trusted_ = true;
  ++redesigns_;
}

double SelfTuningSmc::step(const model::StateVector& x, double q_measured, double previous_delta) noexcept {
  identify(q_measured, previous_delta);
  try_redesign();
  return smc_.step(x);
}

}  // namespace divepilot::control
