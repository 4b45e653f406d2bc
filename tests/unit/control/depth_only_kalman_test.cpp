// The depth-only observer's steady-state Kalman gain (control/observer/full_order_observer):
// the Riccati equation it solves, the gain's formula, that the filter is stable, that no placed
// pole set does better on the noise it was designed for, and that the observer as it runs has the
// covariance the design predicts (Monte Carlo on the linear model as the plant).
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <Eigen/Eigenvalues>

#include "control/observer/full_order_observer.hpp"
#include "remus100_jacobian.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using control::ObserverMatrix;
using control::ObserverRow;
using control::ObserverVector;

namespace {

constexpr double kPeriod = 0.02;
constexpr double kOffsetPole = -0.3;

// REMUS 100's 4-state model [w, q, theta, z] at 1500 rpm, 1.5463 m/s, neutral ballast.
model::HeavePitchModel remus_model() { return test::remus100_neutral_15463(); }

control::DepthOnlyKalman remus_noise() {
  control::DepthOnlyKalman k;  // the defaults: REMUS's depth sensor held 5 cycles
  k.enabled = true;
  return k;
}

// The noise the design assumes, per cycle: Q = diag(heave^2, pitch^2, 0, 0, drift^2) T.
ObserverMatrix process_noise(const control::DepthOnlyKalman& k) {
  ObserverMatrix q = ObserverMatrix::Zero();
  q(model::kHpHeave, model::kHpHeave) = k.heave_accel_m_s2 * k.heave_accel_m_s2 * kPeriod;
  q(model::kHpPitchRate, model::kHpPitchRate) = k.pitch_accel_rad_s2 * k.pitch_accel_rad_s2 * kPeriod;
  q(control::kPlaneOffset, control::kPlaneOffset) = k.offset_drift_rad * k.offset_drift_rad * kPeriod;
  return q;
}

// The steady-state covariance of the estimate after the correction, for any gain m of the
// current-estimator form x+ = (I - m c)(Ad x + bd u + v) + m n: the fixed point of
// S = F S F^T + (I - m c) Q (I - m c)^T + m R m^T with F = (I - m c) Ad (iterated: F is stable).
ObserverMatrix posterior_covariance(const control::FullOrderDesign& d, const ObserverMatrix& q, double r) {
  const ObserverMatrix g = ObserverMatrix::Identity() - d.m * d.c;
  const ObserverMatrix f = g * d.ad;
  const ObserverMatrix drive = g * q * g.transpose() + d.m * r * d.m.transpose();
  ObserverMatrix s = ObserverMatrix::Zero();
  for (int i = 0; i < 200000; ++i) {
    const ObserverMatrix next = f * s * f.transpose() + drive;
    if ((next - s).norm() <= 1e-16 * next.norm()) return next;
    s = next;
  }
  return s;
}

}  // namespace

TEST_GROUP(DepthOnlyKalman){};

// P is the prior covariance: P = Ad (P - P c^T c P / (c P c^T + R)) Ad^T + Q, to rounding; the
// predictor gain is lp = Ad P c^T / (c P c^T + R) and the corrector's m = P c^T / (...); the
// error (I - m c) Ad has every eigenvalue inside the unit circle.
TEST(DepthOnlyKalman, GainsSolveTheFilterRiccatiEquationAndAreStable) {
  const control::DepthOnlyKalman k = remus_noise();
  control::FullOrderDesign d;
  ObserverMatrix p;
  const core::DesignStatus st = control::design_depth_only_kalman(remus_model(), k, kPeriod, d, &p);
  CHECK_TEXT(st.ok(), st.message);
  const double r = k.depth_sd_m * k.depth_sd_m;
  const double innovation = d.c.dot(p * d.c.transpose()) + r;
  const ObserverMatrix rhs =
      d.ad * (p - p * d.c.transpose() * d.c * p / innovation) * d.ad.transpose() + process_noise(k);
  const double residual = (rhs - p).norm() / p.norm();
  CHECK_TEXT(residual < 1e-9, std::to_string(residual).c_str());
  CHECK(((d.ad * p * d.c.transpose() / innovation) - d.lp).norm() <= 1e-12 * d.lp.norm());
  CHECK(((p * d.c.transpose() / innovation) - d.m).norm() <= 1e-12 * d.m.norm());
  CHECK((p - p.transpose()).norm() <= 1e-12 * p.norm());
  CHECK(d.c(model::kHpDepth) == 1.0 && d.c.cwiseAbs().sum() == 1.0);  // depth alone
  const ObserverMatrix e = (ObserverMatrix::Identity() - d.m * d.c) * d.ad;
  const Eigen::EigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(e)};
  for (int i = 0; i < control::kObserverStates; ++i) {
    CHECK_TEXT(std::abs(es.eigenvalues()(i)) < 1.0, std::to_string(std::abs(es.eigenvalues()(i))).c_str());
  }
}

