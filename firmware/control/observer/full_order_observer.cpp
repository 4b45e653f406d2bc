#include "control/observer/full_order_observer.hpp"

#include <cmath>

#include <Eigen/LU>

#include "core/discretise.hpp"
#include "core/observer_gain.hpp"
#include "core/riccati.hpp"

namespace divepilot::control {

using core::DesignError;
using core::DesignStatus;

namespace {

// Ad = [[Ad4, bd], [0, 1]], bd = [bd4; 0]: the model discretised (ZOH) with the offset held.
DesignStatus discretise_with_offset(const model::HeavePitchModel& model, double period_s, FullOrderDesign& d) noexcept {
  core::DiscreteModel<4> disc;
  if (const auto st = core::discretise_zoh<4>(model.a, model.b, period_s, disc); !st.ok()) return st;
  d.ad = ObserverMatrix::Identity();
  d.ad.topLeftCorner<4, 4>() = disc.ad;
  d.ad.topRightCorner<4, 1>() = disc.bd;  // a constant offset is held over the cycle like δ
  d.bd = ObserverVector::Zero();
  d.bd.head<4>() = disc.bd;
  d.period_s = period_s;
  return DesignStatus::success();
}

}  // namespace

DesignStatus design_full_order_observer(const model::HeavePitchModel& model, const FullOrderChannels& channels,
                                        const core::Poles<4>& continuous_poles, double offset_pole, double period_s,
                                        FullOrderDesign& out) noexcept {
  if (!model.finite()) return DesignStatus::failure(DesignError::not_finite, "4-state model not finite");
  if (!(period_s > 0.0)) return DesignStatus::failure(DesignError::bad_argument, "period must be > 0");
  if (!(offset_pole < 0.0) || !std::isfinite(offset_pole)) {
    return DesignStatus::failure(DesignError::bad_argument, "the plane offset's pole must be < 0");
  }
  constexpr int n = kObserverStates;
  FullOrderDesign d;
  d.period_s = period_s;
  d.c = ObserverRow::Zero();
  if (channels.pitch_rate) d.c(model::kHpPitchRate) = channels.weights[0];
  if (channels.pitch) d.c(model::kHpPitch) = channels.weights[1];
  if (channels.depth) d.c(model::kHpDepth) = channels.weights[2];
  if (!d.c.allFinite() || d.c.isZero(0.0)) {
    return DesignStatus::failure(DesignError::bad_argument, "observer needs a measured channel");
  }
  // Observability is tested on the continuous pair (A, c), here with the offset's fifth state:
  // at 50 Hz the discrete observability matrix has rows differing by O(T), a Hadamard ratio far
  // below the rank test's 1e-10 (of order T^6, ~6e-11, already for 4 states), though sampling
  // keeps (Ad, c) as observable as (A, c) unless two eigenvalues of A differ by a multiple of
  // 2 pi i / T. Ackermann on (Ad, c) then loses ~6 of its ~16 digits on 5 states, which the pole
  // test of the unit tests checks.
  // The offset enters where the plane does: A_aug = [[A, b], [0, 0]].
  ObserverMatrix a = ObserverMatrix::Zero();
  a.topLeftCorner<4, 4>() = model.a;
  a.topRightCorner<4, 1>() = model.b;
  if (core::hadamard_ratio<n>(core::controllability_matrix<n>(a.transpose(), d.c.transpose())) <
      core::kRankRatioTolerance) {
    return DesignStatus::failure(DesignError::not_observable, "(A, c) with the plane offset is not observable");
  }
  if (const auto st = discretise_with_offset(model, period_s, d); !st.ok()) return st;
  core::Poles<n> z_poles;
  for (std::size_t i = 0; i < 4; ++i) z_poles[i] = std::exp(continuous_poles[i] * period_s);
  z_poles[4] = std::exp(offset_pole * period_s);
  if (const auto st = core::observer_gain<n>(d.ad, d.c, z_poles, d.lp, 0.0); !st.ok()) return st;
  d.m = d.ad.partialPivLu().solve(d.lp);
  if (!d.m.allFinite()) return DesignStatus::failure(DesignError::not_finite, "observer gain overflowed");
  out = d;
  return DesignStatus::success();
}

bool DepthOnlyKalman::valid() const noexcept {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  return positive(depth_sd_m) && non_negative(heave_accel_m_s2) && non_negative(pitch_accel_rad_s2) &&
         positive(offset_drift_rad);
}

DesignStatus design_depth_only_kalman(const model::HeavePitchModel& model, const DepthOnlyKalman& k, double period_s,
                                      FullOrderDesign& out, ObserverMatrix* p) {
  if (!model.finite()) return DesignStatus::failure(DesignError::not_finite, "4-state model not finite");
  if (!(period_s > 0.0)) return DesignStatus::failure(DesignError::bad_argument, "period must be > 0");
  if (!k.valid()) {
    return DesignStatus::failure(DesignError::bad_argument,
                                 "Kalman noise: depth sd and offset drift must be > 0, accelerations >= 0");
  }
  FullOrderDesign d;
  if (const auto st = discretise_with_offset(model, period_s, d); !st.ok()) return st;
  d.c = ObserverRow::Zero();
  d.c(model::kHpDepth) = 1.0;
  ObserverMatrix q = ObserverMatrix::Zero();
  q(model::kHpHeave, model::kHpHeave) = k.heave_accel_m_s2 * k.heave_accel_m_s2 * period_s;
  q(model::kHpPitchRate, model::kHpPitchRate) = k.pitch_accel_rad_s2 * k.pitch_accel_rad_s2 * period_s;
  q(kPlaneOffset, kPlaneOffset) = k.offset_drift_rad * k.offset_drift_rad * period_s;
  const Eigen::Matrix<double, 1, 1> r{k.depth_sd_m * k.depth_sd_m};
  // The filter is the dual of the regulator: the DARE on (Ad^T, c^T) is the prior covariance's.
  ObserverMatrix prior;
  ObserverRow gain_t;  // (R + c P c^T)^-1 c P Ad^T = lp^T
  if (const auto st = core::solve_dare<kObserverStates, 1>(d.ad.transpose(), d.c.transpose(), q, r, prior, gain_t);
      !st.ok()) {
    return st;
  }
  d.lp = gain_t.transpose();
  d.m = prior * d.c.transpose() / (d.c.dot(prior * d.c.transpose()) + r(0, 0));
  if (!d.lp.allFinite() || !d.m.allFinite()) return DesignStatus::failure(DesignError::not_finite, "Kalman gain overflowed");
  out = d;
  if (p != nullptr) *p = prior;
  return DesignStatus::success();
}

DesignStatus FullOrderObserver::init(const model::HeavePitchModel& model, const FullOrderChannels& channels,
                                     const core::Poles<4>& continuous_poles, double offset_pole, double period_s,
                                     int max_coast_cycles, const DepthOnlyKalman& kalman) {
  if (max_coast_cycles < 0) return DesignStatus::failure(DesignError::bad_argument, "max_coast_cycles < 0");
  const bool measures_attitude = channels.pitch_rate || channels.pitch;
  // The twin runs while the attitude is invalid: on depth alone when the configured observer
  // measures the attitude; with the Kalman gain when that gain is for the gyro's loss only.
  const bool has_twin = measures_attitude || (kalman.enabled && kalman.gyro_lost_only);
  FullOrderDesign configured;
  if (kalman.enabled && !measures_attitude && !kalman.gyro_lost_only) {
    if (!channels.depth) return DesignStatus::failure(DesignError::bad_argument, "observer needs a measured channel");
    if (const auto st = design_depth_only_kalman(model, kalman, period_s, configured); !st.ok()) return st;
  } else if (const auto st = design_full_order_observer(model, channels, continuous_poles, offset_pole, period_s, configured);
             !st.ok()) {
    return st;
  }
  FullOrderDesign twin;
  if (has_twin) {
    FullOrderChannels depth_only;
    depth_only.weights = channels.weights;
    const DesignStatus st = kalman.enabled
                                ? design_depth_only_kalman(model, kalman, period_s, twin)
                                : design_full_order_observer(model, depth_only, continuous_poles, offset_pole, period_s, twin);
    if (!st.ok()) return st;
  }
  configured_ = configured;
  twin_ = twin;
  has_twin_ = has_twin;
  on_twin_ = false;
  started_ = false;
  max_coast_cycles_ = max_coast_cycles;
  coasting_ = 0;
  x_hat_.setZero();
  return DesignStatus::success();
}

model::HeavePitchVector FullOrderObserver::update(double q, double theta, double z, double previous_delta,
                                                  bool attitude_valid) noexcept {
  on_twin_ = has_twin_ && !attitude_valid;
  const FullOrderDesign& d = on_twin_ ? twin_ : configured_;
  if (!started_) {
    // The first measurements are the estimate: nothing to converge from.
    if (!std::isfinite(z)) return estimate();
    // The offset learnt before a restart is kept: the vehicle's trim did not change with the outage.
    x_hat_.head<4>() << 0.0, (attitude_valid && std::isfinite(q)) ? q : 0.0,
        (attitude_valid && std::isfinite(theta)) ? theta : 0.0, z;
    started_ = true;
    coasting_ = 0;
    return estimate();
  }
  const double y[3] = {q, theta, z};
  bool measured = true;
  double innovation = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double w = d.c(i + 1);
    if (w == 0.0) continue;
    measured = measured && std::isfinite(y[i]);
    innovation += w * y[i];
  }
  if (!measured) {
    if (coasting_ <= max_coast_cycles_) ++coasting_;
    if (coasting_ > max_coast_cycles_) {
      started_ = false;  // hold; the next measurements are the estimate again
      return estimate();
    }
    if (std::isfinite(previous_delta)) x_hat_ = d.ad * x_hat_ + d.bd * previous_delta;
    return estimate();
  }
  coasting_ = 0;
  if (std::isfinite(previous_delta)) x_hat_ = d.ad * x_hat_ + d.bd * previous_delta;
  innovation -= d.c.dot(x_hat_);
  x_hat_ += d.m * innovation;
  return estimate();
}

}  // namespace divepilot::control
