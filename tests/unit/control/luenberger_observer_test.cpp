#include <cmath>

#include <Eigen/Eigenvalues>

#include "control/observer/luenberger_observer.hpp"
#include "control/observer/state_source.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;

namespace {
const model::DivePlaneModel kNominal{0.7, 0.03, -0.035, 6.0};
constexpr double kPeriod = 0.02;

// The error of x_hat(k) evolves as e(k) = (I - M c) Ad e(k-1); its eigenvalues must be e^(p T).
void check_error_poles(const ObserverDesign& d, const core::Poles<3>& poles) {
  const model::StateMatrix e = (model::StateMatrix::Identity() - d.m * d.c) * d.ad;
  const Eigen::EigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(e)};
  for (const auto& p : poles) {
    const double want = std::exp(p.real() * kPeriod);
    double best = 1.0;
    for (int i = 0; i < 3; ++i) best = std::min(best, std::abs(es.eigenvalues()(i) - want));
    CHECK(best < 1e-9);
  }
}
}  // namespace

TEST_GROUP(LuenbergerObserver){};

TEST(LuenbergerObserver, DepthOnlyErrorPolesAreMappedCristi1990Poles) {
  ObserverDesign d;
  CHECK(design_observer(kNominal, MeasuredChannels{}, {-4.5, -4.75, -4.95}, kPeriod, d).ok());
  check_error_poles(d, {-4.5, -4.75, -4.95});
  CHECK(design_observer(kNominal, MeasuredChannels{}, {-6.57, -6.85, -7.13}, kPeriod, d).ok());
  check_error_poles(d, {-6.57, -6.85, -7.13});
}

TEST(LuenbergerObserver, InitialErrorDecaysModeByModeAtTheDesignedRate) {
  const core::Poles<3> poles{-4.5, -4.75, -4.95};
  ObserverDesign d;
  CHECK(design_observer(kNominal, MeasuredChannels{}, poles, kPeriod, d).ok());
  const model::StateMatrix e = (model::StateMatrix::Identity() - d.m * d.c) * d.ad;
  // Left eigenvectors w_i of the error map: w_i^T e(k) = e^(p_i k T) w_i^T e(0) exactly.
  const Eigen::EigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(e.transpose())};
  model::StateVector x(0.01, -0.02, 50.0);             // the vehicle
  LuenbergerObserver obs(d, model::StateVector(0.0, 0.0, 45.0));  // 5 ft and the attitude wrong
  obs.update(model::StateVector(0.0, 0.0, x(2)), 0.0);
  const model::StateVector e0 = x - obs.estimate();
  const double delta = 0.1;
  const int steps = 150;  // 3 s
  for (int k = 0; k < steps; ++k) {
    x = d.ad * x + d.bd * delta;  // the plant exactly as the observer models it
    obs.update(model::StateVector(0.0, 0.0, x(2)), delta);
  }
  const model::StateVector e1 = x - obs.estimate();
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3cd w = es.eigenvectors().col(i);
    const std::complex<double> lambda = es.eigenvalues()(i);
    const std::complex<double> want = std::pow(lambda, steps) * w.dot(e0.cast<std::complex<double>>());
    const std::complex<double> got = w.dot(e1.cast<std::complex<double>>());
    CHECK(std::abs(got - want) < 1e-9 * (1.0 + std::abs(w.dot(e0.cast<std::complex<double>>()))));
  }
  // Three close poles make the error map far from normal (large modal coefficients that cancel
  // at k = 0), so |e| itself is not bounded by e^(-4.5 t) |e0|; the modal test above is the exact
  // statement. The first depth correction kicks q_hat by ~1 rad/s (high-gain peaking of a
  // depth-only observer); 3 s later every error component is below 1 % of the initial 5 ft.
  CHECK(e1.cwiseAbs().maxCoeff() < 0.05);
}

TEST(LuenbergerObserver, AnyObservableSubsetOfChannels) {
  MeasuredChannels ch;
  ch.pitch = true;
  ch.depth = true;
  ObserverDesign d;
  CHECK(design_observer(kNominal, ch, {-3.0, -3.5, -4.0}, kPeriod, d).ok());
  check_error_poles(d, {-3.0, -3.5, -4.0});
}

TEST(LuenbergerObserver, PitchRateAloneCannotObserveDepth) {
  MeasuredChannels ch;
  ch.pitch_rate = true;
  ch.depth = false;
  ObserverDesign d;
  CHECK(design_observer(kNominal, ch, {-3.0, -3.5, -4.0}, kPeriod, d).code ==
        core::DesignError::not_observable);
}

TEST(LuenbergerObserver, NoChannelIsABadArgument) {
  MeasuredChannels ch;
  ch.depth = false;
  ObserverDesign d;
  CHECK(design_observer(kNominal, ch, {-3.0, -3.5, -4.0}, kPeriod, d).code ==
        core::DesignError::bad_argument);
}

TEST(LuenbergerObserver, StateSourceFallsBackToObservedWhenGyroIsLost) {
  const model::StateVector measured(0.01, 0.02, 3.0), observed(0.011, 0.019, 3.1);
  DOUBLES_EQUAL(0.01, select_state(StateSource::measured, true, measured, observed)(0), 0.0);
  DOUBLES_EQUAL(0.011, select_state(StateSource::measured, false, measured, observed)(0), 0.0);
  DOUBLES_EQUAL(0.011, select_state(StateSource::observed, true, measured, observed)(0), 0.0);
  const model::StateVector nan_q(std::nan(""), 0.02, 3.0);
  DOUBLES_EQUAL(0.011, select_state(StateSource::measured, true, nan_q, observed)(0), 0.0);
}
