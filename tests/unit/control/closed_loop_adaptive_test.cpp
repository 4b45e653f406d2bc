#include <cstdio>
#include <random>

#include "closed_loop.hpp"
#include "control/adaptive_smc/adaptive_sliding_mode.hpp"
#include "control/self_tuning/self_tuning_smc.hpp"
#include "control/smc/sliding_mode_design.hpp"
#include "model/arx_model.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;

// The adaptive and self-tuning laws on the cases of Cristi1990 Figs. 3 and 4 (100 ft command, plane
// limit 0.4 rad, plane effectiveness of the plant x 1, 0.5, 0.25, 6 against the nominal design).
// Both need pitch rate (the adaptive gradient uses x; RLS identifies q/delta), so they fly with
// the full state measured; the depth-only case is the observer-based SMC of closed_loop_smc_test.

namespace {
const model::DivePlaneModel kNominal{0.7, 0.03, -0.035, 6.0};
constexpr double kPeriod = 0.02;
constexpr double kCommand = 100.0;
constexpr double kBand = 2.0;

model::DivePlaneModel scaled(double factor) { return {0.7, 0.03, -0.035 * factor, 6.0}; }

test::StepResponse fly_adaptive(double factor) {
  AdaptiveSmcDesign d;
  CHECK(design_adaptive_smc(kNominal, {-0.5, -0.25, -0.27}, d).ok());
  AdaptiveSmcGains g;
  g.kn = 0.1;
  g.phi = 0.4;
  g.mu = 0.5;
  g.k_lower = d.k_nominal - (d.k_nominal.cwiseAbs().array() + 2.0).matrix();
  g.k_upper = d.k_nominal + (d.k_nominal.cwiseAbs().array() + 2.0).matrix();
  g.plane_limit_rad = 0.4;
  AdaptiveSlidingModeController asmc(d, g, kPeriod);
  return test::fly_depth_step(scaled(factor), kCommand, 300.0, kPeriod, kBand,
                              [&](const model::StateVector& x, int) {
                                return asmc.step(x - model::StateVector(0.0, 0.0, kCommand));
                              });
}

struct SelfTuningRun {
  test::StepResponse r;
  int redesigns;
  double b_identified;
};

SelfTuningRun fly_self_tuning(double factor) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode(kNominal, {0.0, -0.25, -0.27}, d).ok());
  SelfTuningConfig c;
  c.period_s = kPeriod;
  c.decimation = 25;
  c.rls.forgetting = 0.999;
  c.rls.initial_covariance = 1e8;
  c.rls.trace_ceiling = 1e9;
  c.rls.excitation_forgetting = 0.99;
  c.rls.excitation_threshold = 1e-9;
  c.rls.lower = core::Rls<4>::Vec(0.0, -1.0, -1.0, -1.0);
  c.rls.upper = core::Rls<4>::Vec(2.0, 0.0, 1.0, 1.0);
  model::ArxModel start;
  CHECK(model::continuous_to_arx(kNominal, kPeriod * c.decimation, start).ok());
  c.initial = start;  // the nominal design model
  c.min_samples = 40;
  c.residual_ms_max = 1e-8;
  c.poles = {0.0, -0.25, -0.27};
  SelfTuningSmc st(d, {4.0, 0.4, 0.4}, c);
  std::mt19937 rng(4242);
  std::normal_distribution<double> noise(0.0, 2e-5);
  double previous = 0.0;
  SelfTuningRun run;
  run.r = test::fly_depth_step(scaled(factor), kCommand, 300.0, kPeriod, kBand,
                               [&](const model::StateVector& x, int) {
                                 previous = st.step(x - model::StateVector(0.0, 0.0, kCommand),
                                                    x(0) + noise(rng), previous);
                                 return previous;
                               });
  run.redesigns = st.redesigns();
  run.b_identified = st.redesigns() > 0 ? st.identified().b : 0.0;
  return run;
}

void check_settles(const test::StepResponse& r) {
  CHECK(!r.diverged);
  CHECK(r.settling_time_s > 0.0);
  CHECK(r.overshoot_pct < 10.0);
}
}  // namespace

TEST_GROUP(ClosedLoopAdaptive){};

TEST(ClosedLoopAdaptive, AdaptiveSmcOnAllPlaneEffectivenessCases) {
  for (const double f : {1.0, 0.5, 0.25, 6.0}) {
    const auto r = fly_adaptive(f);
    std::printf("\n  adaptive SMC, b x %-4g  settling(2 ft) %6.1f s  overshoot %5.2f %%  final %+.3f ft", f,
                r.settling_time_s, r.overshoot_pct, r.final_error);
    check_settles(r);
  }
}

TEST(ClosedLoopAdaptive, SelfTuningSmcOnAllPlaneEffectivenessCases) {
  for (const double f : {1.0, 0.5, 0.25, 6.0}) {
    const auto run = fly_self_tuning(f);
    std::printf("\n  self-tuning SMC, b x %-4g settling(2 ft) %6.1f s  overshoot %5.2f %%  final %+.3f ft  re-designs %d  b_id %.5f (true %.5f)",
                f, run.r.settling_time_s, run.r.overshoot_pct, run.r.final_error, run.redesigns,
                run.b_identified, -0.035 * f);
    check_settles(run.r);
  }
}