// The Kalman gain is the least-variance one for the noise it is designed for: every placed pole
// set of the 4-state observer (the default -1 .. -1.6, the faster -3 .. -3.9 of
// REMUS's gyro-loss configuration before this gain) has a larger pitch, heave and depth error variance on
// that noise. Computed sd of the pitch error: Kalman 0.089 rad, -3 .. -3.9 0.097, -2 .. -2.5 0.119,
// -1 .. -1.6 0.273 (the noise is a guess at what the linear model misses, so large).
TEST(DepthOnlyKalman, NoPlacedPoleSetHasALowerErrorVarianceOnItsNoise) {
  const control::DepthOnlyKalman k = remus_noise();
  const ObserverMatrix q = process_noise(k);
  const double r = k.depth_sd_m * k.depth_sd_m;
  control::FullOrderDesign kalman;
  CHECK(control::design_depth_only_kalman(remus_model(), k, kPeriod, kalman).ok());
  const ObserverMatrix best = posterior_covariance(kalman, q, r);
  const core::Poles<4> sets[] = {{-1.0, -1.2, -1.4, -1.6}, {-3.0, -3.3, -3.6, -3.9}, {-2.0, -2.0, -2.5, -2.5}};
  for (const core::Poles<4>& poles : sets) {
    control::FullOrderDesign placed;
    CHECK(control::design_full_order_observer(remus_model(), control::FullOrderChannels{}, poles, kOffsetPole, kPeriod,
                                              placed)
              .ok());
    const ObserverMatrix s = posterior_covariance(placed, q, r);
    for (const int i : {model::kHpHeave, model::kHpPitch, model::kHpDepth}) {
      char msg[96];
      std::snprintf(msg, sizeof msg, "state %d: Kalman %.4g, poles from %.1f: %.4g", i, best(i, i), poles[0].real(), s(i, i));
      CHECK_TEXT(best(i, i) < s(i, i), msg);
    }
  }
}

// The observer as it runs, on the linear model as the plant driven by exactly the noise of the
// design (Gaussian, fixed seed): the sample covariance of its error over 2000 s matches the
// design's posterior covariance P - m c P. The vehicle states' errors decay in 0.5 s or less
// (thousands of independent samples: their variances within 5 %, measured 0.3 .. 2.4 %); the plane
// offset's error in 42 s (some 50 samples, so its variance is known to about 20 % at one sd:
// within 15 %, measured -9.6 %). The seed is fixed, so the run is the same every time.
TEST(DepthOnlyKalman, TheRunningObserverHasTheDesignedCovariance) {
  const control::DepthOnlyKalman k = remus_noise();
  control::FullOrderDesign d;
  ObserverMatrix prior;
  CHECK(control::design_depth_only_kalman(remus_model(), k, kPeriod, d, &prior).ok());
  const ObserverMatrix posterior = prior - d.m * d.c * prior;
  control::FullOrderObserver obs;
  CHECK(obs.init(remus_model(), control::FullOrderChannels{}, {-1.0, -1.2, -1.4, -1.6}, kOffsetPole, kPeriod, 50, k).ok());
  CHECK((obs.design().m - d.m).norm() == 0.0);  // depth only configured: the Kalman gain runs

  std::mt19937_64 rng(20261218);
  std::normal_distribution<double> unit;
  ObserverVector x = ObserverVector::Zero();
  x(model::kHpDepth) = 20.0;
  x(control::kPlaneOffset) = -0.05;
  double delta = 0.0;
  Eigen::Matrix<double, 5, 5> sum = Eigen::Matrix<double, 5, 5>::Zero();
  int n = 0;
  constexpr int kSteps = 110000;  // 2200 s; the first 200 s are the transient from w = 0
  for (int step = 0; step < kSteps; ++step) {
    (void)obs.update(NAN, NAN, x(model::kHpDepth) + k.depth_sd_m * unit(rng), delta, false);
    if (step >= 10000) {
      ObserverVector err;
      err << obs.estimate() - x.head<4>(), obs.plane_offset() - x(control::kPlaneOffset);
      sum += err * err.transpose();
      ++n;
    }
    // A PD pitch loop on the truth keeps the plant near its operating point; the plane is known.
    delta = (2.0 * x(model::kHpPitch) + 1.5 * x(model::kHpPitchRate)) / 1.7;  // unlimited: a linear plant
    x = d.ad * x + d.bd * delta;
    x(model::kHpHeave) += k.heave_accel_m_s2 * std::sqrt(kPeriod) * unit(rng);
    x(model::kHpPitchRate) += k.pitch_accel_rad_s2 * std::sqrt(kPeriod) * unit(rng);
    x(control::kPlaneOffset) += k.offset_drift_rad * std::sqrt(kPeriod) * unit(rng);
  }
  const Eigen::Matrix<double, 5, 5> sample = sum / n;
  for (int i = 0; i < control::kObserverStates; ++i) {
    char msg[96];
    std::snprintf(msg, sizeof msg, "state %d: sample %.4g, designed %.4g", i, sample(i, i), posterior(i, i));
    DOUBLES_EQUAL_TEXT(1.0, sample(i, i) / posterior(i, i), i == control::kPlaneOffset ? 0.15 : 0.05, msg);
  }
}

