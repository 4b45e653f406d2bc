#include "control/observer/luenberger_observer.hpp"

#include <cmath>

#include <Eigen/LU>

#include "core/discretise.hpp"
#include "core/observer_gain.hpp"

namespace divepilot::control {

using core::DesignError;
using core::DesignStatus;

DesignStatus design_observer(const model::DivePlaneModel& model, const MeasuredChannels& channels,
                             const core::Poles<3>& continuous_poles, double period_s,
                             ObserverDesign& out) noexcept {
  ObserverDesign d;
  d.period_s = period_s;
  d.weights = model::StateVector(channels.pitch_rate ? channels.weights(0) : 0.0,
                                 channels.pitch ? channels.weights(1) : 0.0,
                                 channels.depth ? channels.weights(2) : 0.0);
  if (!d.weights.allFinite() || d.weights.isZero(0.0)) {
    return DesignStatus::failure(DesignError::bad_argument, "observer needs a measured channel");
  }
  d.c = d.weights.transpose();
  core::DiscreteModel<3> disc;
  if (const auto st = core::discretise_zoh<3>(model.a_matrix(), model.b_vector(), period_s, disc);
      !st.ok()) {
    return st;
  }
  d.ad = disc.ad;
  d.bd = disc.bd;
  core::Poles<3> z_poles;
  for (std::size_t i = 0; i < z_poles.size(); ++i) z_poles[i] = std::exp(continuous_poles[i] * period_s);
  if (const auto st = core::observer_gain<3>(d.ad, d.c, z_poles, d.lp); !st.ok()) return st;
  d.m = d.ad.partialPivLu().solve(d.lp);
  if (!d.m.allFinite()) return DesignStatus::failure(DesignError::not_finite, "observer gain overflowed");
  out = d;
  return DesignStatus::success();
}

LuenbergerObserver::LuenbergerObserver(const ObserverDesign& design,
                                       const model::StateVector& initial) noexcept
    : design_(design), x_hat_(initial) {}

void LuenbergerObserver::reset(const model::StateVector& x) noexcept {
  x_hat_ = x;
  first_ = true;
}

const model::StateVector& LuenbergerObserver::update(const model::StateVector& y,
                                                     double previous_delta) noexcept {
  if (!first_ && std::isfinite(previous_delta)) {
    x_hat_ = design_.ad * x_hat_ + design_.bd * previous_delta;
  }
  first_ = false;
  double innovation = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (design_.weights(i) == 0.0) continue;
    if (!std::isfinite(y(i))) return x_hat_;
    innovation += design_.weights(i) * y(i);
  }
  innovation -= design_.c.dot(x_hat_);
  x_hat_ += design_.m * innovation;
  return x_hat_;
}

}  // namespace divepilot::control
