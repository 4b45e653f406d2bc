// The full-order observer (control/observer/full_order_observer) on the 4-state model of REMUS 100
// (sil's Jacobian at 1.5463 m/s), flown on the nonlinear REMUS model: its pitch estimate from depth
// alone (the gyro lost) against the truth, beside the 3-state Cristi1990 observer's on the same run.
#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Eigenvalues>

#include "control/observer/full_order_observer.hpp"
#include "control/observer/luenberger_observer.hpp"
#include "physics/linearise.hpp"
#include "physics/remus100_vehicle.hpp"
#include "physics/rk4.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::sil;
using namespace divepilot::sil::test;

namespace {

constexpr double kPeriod = 0.02;
const double kShaft1500 = 1500.0 * kRpmToRadS;
const double kTrimSpeed = kShaft1500 * std::sqrt(1.569759e-4 / 1.62);  // 1.5463 m/s (remus100_trim_test)

model::HeavePitchModel remus_model(const Linearisation& lin) {
  model::HeavePitchModel m;
  m.a = lin.model.A;
  m.b = lin.model.b;
  m.speed_m_s = lin.model.speed_m_s;
  m.min_speed_m_s = 1.3;
  m.max_speed_m_s = 1.8;
  return m;
}

struct PitchErrors {
  double full_order_max = 0.0;  // max |theta_hat - theta|, rad, after the first 10 s
  double three_state_max = 0.0;
  double full_order_w_max = 0.0;  // max |w_hat - w|, m/s, after the first 10 s
  double full_order_ratio = 0.0;  // theta_hat / theta at the end of the 10 deg dive (t = 50 s)
  double three_state_ratio = 0.0;
};

const core::Poles<4> kPoles4{-1.0, -1.2, -1.4, -1.6};
constexpr double kOffsetPole = -0.3;  // the plane offset's (observer.plane_offset_pole_per_s default)
const core::Poles<3> kPoles3{-1.0, -1.2, -1.4};

// 120 s of REMUS at 1500 rpm under a PD pitch loop on the true state (an oracle: the test is about
// the observers, not a law) tracking a pitch profile at the 2 deg/s a rate-limited guidance asks
// for: 10 deg down, level, 8 deg up, level. Both observers see only the depth (noise_m rms, from a
// fixed generator) and the plane applied, as with the gyro lost; same speed class of poles.
PitchErrors fly(double noise_m) {
  constexpr double kRamp = 0.0349;  // rad/s
  const Remus100Vehicle vehicle(neutral_remus100());
  const Linearisation lin = linearise(vehicle, kTrimSpeed);
  control::FullOrderObserver full;
  control::FullOrderChannels depth_only;
  CHECK(full.init(remus_model(lin), depth_only, kPoles4, kOffsetPole, kPeriod, 50).ok());
  control::ObserverDesign d3;
  const model::DivePlaneModel reduced{lin.pitch.a1, lin.pitch.a2, lin.pitch.b, lin.pitch.speed_m_s};
  CHECK(control::design_observer(reduced, control::MeasuredChannels{}, kPoles3, kPeriod, d3).ok());

  StateVector s = StateVector::Zero();
  s[state_index::u] = kTrimSpeed;
  s[state_index::z] = 20.0;
  control::LuenbergerObserver three(d3, model::StateVector(0.0, 0.0, s[state_index::z]));
  std::uint64_t lcg = 12345;
  const auto noise = [&] {  // uniform, scaled to the rms
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    return noise_m * std::sqrt(12.0) * (static_cast<double>(lcg >> 11) / 9007199254740992.0 - 0.5);
  };
  PitchErrors e;
  double delta = 0.0;
  double theta_d = 0.0;
  for (int k = 0; k <= 6000; ++k) {
    const double t = k * kPeriod;
    const double z_meas = s[state_index::z] + noise();
    const auto& xf = full.update(NAN, NAN, z_meas, delta, false);
    const auto& x3 = three.update(model::StateVector(NAN, NAN, z_meas), delta);
    if (t >= 10.0) {
      e.full_order_max = std::fmax(e.full_order_max, std::abs(xf(model::kHpPitch) - s[state_index::theta]));
      e.three_state_max = std::fmax(e.three_state_max, std::abs(x3(model::kPitch) - s[state_index::theta]));
      e.full_order_w_max = std::fmax(e.full_order_w_max, std::abs(xf(model::kHpHeave) - s[state_index::w]));
    }
    if (k == 2499) {
      e.full_order_ratio = xf(model::kHpPitch) / s[state_index::theta];
      e.three_state_ratio = x3(model::kPitch) / s[state_index::theta];
    }
    const double target = t < 20.0 ? 0.0 : t < 50.0 ? -0.1745 : t < 70.0 ? 0.0 : t < 100.0 ? 0.1396 : 0.0;
    theta_d += std::clamp(target - theta_d, -kRamp * kPeriod, kRamp * kPeriod);
    // Nose up needs a negative plane (b < 0); PD on the truth, held for the cycle.
    delta = std::clamp((-2.0 * (theta_d - s[state_index::theta]) + 1.5 * s[state_index::q]) / 1.751, -0.26, 0.26);
    ActuatorOutputs act;
    act.plane_rad = delta;
    act.shaft_speed_rad_s = kShaft1500;
    for (int i = 0; i < 4; ++i) {
      rk4_step(s, t, kPeriod / 4, [&](double, const StateVector& x) { return vehicle.derivative(x, act, {}); });
    }
  }
  return e;
}

}  // namespace

