#pragma once
// Which state the dive-plane laws fly on: the measured [q, theta, z] or the observer's estimate.
// Observed is both a configured mode (Cristi1990, sec. V: depth-only feedback) and the degraded mode
// when the pitch sensors are lost: the SMC then keeps flying on the depth-only observer.

#include "model/dive_plane_model.hpp"

namespace divepilot::control {

enum class StateSource { measured, observed };

/// The state for this cycle. `attitude_valid` is false when the gyro/attitude data are stale or
/// invalid: then the observed state is used whatever the configuration says.
[[nodiscard]] inline const model::StateVector& select_state(StateSource configured, bool attitude_valid,
                                                            const model::StateVector& measured,
                                                            const model::StateVector& observed) noexcept {
  if (configured == StateSource::measured && attitude_valid && measured.allFinite()) return measured;
  return observed;
}

}  // namespace divepilot::control
