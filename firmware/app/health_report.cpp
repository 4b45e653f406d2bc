#include "app/health_report.hpp"

#include "divepilot/hal/can/message_set.hpp"

namespace divepilot::app {

void HealthLatch::update(const autopilot::Outputs& out) noexcept {
  hal::AutopilotHealth& h = health_;
  h.faults = out.faults;
  h.degraded = out.degraded;
  h.mission_leg = out.mission_leg;
  if (out.mode != out.previous_mode) {
    h.cause = static_cast<std::uint8_t>(out.cause);
    h.cause_fault = out.cause == autopilot::TransitionCause::fault && out.cause_fault < safety::FaultId::count
                        ? static_cast<std::uint8_t>(out.cause_fault)
                        : hal::can::kNoCauseFault;
    h.previous_mode = static_cast<hal::AutopilotMode>(static_cast<std::uint8_t>(out.previous_mode));
    if (out.cause == autopilot::TransitionCause::request) {
      h.rejected = static_cast<std::uint8_t>(autopilot::RejectReason::none);
      h.rejected_request = hal::ModeRequestCode::kNone;
    }
  }
  if (out.rejected != autopilot::RejectReason::none) {
    h.rejected = static_cast<std::uint8_t>(out.rejected);
    h.rejected_request = static_cast<hal::ModeRequestCode>(static_cast<std::uint8_t>(out.rejected_request));
  }
}

}  // namespace divepilot::app