TEST_GROUP(FullOrderObserverOnRemus){};

// Measured: noiseless 0.044 rad (w 0.021 m/s), 2 cm noise 0.060 rad; the 3-state observer 0.163 rad,
// its steady 10 deg dive estimate 27 % of the truth (it has no heave: the depth rate it sees is
// U theta - w, and w is a third of U theta here), the 4-state one's within 2 %.
TEST(FullOrderObserverOnRemus, GyroLostPitchEstimateStaysWithinTheBound) {
  const PitchErrors clean = fly(0.0);
  const PitchErrors noisy = fly(0.02);
  CHECK_TEXT(clean.full_order_max < 0.05, std::to_string(clean.full_order_max).c_str());
  CHECK_TEXT(noisy.full_order_max < 0.07, std::to_string(noisy.full_order_max).c_str());
  CHECK_TEXT(clean.full_order_w_max < 0.03, std::to_string(clean.full_order_w_max).c_str());
  DOUBLES_EQUAL(1.0, clean.full_order_ratio, 0.03);
  // The 3-state observer on the same run: what the 4-state one fixes.
  CHECK_TEXT(noisy.three_state_max > 0.15, std::to_string(noisy.three_state_max).c_str());
  CHECK_TEXT(clean.three_state_ratio < 0.4, std::to_string(clean.three_state_ratio).c_str());
}

