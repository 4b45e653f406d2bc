// smc.reference_feedforward (control/smc/reference_state.hpp): the reference's state and plane on
// Cristi1990's linear model (a1 = 0.7, a2 = 0.03, b = -0.035, U0 = 6 ft/s), and the law that tracks
// a moving reference with it against the published law that lags it.
#include <cmath>
#include <cstdio>

#include "closed_loop.hpp"
#include "control/smc/reference_state.hpp"
#include "control/smc/sliding_mode_controller.hpp"
#include "control/smc/sliding_mode_design.hpp"
#include "remus100_jacobian.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;

namespace {

const model::DivePlaneModel kModel{0.7, 0.03, -0.035, 6.0};
constexpr double kPeriod = 0.02;

SlidingModeDesign cristi_design() {
  SlidingModeDesign d;
  CHECK(design_sliding_mode(kModel, {0.0, -0.25, -0.27}, d).ok());  // Cristi1990 Fig. 3
  return d;
}

// zr = Z sin(w t) and its derivatives: a reference any state can follow exactly.
DepthReferenceInput sine_reference(double t, double amplitude, double w) {
  return {amplitude * std::sin(w * t), amplitude * w * std::cos(w * t), -amplitude * w * w * std::sin(w * t),
          -amplitude * w * w * w * std::cos(w * t)};
}

// The largest |z - zr| after the first period, flying the linear model itself from the reference's
// state with the law's `fraction` of feedforward.
double max_lag(double fraction) {
  SlidingModeGains gains{4.0, 0.4, 0.4};
  gains.reference_feedforward = fraction;
  SlidingModeController smc(cristi_design(), gains);
  constexpr double kZ = 20.0;  // ft
  constexpr double kW = 0.05;  // rad/s: a 126 s period, 1 ft/s at most (theta_r up to 9.5 deg)
  const DepthReferenceInput r0 = sine_reference(0.0, kZ, kW);
  model::StateVector x{r0.accel_m_s2 / -kModel.u0, r0.rate_m_s / -kModel.u0, r0.z_m};
  double worst = 0.0;
  for (int k = 0; k < 30000; ++k) {  // 600 s
    const double t = k * kPeriod;
    LawInput in;
    in.reference = sine_reference(t, kZ, kW);
    in.error = x - model::StateVector(0.0, 0.0, in.reference.z_m);
    const double delta = smc.step(in);
    if (t > 126.0) worst = std::fmax(worst, std::abs(x(2) - in.reference.z_m));
    for (int i = 0; i < 4; ++i) x = test::rk4(kModel, x, delta, kPeriod / 4.0);
  }
  return worst;
}

}  // namespace

TEST_GROUP(SmcReferenceFeedforward){};

// On a steady descent at zr' = 1.2 ft/s the reference asks theta_r = -zr'/U0 = -0.2 rad, q_r = 0
// and the plane that holds that pitch against the restoring moment, a2 theta_r / b = 0.1714 rad
// (q' = -a1 q - a2 theta + b delta = 0); the model held there moves exactly as the reference does.
TEST(SmcReferenceFeedforward, TheReferenceStateOfASteadyDescentIsTheModelsTrim) {
  const SlidingModeDesign d = cristi_design();
  const ReferenceState r = reference_state(d, dive_trim(d), {10.0, 1.2, 0.0, 0.0});
  DOUBLES_EQUAL(0.0, r.offset(model::kPitchRate), 1e-15);
  DOUBLES_EQUAL(-0.2, r.offset(model::kPitch), 1e-15);
  DOUBLES_EQUAL(0.0, r.offset(model::kDepth), 0.0);
  DOUBLES_EQUAL(0.03 * -0.2 / -0.035, r.plane_rad, 1e-12);
  const model::StateVector x_dot = kModel.derivative(r.offset, r.plane_rad);
  CHECK((x_dot - model::StateVector(0.0, 0.0, 1.2)).cwiseAbs().maxCoeff() < 1e-12);
  // With acceleration and jerk: x_r' = [q_r', q_r, zr'] exactly.
  const ReferenceState m = reference_state(d, dive_trim(d), {10.0, 0.6, 0.03, -0.004});
  const model::StateVector m_dot = kModel.derivative(m.offset, m.plane_rad);
  CHECK((m_dot - model::StateVector(-0.004 / -6.0, 0.03 / -6.0, 0.6)).cwiseAbs().maxCoeff() < 1e-12);
  // A non-finite reference derivative: no feedforward at all, rather than a NaN plane.
  const ReferenceState bad = reference_state(d, dive_trim(d), {10.0, NAN, 0.0, 0.0});
  CHECK(bad.offset.isZero() && bad.plane_rad == 0.0);
}

