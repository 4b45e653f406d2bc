#include <cstdio>

#include "closed_loop.hpp"
#include "control/observer/luenberger_observer.hpp"
#include "control/observer/state_source.hpp"
#include "control/smc/sliding_mode_controller.hpp"
#include "control/smc/sliding_mode_design.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;

namespace {
const model::DivePlaneModel kNominal{0.7, 0.03, -0.035, 6.0};
constexpr double kPeriod = 0.02;      // 50 Hz cycle
constexpr double kCommand = 100.0;    // ft
constexpr double kBand = 2.0;         // ft: 2 % of the step
constexpr double kDuration = 300.0;   // s

test::StepResponse fly_full_state(const model::DivePlaneModel& plant, const core::Poles<3>& poles,
                                  SlidingModeGains gains) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode(kNominal, poles, d).ok());
  SlidingModeController smc(d, gains);
  return test::fly_depth_step(plant, kCommand, kDuration, kPeriod, kBand,
                              [&](const model::StateVector& x, int) {
                                return smc.step(x - model::StateVector(0.0, 0.0, kCommand));
                              });
}

test::StepResponse fly_depth_only(const model::DivePlaneModel& plant) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode(kNominal, {0.0, -0.65, -0.69}, d).ok());
  SlidingModeController smc(d, {5.0, 0.2, 0.4});
  ObserverDesign od;
  CHECK(design_observer(kNominal, MeasuredChannels{}, {-6.57, -6.85, -7.13}, kPeriod, od).ok());
  LuenbergerObserver obs(od);
  double previous = 0.0;
  return test::fly_depth_step(plant, kCommand, kDuration, kPeriod, kBand,
                              [&](const model::StateVector& x, int) {
                                const model::StateVector y(0.0, 0.0, x(2));  // depth only
                                const model::StateVector& xh = obs.update(y, previous);
                                previous = smc.step(xh - model::StateVector(0.0, 0.0, kCommand));
                                return previous;
                              });
}

void report(const char* name, const test::StepResponse& r) {
  std::printf("\n  %-34s settling(2 ft) %6.1f s  overshoot %5.2f %%  final error %+.3f ft", name,
              r.settling_time_s, r.overshoot_pct, r.final_error);
}
}  // namespace

TEST_GROUP(ClosedLoopSmc){};

// Cristi1990, Fig. 3 (linear model): 100 ft command, poles (0, -0.25, -0.27), (kn, phi) = (4, 0.4),
// plane limit 0.4 rad, full state measured. The paper shows the curve but prints no settling
// time; we require settling into +-2 ft, no divergence and overshoot below 5 %.
TEST(ClosedLoopSmc, Figure3DepthStep) {
  const auto r = fly_full_state(kNominal, {0.0, -0.25, -0.27}, {4.0, 0.4, 0.4});
  report("Fig. 3 SMC, full state", r);
  CHECK(!r.diverged);
  CHECK(r.settling_time_s > 0.0);
  CHECK(r.overshoot_pct < 5.0);
  CHECK(std::abs(r.final_error) < 0.1);
}

// Cristi1990, Fig. 4: design on the nominal model, fly with the plane effectiveness scaled by 1.0,
// 0.5, 0.25 and 6.0, depth measured only (observer poles -6.57, -6.85, -7.13). The paper shows
// the four curves "stable, faster or slower" and prints no figures; here all four must
// settle. The 10 % overshoot ceiling is a regression guard, not a paper number (we measure
// 7.9 % at b x 1: the faster surface (0.65, 0.69) with a depth-only observer overshoots more than
// Fig. 3's full-state case).
TEST(ClosedLoopSmc, Figure4PlaneEffectiveness1) {
  const auto r = fly_depth_only({0.7, 0.03, -0.035 * 1.0, 6.0});
  report("Fig. 4 SMC+observer, b x 1.0", r);
  CHECK(!r.diverged);
  CHECK(r.settling_time_s > 0.0);
  CHECK(r.overshoot_pct < 10.0);
}

TEST(ClosedLoopSmc, Figure4PlaneEffectiveness05) {
  const auto r = fly_depth_only({0.7, 0.03, -0.035 * 0.5, 6.0});
  report("Fig. 4 SMC+observer, b x 0.5", r);
  CHECK(!r.diverged);
  CHECK(r.settling_time_s > 0.0);
  CHECK(r.overshoot_pct < 10.0);
}

TEST(ClosedLoopSmc, Figure4PlaneEffectiveness025) {
  const auto r = fly_depth_only({0.7, 0.03, -0.035 * 0.25, 6.0});
  report("Fig. 4 SMC+observer, b x 0.25", r);
  CHECK(!r.diverged);
  CHECK(r.settling_time_s > 0.0);
  CHECK(r.overshoot_pct < 10.0);
}

TEST(ClosedLoopSmc, Figure4PlaneEffectiveness6) {
  const auto r = fly_depth_only({0.7, 0.03, -0.035 * 6.0, 6.0});
  report("Fig. 4 SMC+observer, b x 6.0", r);
  CHECK(!r.diverged);
  CHECK(r.settling_time_s > 0.0);
  CHECK(r.overshoot_pct < 10.0);
}

// Degraded mode: the Fig. 3 law flies on measured states; the gyro/attitude data are lost 20 s
// into the dive and the law continues on the depth-only observer (run from the start, so it has
// converged by then) via select_state. It still settles to the command.
TEST(ClosedLoopSmc, GyroLossFallsBackToDepthOnlyObserver) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode(kNominal, {0.0, -0.25, -0.27}, d).ok());
  SlidingModeController smc(d, {4.0, 0.4, 0.4});
  ObserverDesign od;
  CHECK(design_observer(kNominal, MeasuredChannels{}, {-4.5, -4.75, -4.95}, kPeriod, od).ok());
  LuenbergerObserver obs(od);
  double previous = 0.0;
  const auto r = test::fly_depth_step(kNominal, kCommand, kDuration, kPeriod, kBand,
                                      [&](const model::StateVector& x, int k) {
                                        const bool gyro_ok = k * kPeriod < 20.0;
                                        const model::StateVector& xh =
                                            obs.update(model::StateVector(0.0, 0.0, x(2)), previous);
                                        const model::StateVector& used =
                                            select_state(StateSource::measured, gyro_ok, x, xh);
                                        previous = smc.step(used - model::StateVector(0.0, 0.0, kCommand));
                                        return previous;
                                      });
  report("Fig. 3 SMC, gyro lost at 20 s", r);
  CHECK(!r.diverged);
  CHECK(r.settling_time_s > 0.0);
  CHECK(r.overshoot_pct < 5.0);
}