// The error of the estimate evolves as e(k) = (I - M c) Ad e(k-1): its eigenvalues are the
// designed poles mapped by the period, e^(p T), the plane offset's among them, for the configured
// observer and its twin.
TEST(FullOrderObserverOnRemus, ErrorPolesAreTheDesignedPolesMapped) {
  const Linearisation lin = linearise(Remus100Vehicle(neutral_remus100()), kTrimSpeed);
  control::FullOrderObserver obs;
  control::FullOrderChannels with_attitude;
  with_attitude.pitch = true;
  with_attitude.pitch_rate = true;
  const core::DesignStatus st = obs.init(remus_model(lin), with_attitude, kPoles4, kOffsetPole, kPeriod, 50);
  CHECK_TEXT(st.ok(), st.message);
  const double poles[5] = {kPoles4[0].real(), kPoles4[1].real(), kPoles4[2].real(), kPoles4[3].real(), kOffsetPole};
  for (const control::FullOrderDesign* d : {&obs.design(), &obs.depth_only_design()}) {
    const control::ObserverMatrix e = (control::ObserverMatrix::Identity() - d->m * d->c) * d->ad;
    const Eigen::EigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(e)};
    for (const double p : poles) {
      double best = 1.0;
      for (int i = 0; i < 5; ++i) best = std::fmin(best, std::abs(es.eigenvalues()(i) - std::exp(p * kPeriod)));
      char msg[64];
      std::snprintf(msg, sizeof msg, "%.3e", best);
      // Five poles within 0.015 of each other near 0.98: a cluster whose eigenvalues move by
      // ~1e-6 for coefficient errors of ~1e-15 (Ackermann on 5 states; measured 1.4e-6, where 4
      // states without the offset kept 1e-7); 5e-6 here is 2.5e-4 1/s on the continuous poles.
      CHECK_TEXT(best < 5e-6, msg);
    }
  }
  CHECK(obs.depth_only_design().c(model::kHpPitch) == 0.0);  // the twin measures depth only
  // Unmeasurable: nothing measured at all.
  control::FullOrderChannels none;
  none.depth = false;
  CHECK_FALSE(obs.init(remus_model(lin), none, kPoles4, kOffsetPole, kPeriod, 50).ok());
  CHECK_FALSE(obs.init(remus_model(lin), with_attitude, kPoles4, 0.0, kPeriod, 50).ok());  // offset pole >= 0
}

// A vehicle not trimmed neutral holds its depth with a plane offset d0 the model does not have.
// On the linear model itself as the plant (x+ = Ad x + bd (delta + d0), a PD pitch loop on the
// truth), the observer's fifth state learns d0 from depth alone and the estimates of the model's
// states converge to the truth: the error decays with the designed poles, the slowest the
// offset's (-0.3 1/s: e^(-0.3 * 60) = 1.5e-8 of the initial error after 60 s). The observer
// without the offset state read a trim plane as pitch: on yang2016-step-10-15m-raw (-8 deg of
// trim plane) its estimate stood at 75 to 90 deg while the vehicle flew within 20 deg of level.
TEST(FullOrderObserverOnRemus, ThePlaneOffsetIsLearntAndTheEstimatesAreUnbiased) {
  const Linearisation lin = linearise(Remus100Vehicle(neutral_remus100()), kTrimSpeed);
  control::FullOrderObserver obs;
  control::FullOrderChannels depth_only;
  CHECK(obs.init(remus_model(lin), depth_only, kPoles4, kOffsetPole, kPeriod, 50).ok());
  const control::FullOrderDesign& d = obs.design();
  const model::HeavePitchMatrix ad = d.ad.topLeftCorner<4, 4>();
  const model::HeavePitchVector bd = d.bd.head<4>();
  constexpr double kOffset = -0.1;  // rad of plane the trim needs
  model::HeavePitchVector x = model::HeavePitchVector::Zero();
  x(model::kHpDepth) = 20.0;
  double delta = 0.0;
  for (int k = 0; k <= 3000; ++k) {  // 60 s
    (void)obs.update(NAN, NAN, x(model::kHpDepth), delta, false);
    const double theta_d = 0.05 * std::sin(0.3 * k * kPeriod);  // keep the vehicle moving
    delta = (-2.0 * (theta_d - x(model::kHpPitch)) + 1.5 * x(model::kHpPitchRate)) / 1.751 - kOffset;
    x = ad * x + bd * (delta + kOffset);
  }
  (void)obs.update(NAN, NAN, x(model::kHpDepth), delta, false);
  DOUBLES_EQUAL(kOffset, obs.plane_offset(), 1e-4);
  DOUBLES_EQUAL(x(model::kHpPitch), obs.estimate()(model::kHpPitch), 1e-4);
  DOUBLES_EQUAL(x(model::kHpHeave), obs.estimate()(model::kHpHeave), 1e-4);
  DOUBLES_EQUAL(x(model::kHpDepth), obs.estimate()(model::kHpDepth), 1e-4);
}

