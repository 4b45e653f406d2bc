#include "autopilot/observer_bank.hpp"

#include <cmath>

namespace divepilot::autopilot {

core::DesignStatus ObserverBank::init(const model::DivePlaneModel& model, const control::MeasuredChannels& measured,
                                      const core::Poles<3>& poles, double period_s) noexcept {
  control::ObserverDesign od;
  if (auto st = control::design_observer(model, measured, poles, period_s, od); !st.ok()) return st;
  configured_.emplace(od);
  twin_.reset();
  if (measured.depth && (measured.pitch_rate || measured.pitch)) {
    control::MeasuredChannels depth_only = measured;
    depth_only.pitch_rate = false;
    depth_only.pitch = false;
    control::ObserverDesign td;
    if (auto st = control::design_observer(model, depth_only, poles, period_s, td); !st.ok()) return st;
    twin_.emplace(td);
  }
  on_twin_ = false;
  started_ = false;
  return core::DesignStatus::success();
}

const model::StateVector& ObserverBank::update(const model::StateVector& y, double previous_delta,
                                               bool attitude_valid) noexcept {
  const bool want_twin = twin_.has_value() && !attitude_valid;
  if (want_twin != on_twin_) {
    const control::LuenbergerObserver& from = active();
    control::LuenbergerObserver& to = want_twin ? *twin_ : *configured_;
    const control::ObserverDesign& d = from.design();
    // reset() makes the next update skip its prediction, so hand over the prediction itself.
    const double u = std::isfinite(previous_delta) ? previous_delta : 0.0;
    to.reset(started_ ? model::StateVector(d.ad * from.estimate() + d.bd * u) : from.estimate());
    on_twin_ = want_twin;
  }
  started_ = true;
  control::LuenbergerObserver& o = on_twin_ ? *twin_ : *configured_;
  return o.update(y, previous_delta);
}

}  // namespace divepilot::autopilot
