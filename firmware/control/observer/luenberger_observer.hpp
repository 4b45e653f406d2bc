#pragma once
// Discrete Luenberger observer of the dive-plane state (Cristi1990, sec. V, eq. 36) in
// current-estimator form, designed for the cycle period.
//
// Any subset of [q, theta, z] may be measured. The measured channels are combined into one
// innovation y_c = sum_i w_i y_i (weights from the config, default 1), c_c = sum_i w_i e_i^T, and
// all three poles are placed on the single-output pair (Ad, c_c) by duality. With depth only this
// is exactly Cristi1990's observer; with more channels it keeps the placement unique and well defined
// (a multi-output gain has spare freedom that pole placement alone does not fix).
//
// Cycle k:  x_pred = Ad x_hat(k-1) + bd u(k-1);   x_hat(k) = x_pred + M (y_c(k) - c_c x_pred).
// The prediction error obeys e(k+1) = (Ad - Lp c_c) e(k) with Lp = Ad M, so Lp is placed at
// z_i = e^(p_i T) (the continuous design poles mapped by the cycle period) and M = Ad^-1 Lp.

#include "core/design_status.hpp"
#include "core/poles.hpp"
#include "model/dive_plane_model.hpp"

namespace divepilot::control {

struct MeasuredChannels {
  bool pitch_rate{false};
  bool pitch{false};
  bool depth{true};
  model::StateVector weights{1.0, 1.0, 1.0};  // innovation weight of each channel when measured
};

struct ObserverDesign {
  model::StateMatrix ad;
  model::StateVector bd;
  model::StateRow c;          // combined output row c_c
  model::StateVector weights; // w_i, zero for unmeasured channels
  model::StateVector lp;      // prediction-form gain: eig(Ad - lp c) = e^(p_i T)
  model::StateVector m;       // current-form gain Ad^-1 lp
  double period_s{0.0};
};

[[nodiscard]] core::DesignStatus design_observer(const model::DivePlaneModel& model,
                                                 const MeasuredChannels& channels,
                                                 const core::Poles<3>& continuous_poles,
                                                 double period_s, ObserverDesign& out) noexcept;

class LuenbergerObserver {
 public:
  explicit LuenbergerObserver(const ObserverDesign& design,
                              const model::StateVector& initial = model::StateVector::Zero()) noexcept;

  void reset(const model::StateVector& x) noexcept;

  /// One cycle: predict with the plane angle applied over the last period, then correct with this
  /// cycle's measurements y = [q, theta, z] (entries of unmeasured channels are ignored). A
  /// non-finite measured entry skips the correction (prediction only) for this cycle.
  const model::StateVector& update(const model::StateVector& y, double previous_delta) noexcept;

  [[nodiscard]] const model::StateVector& estimate() const noexcept { return x_hat_; }
  [[nodiscard]] const ObserverDesign& design() const noexcept { return design_; }

 private:
  ObserverDesign design_;
  model::StateVector x_hat_;
  bool first_{true};
};

}  // namespace divepilot::control
