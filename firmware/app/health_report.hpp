#pragma once
// AUTOPILOT_HEALTH from the core's outputs. Transitions and rejections last one cycle in Outputs;
// on the bus they are held (the cause of the LAST mode change, the LAST refusal) so a listener
// at any rate, or one that lost a frame, still reads why the vehicle is in its mode. A rejection
// is held until a request is accepted (a change with cause request), so it never outlives the
// operator's next successful command.

#include "cycle/autopilot_io.hpp"
#include "divepilot/hal/device_data.hpp"

namespace divepilot::app {

class HealthLatch {
 public:
  /// Once per cycle, with that cycle's outputs.
  void update(const autopilot::Outputs& out) noexcept;
  /// The frame for the cycle last updated (faults, degraded and leg are this cycle's).
  [[nodiscard]] hal::AutopilotHealth report() const noexcept { return health_; }

 private:
  hal::AutopilotHealth health_{};
};

}  // namespace divepilot::app
