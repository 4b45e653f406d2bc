#pragma once

#include <cstdint>
#include <optional>

#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/can/signal_codec.hpp"
#include "divepilot/hal/can_frame.hpp"

namespace divepilot::hal::drivers {

// SYNC with the CiA 301 counter: 1, 2, ..., 240, 1, ... One per cycle, sent first.
class SyncProducer {
 public:
  static constexpr std::uint8_t kFirst = 1;
  static constexpr std::uint8_t kLast = 240;

  [[nodiscard]] CanFrame next() noexcept {
    CanFrame f{};
    f.id = can::kSync.cob_id();
    f.dlc = can::kSync.dlc;
    f.data[0] = counter_;
    last_ = counter_;
    counter_ = counter_ >= kLast ? kFirst : static_cast<std::uint8_t>(counter_ + 1U);
    return f;
  }
  /// The counter of the last SYNC produced (0 before the first).
  [[nodiscard]] std::uint8_t last() const noexcept { return last_; }

 private:
  std::uint8_t counter_{kFirst};
  std::uint8_t last_{0};
};

// Device side: the counter of a SYNC frame, or nothing if the frame is not a well-formed SYNC.
[[nodiscard]] constexpr std::optional<std::uint8_t> sync_counter(const CanFrame& f) noexcept {
  if (f.id != can::kSync.cob_id() || f.dlc != can::kSync.dlc) return std::nullopt;
  if (f.data[0] < SyncProducer::kFirst || f.data[0] > SyncProducer::kLast) return std::nullopt;
  return f.data[0];
}

enum class NmtState : std::uint8_t { kBootUp = 0, kStopped = 4, kOperational = 5, kPreOperational = 127 };

[[nodiscard]] constexpr CanFrame heartbeat_frame(can::Node node, NmtState state) noexcept {
  CanFrame f{};
  f.id = static_cast<std::uint32_t>(can::FunctionCode::kHeartbeat) + can::node_id(node);
  f.dlc = 1;
  f.data[0] = static_cast<std::uint8_t>(state);
  return f;
}

}  // namespace divepilot::hal::drivers