// No start-up transient: the first update takes the measurements as the estimate (w = 0), and a
// cycle with the depth invalid only predicts.
TEST(FullOrderObserverOnRemus, TheFirstMeasurementsAreTheFirstEstimate) {
  const Linearisation lin = linearise(Remus100Vehicle(neutral_remus100()), kTrimSpeed);
  control::FullOrderObserver obs;
  control::FullOrderChannels ch;
  ch.pitch = true;
  ch.pitch_rate = true;
  CHECK(obs.init(remus_model(lin), ch, kPoles4, kOffsetPole, kPeriod, 50).ok());
  const model::HeavePitchVector x0 = obs.update(0.01, -0.05, 12.0, 0.0, true);
  DOUBLES_EQUAL(0.0, x0(model::kHpHeave), 0.0);
  DOUBLES_EQUAL(0.01, x0(model::kHpPitchRate), 0.0);
  DOUBLES_EQUAL(-0.05, x0(model::kHpPitch), 0.0);
  DOUBLES_EQUAL(12.0, x0(model::kHpDepth), 0.0);
  const control::ObserverVector x0_full = (control::ObserverVector() << x0, 0.0).finished();  // no offset yet
  const model::HeavePitchVector predicted = (obs.design().ad * x0_full + obs.design().bd * 0.02).head<4>();
  const model::HeavePitchVector x1 = obs.update(0.01, -0.05, NAN, 0.02, true);
  CHECK((x1 - predicted).cwiseAbs().maxCoeff() < 1e-15);
}

// Depth lost: the observer predicts on the model for max_coast_cycles (here 50, 1 s), then holds
// its estimate (REMUS's unstable pitch pair would otherwise grow it without bound), and the first
// depth after the outage is the estimate again (no transient from a stale state).
TEST(FullOrderObserverOnRemus, WithoutItsMeasurementsItPredictsForMaxCoastThenHoldsAndRestarts) {
  const Linearisation lin = linearise(Remus100Vehicle(neutral_remus100()), kTrimSpeed);
  control::FullOrderObserver obs;
  control::FullOrderChannels depth_only;
  CHECK(obs.init(remus_model(lin), depth_only, kPoles4, kOffsetPole, kPeriod, 50).ok());
  (void)obs.update(0.0, 0.0, 10.0, 0.0, true);
  model::HeavePitchVector x = obs.update(0.0, 0.0, 10.0, 0.05, true);  // a plane step: the state moves
  for (int i = 0; i < 50; ++i) {
    const control::ObserverVector x_full = (control::ObserverVector() << x, obs.plane_offset()).finished();
    const model::HeavePitchVector predicted = (obs.design().ad * x_full + obs.design().bd * 0.05).head<4>();
    x = obs.update(NAN, NAN, NAN, 0.05, true);
    CHECK((x - predicted).cwiseAbs().maxCoeff() < 1e-15);  // predicting
    CHECK_FALSE(obs.holding());
  }
  const model::HeavePitchVector held = x;
  for (int i = 0; i < 500; ++i) x = obs.update(NAN, NAN, NAN, 0.05, true);  // 10 s more without depth
  CHECK(obs.holding());
  CHECK((x - held).cwiseAbs().maxCoeff() == 0.0);
  const model::HeavePitchVector back = obs.update(0.02, -0.1, 11.5, 0.05, true);
  CHECK_FALSE(obs.holding());
  DOUBLES_EQUAL(0.0, back(model::kHpHeave), 0.0);
  DOUBLES_EQUAL(-0.1, back(model::kHpPitch), 0.0);
  DOUBLES_EQUAL(11.5, back(model::kHpDepth), 0.0);
}