// The law as published regulates to zr and lags a moving reference; with the full feedforward the
// model, started on the reference, stays on it but for the cycle's hold. Measured: 10.1 ft lag
// without, 0.0009 ft with (20 ft, 126 s sine), 5.07 ft at 0.5 (the error is linear in 1 - f).
TEST(SmcReferenceFeedforward, WithItTheLawTracksAMovingReferenceWithoutItItLags) {
  const double none = max_lag(0.0);
  const double half = max_lag(0.5);
  const double full = max_lag(1.0);
  char msg[96];
  std::snprintf(msg, sizeof msg, "lag %.4f / %.4f / %.4f ft", none, half, full);
  CHECK_TEXT(none > 5.0, msg);
  CHECK_TEXT(full < 0.01, msg);
  CHECK_TEXT(std::abs(half - 0.5 * none) < 0.05 * none, msg);
}

// REMUS 100's 4-state model at 1.5463 m/s (remus100-default.autopilot.toml's): the trim it gives
// holds w, q and theta still while the depth changes at exactly the rate asked; the 3-state
// model's is k_theta = -1/U0, k_delta = -a2/(b U0).
TEST(SmcReferenceFeedforward, TheFourStateTrimIsAnEquilibriumOfThatModel) {
  const model::HeavePitchModel m = test::remus100_neutral_15463();
  DiveTrim trim;
  CHECK(dive_trim(m, trim));
  DOUBLES_EQUAL(-0.676, trim.theta_per_rate, 5e-4);
  DOUBLES_EQUAL(0.149, trim.plane_per_rate, 5e-4);
  // Solve for w as well and check the whole derivative: [w', q', theta', z'] = [0, 0, 0, 1].
  const double w = -(m.a(0, 2) * trim.theta_per_rate + m.b(0) * trim.plane_per_rate) / m.a(0, 0);
  const model::HeavePitchVector x{w, 0.0, trim.theta_per_rate, 0.0};
  const model::HeavePitchVector x_dot = m.a * x + m.b * trim.plane_per_rate;
  CHECK((x_dot - model::HeavePitchVector(0.0, 0.0, 0.0, 1.0)).cwiseAbs().maxCoeff() < 1e-12);
  const DiveTrim three = dive_trim(cristi_design());
  DOUBLES_EQUAL(-1.0 / 6.0, three.theta_per_rate, 1e-15);
  DOUBLES_EQUAL(-0.03 / (-0.035 * 6.0), three.plane_per_rate, 1e-15);
  model::HeavePitchModel singular;  // no plane effectiveness, no heave: nothing to solve
  CHECK_FALSE(dive_trim(singular, trim));
}

// In PITCH style (no depth loop) the feedforward is not applied: the law is Cristi1990's.
TEST(SmcReferenceFeedforward, PitchStyleIgnoresTheReference) {
  SlidingModeGains gains{4.0, 0.4, 0.4};
  gains.reference_feedforward = 1.0;
  SlidingModeController with(cristi_design(), gains);
  SlidingModeController without(cristi_design(), SlidingModeGains{4.0, 0.4, 0.4});
  LawInput in;
  in.error = model::StateVector(0.01, -0.05, 0.0);
  in.reference = {10.0, 1.2, 0.0, 0.0};
  in.depth_style = false;
  DOUBLES_EQUAL(without.step(in), with.step(in), 0.0);
  in.depth_style = true;
  CHECK(std::abs(without.step(in) - with.step(in)) > 0.01);
}
