#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include <Eigen/Eigenvalues>

#include "closed_loop.hpp"
#include "control/self_tuning/self_tuning_smc.hpp"
#include "control/smc/sliding_mode_design.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;

namespace {
const model::DivePlaneModel kTruth{0.7, 0.03, -0.035, 6.0};
constexpr double kPeriod = 0.02;

SelfTuningConfig identification_config() {
  SelfTuningConfig c;
  c.period_s = kPeriod;
  c.rls.forgetting = 0.999;
  c.rls.initial_covariance = 1e8;
  c.rls.trace_ceiling = 1e9;
  c.rls.excitation_forgetting = 0.99;
  c.rls.excitation_threshold = 1e-9;
  c.rls.lower = core::Rls<4>::Vec(0.0, -1.0, -1.0, -1.0);   // plausible ARX set
  c.rls.upper = core::Rls<4>::Vec(2.0, 0.0, 1.0, 1.0);
  c.initial = {1.9, -0.9, 0.0, 0.0};  // deliberately not the truth
  c.decimation = 25;  // T_id = 0.5 s
  c.min_samples = 200;
  c.residual_ms_max = 1e-7;
  return c;
}

// 10-bit maximal-length LFSR (x^10 + x^7 + 1), +-amplitude, held for `hold` cycles.
struct Prbs {
  std::uint16_t state{0x2A5};
  int hold;
  int count{0};
  double amplitude;
  double value{0.0};
  double next() {
    if (count++ % hold == 0) {
      const std::uint16_t bit = static_cast<std::uint16_t>(((state >> 9) ^ (state >> 6)) & 1u);
      state = static_cast<std::uint16_t>(((state << 1) | bit) & 0x3FFu);
      value = (state & 1u) ? amplitude : -amplitude;
    }
    return value;
  }
};
}  // namespace

TEST_GROUP(Identification){};

TEST(Identification, PrbsWithNoiseRecoversContinuousModelWithin5Percent) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode(kTruth, {0.0, -0.25, -0.27}, d).ok());
  SelfTuningSmc st(d, {4.0, 0.4, 0.4}, identification_config());
  Prbs prbs{0x2A5, 250, 0, 0.1, 0.0};  // +-0.1 rad, 5 s clock
  std::mt19937 rng(12345);
  // Gyro noise 2e-5 rad/s (~0.001 deg/s, tactical-grade FOG at 50 Hz). The slow restoring pole
  // (-0.046 1/s) is weakly visible in pitch rate (q/delta has a zero at s = 0), so the error in a2
  // grows fast with noise: with this seed we measured -0.05 % at 2e-5, +3.3 % at 5e-5 and +27 %
  // at 1e-4 rad/s (with IV; plain least squares at 1e-4 rad/s gave a2 off by >100 %).
  const double noise_std = 2e-5;
  std::normal_distribution<double> noise(0.0, noise_std);
  model::StateVector x = model::StateVector::Zero();
  double delta = 0.0;
  const int cycles = 60000;  // 1200 s
  for (int k = 0; k < cycles; ++k) {
    if (k > 0) st.identify(x(0) + noise(rng), delta);  // instants every 25 cycles from k = 25
    delta = prbs.next();
    for (int i = 0; i < 4; ++i) x = test::rk4(kTruth, x, delta, kPeriod / 4.0);
  }
  const auto th = st.rls().estimate();
  model::ContinuousFromArx c;
  CHECK(model::arx_to_continuous({th(0), th(1), th(2), th(3)}, st.identification_period(), 6.0, c).ok());
  const double e1 = c.model.a1 / 0.7 - 1.0, e2 = c.model.a2 / 0.03 - 1.0, eb = c.model.b / -0.035 - 1.0;
  std::printf("\n  identified a1 = %.5f (%+.2f %%), a2 = %.6f (%+.2f %%), b = %.6f (%+.2f %%), PE %d, residual rms %.2e",
              c.model.a1, 100 * e1, c.model.a2, 100 * e2, c.model.b, 100 * eb,
              st.rls().persistently_excited() ? 1 : 0, std::sqrt(st.residual_ms()));
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(st.rls().information());
  std::printf("\n  information eig min %.3e max %.3e, trace P %.3e", es.eigenvalues()(0),
              es.eigenvalues()(3), st.rls().covariance().trace());
  CHECK(std::abs(e1) < 0.05);
  CHECK(std::abs(e2) < 0.05);
  CHECK(std::abs(eb) < 0.05);
  CHECK(st.rls().persistently_excited());
}