// With the gyro measured, the configured observer keeps its placed poles and the depth-only twin
// (the one the lost gyro switches to) takes the Kalman gain.
TEST(DepthOnlyKalman, WithTheGyroMeasuredOnlyTheTwinTakesTheKalmanGain) {
  const control::DepthOnlyKalman k = remus_noise();
  control::FullOrderDesign kalman;
  CHECK(control::design_depth_only_kalman(remus_model(), k, kPeriod, kalman).ok());
  control::FullOrderChannels gyro;
  gyro.pitch = true;
  gyro.pitch_rate = true;
  const core::Poles<4> poles{-1.0, -1.2, -1.4, -1.6};
  control::FullOrderDesign placed;
  CHECK(control::design_full_order_observer(remus_model(), gyro, poles, kOffsetPole, kPeriod, placed).ok());
  control::FullOrderObserver obs;
  CHECK(obs.init(remus_model(), gyro, poles, kOffsetPole, kPeriod, 50, k).ok());
  CHECK((obs.design().m - placed.m).norm() == 0.0);
  CHECK((obs.depth_only_design().m - kalman.m).norm() == 0.0);
  control::FullOrderObserver without;  // kalman.enabled false: poles for both
  CHECK(without.init(remus_model(), gyro, poles, kOffsetPole, kPeriod, 50).ok());
  CHECK((without.depth_only_design().m - kalman.m).norm() > 1e-3);
}

// "kalman_without_gyro" on an observer of depth alone: its placed poles while the attitude is
// valid, the Kalman gain while it is not; plain "kalman" gives it the Kalman gain throughout.
TEST(DepthOnlyKalman, WithoutGyroOnlyTheDepthAloneObserverSwitchesToTheKalmanGain) {
  control::DepthOnlyKalman k = remus_noise();
  control::FullOrderDesign kalman;
  CHECK(control::design_depth_only_kalman(remus_model(), k, kPeriod, kalman).ok());
  const control::FullOrderChannels depth_alone;
  const core::Poles<4> poles{-1.0, -1.2, -1.4, -1.6};
  control::FullOrderDesign placed;
  CHECK(control::design_full_order_observer(remus_model(), depth_alone, poles, kOffsetPole, kPeriod, placed).ok());
  control::FullOrderObserver always;
  CHECK(always.init(remus_model(), depth_alone, poles, kOffsetPole, kPeriod, 50, k).ok());
  CHECK((always.design().m - kalman.m).norm() == 0.0);
  k.gyro_lost_only = true;
  control::FullOrderObserver obs;
  CHECK(obs.init(remus_model(), depth_alone, poles, kOffsetPole, kPeriod, 50, k).ok());
  CHECK((obs.design().m - placed.m).norm() == 0.0);
  CHECK((obs.depth_only_design().m - kalman.m).norm() == 0.0);
  CHECK((placed.m - kalman.m).norm() > 1e-3);
  obs.update(NAN, NAN, 10.0, 0.0, true);
  obs.update(NAN, NAN, 10.0, 0.0, true);
  CHECK_FALSE(obs.on_depth_only());
  obs.update(NAN, NAN, 10.0, 0.0, false);
  CHECK_TRUE(obs.on_depth_only());
  obs.update(NAN, NAN, 10.0, 0.0, true);
  CHECK_FALSE(obs.on_depth_only());
}

// Noise figures the filter cannot use: a depth sd or offset drift of zero (R singular; the offset
// unobservable as a constant), negative or non-finite values. Design fails with a message.
TEST(DepthOnlyKalman, NoiseFiguresOutsideTheirDomainFailTheDesign) {
  const auto fails = [](void (*edit)(control::DepthOnlyKalman&)) {
    control::DepthOnlyKalman k = remus_noise();
    edit(k);
    control::FullOrderDesign d;
    const core::DesignStatus st = control::design_depth_only_kalman(remus_model(), k, kPeriod, d);
    return !st.ok() && std::string(st.message).find("Kalman noise") != std::string::npos;
  };
  CHECK(fails([](control::DepthOnlyKalman& k) { k.depth_sd_m = 0.0; }));
  CHECK(fails([](control::DepthOnlyKalman& k) { k.depth_sd_m = NAN; }));
  CHECK(fails([](control::DepthOnlyKalman& k) { k.heave_accel_m_s2 = -0.1; }));
  CHECK(fails([](control::DepthOnlyKalman& k) { k.pitch_accel_rad_s2 = INFINITY; }));
  CHECK(fails([](control::DepthOnlyKalman& k) { k.offset_drift_rad = 0.0; }));
  control::DepthOnlyKalman ok = remus_noise();
  ok.heave_accel_m_s2 = 0.0;  // no heave noise at all is a valid (if optimistic) model
  control::FullOrderDesign d;
  CHECK(control::design_depth_only_kalman(remus_model(), ok, kPeriod, d).ok());
  CHECK_FALSE(control::design_depth_only_kalman(remus_model(), remus_noise(), 0.0, d).ok());
}
