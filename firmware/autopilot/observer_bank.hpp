#pragma once
// The configured Luenberger observer and, when it measures the attitude (q and/or theta) besides
// the depth, a depth-only twin designed at init for the same poles. While the attitude is invalid
// the twin runs: the configured observer would otherwise skip its whole correction (a NaN in any
// measured channel stops it, control/observer) and drift open loop, while depth alone keeps the
// state observable (Cristi1990, sec. V: the observer from depth alone is the design case).
//
// Hand-over is exact: the incoming observer starts from the outgoing one's prediction for this
// cycle (Ad x_hat + bd u), then corrects with this cycle's measurement, so the estimate is the
// same sequence one observer with a switched gain would produce.

#include <optional>

#include "control/observer/luenberger_observer.hpp"
#include "core/design_status.hpp"
#include "core/poles.hpp"
#include "model/dive_plane_model.hpp"

namespace divepilot::autopilot {

class ObserverBank {
 public:
  [[nodiscard]] core::DesignStatus init(const model::DivePlaneModel& model, const control::MeasuredChannels& measured,
                                        const core::Poles<3>& poles, double period_s) noexcept;

  /// y = [q, theta, z] with NaN for channels invalid this cycle; `attitude_valid` selects the
  /// configured observer (true) or the depth-only twin (false, when there is one).
  const model::StateVector& update(const model::StateVector& y, double previous_delta, bool attitude_valid) noexcept;

  [[nodiscard]] const model::StateVector& estimate() const noexcept { return active().estimate(); }
  /// True while the depth-only twin is the one running.
  [[nodiscard]] bool on_depth_only() const noexcept { return on_twin_; }
  [[nodiscard]] bool has_depth_only_twin() const noexcept { return twin_.has_value(); }

 private:
  [[nodiscard]] const control::LuenbergerObserver& active() const noexcept { return on_twin_ ? *twin_ : *configured_; }

  std::optional<control::LuenbergerObserver> configured_;
  std::optional<control::LuenbergerObserver> twin_;
  bool on_twin_{false};
  bool started_{false};
};

}  // namespace divepilot::autopilot