TEST(Identification, ZeroExcitationKeepsCovarianceBoundedAndDesignUnchanged) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode(kTruth, {0.0, -0.25, -0.27}, d).ok());
  SelfTuningConfig cfg = identification_config();
  cfg.rls.trace_ceiling = 1e9;
  SelfTuningSmc st(d, {4.0, 0.4, 0.4}, cfg);
  // Vehicle holding its depth exactly: q = 0, delta = 0 for 2000 s. With forgetting 0.999 an
  // unbounded P would grow by 0.999^-4000 = 55x from its 4e8 start; the ceiling holds it.
  for (int k = 0; k < 100000; ++k) st.step(model::StateVector::Zero(), 0.0, 0.0);
  CHECK(std::abs(st.rls().covariance().trace()) <= 1e9 * (1.0 + 1e-12));
  CHECK(!st.rls().persistently_excited());
  CHECK(!st.trusted());
  LONGS_EQUAL(0, st.redesigns());
  DOUBLES_EQUAL(d.k(0), st.controller().design().k(0), 0.0);
  DOUBLES_EQUAL(d.s(1), st.controller().design().s(1), 0.0);
  DOUBLES_EQUAL(d.s(2), st.controller().design().s(2), 0.0);
}

TEST(Identification, TrustedEstimateRedesignsFromTheIdentifiedModel) {
  // Design on a wrong model (b x 0.5); identify the true plant under PRBS; once trusted, the
  // controller's design must be the one computed from the identified model, close to the truth.
  const model::DivePlaneModel wrong{0.7, 0.03, -0.035 * 0.5, 6.0};
  SlidingModeDesign d;
  CHECK(design_sliding_mode(wrong, {0.0, -0.25, -0.27}, d).ok());
  SelfTuningSmc st(d, {4.0, 0.4, 0.4}, identification_config());
  Prbs prbs{0x2A5, 250, 0, 0.1, 0.0};
  std::mt19937 rng(777);
  std::normal_distribution<double> noise(0.0, 2e-5);
  model::StateVector x = model::StateVector::Zero();
  double delta = 0.0;
  for (int k = 0; k < 60000; ++k) {
    if (k > 0) st.step(x, x(0) + noise(rng), delta);  // control output ignored: open-loop PRBS
    delta = prbs.next();
    for (int i = 0; i < 4; ++i) x = test::rk4(kTruth, x, delta, kPeriod / 4.0);
  }
  CHECK(st.redesigns() > 0);
  std::printf("\n  re-designs %d, trusted at end %d, identified b = %.6f, k1 = %.4f (truth 5.1429)",
              st.redesigns(), st.trusted() ? 1 : 0, st.identified().b, st.controller().design().k(0));
  DOUBLES_EQUAL(-0.035, st.identified().b, 0.05 * 0.035);
  // k1 = (0.52 - a1)/b: 5.1429 for the truth (2x that for the wrong model the run started from).
  DOUBLES_EQUAL(5.1429, st.controller().design().k(0), 0.1 * 5.1429);
}

namespace {
int redesigns_under_prbs(const SelfTuningConfig& cfg) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode(kTruth, {0.0, -0.25, -0.27}, d).ok());
  SelfTuningSmc st(d, {4.0, 0.4, 0.4}, cfg);
  Prbs prbs{0x2A5, 250, 0, 0.1, 0.0};
  std::mt19937 rng(99);
  std::normal_distribution<double> noise(0.0, 2e-5);
  model::StateVector x = model::StateVector::Zero();
  double delta = 0.0;
  for (int k = 0; k < 30000; ++k) {
    if (k > 0) st.step(x, x(0) + noise(rng), delta);
    delta = prbs.next();
    for (int i = 0; i < 4; ++i) x = test::rk4(kTruth, x, delta, kPeriod / 4.0);
  }
  return st.redesigns();
}
}  // namespace

TEST(Identification, ResidualAndPlausibilityCriteriaBlockTheRedesign) {
  // Same excited run three times: as configured it re-designs; with a residual ceiling below the
  // noise floor (the equation error of 2e-5 rad/s gyro noise is ~4.4e-5 rms), or with a plausible
  // set that excludes the true b, the estimate is never trusted and the design never changes.
  CHECK(redesigns_under_prbs(identification_config()) > 0);
  SelfTuningConfig tight = identification_config();
  tight.residual_ms_max = 1e-10;  // (1e-5 rad/s)^2
  LONGS_EQUAL(0, redesigns_under_prbs(tight));
  SelfTuningConfig implausible = identification_config();
  implausible.continuous_lower.b = -0.03;  // the true -0.035 is outside [-0.03, -1e-4]
  LONGS_EQUAL(0, redesigns_under_prbs(implausible));
}
