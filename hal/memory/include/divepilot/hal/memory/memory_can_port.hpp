#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "divepilot/hal/can/error_frame.hpp"
#include "divepilot/hal/can_frame.hpp"
#include "divepilot/hal/can_port.hpp"
#include "divepilot/hal/clock.hpp"
#include "divepilot/hal/memory/memory_bus.hpp"

namespace divepilot::hal::memory {

// One node on a MemoryBus. Frames are stamped with the receiving port's clock at delivery, so in
// lockstep every stamp is simulated time and a run is reproducible bit for bit.
class MemoryCanPort final : public CanPort {
 public:
  static constexpr std::size_t kRxCapacity = 64;  // frames; more than a cycle's worth
  // As many as SocketCanPort takes, so a filter list that opens one opens the other.
  static constexpr std::size_t kMaxFilters = 32;

  // No filters: receives nothing (the SocketCAN meaning of an empty filter list). Attaching fails
  // when the bus is full or when there are more than kMaxFilters filters (a silently shortened
  // list would lose frames); attached() says whether it worked.
  MemoryCanPort(MemoryBus& bus, const Clock& clock, std::span<const CanFilter> filters) noexcept;
  ~MemoryCanPort() override;

  [[nodiscard]] bool attached() const noexcept { return attached_; }

  SendStatus send(const CanFrame& frame) noexcept override;
  ReceiveStatus receive(CanFrame& out, Nanoseconds deadline) noexcept override;
  BusState state() noexcept override;
  [[nodiscard]] CanStatistics statistics() const noexcept override;

  // ---- fault injection ----
  // An error frame as the controller would report it (SocketCAN encoding: id with CAN_ERR_FLAG).
  void inject_error_frame(std::uint32_t error_class, const std::array<std::uint8_t, 8>& data) noexcept;
  // The next `count` sends find the transmit queue full (ENOBUFS on a real controller).
  void fail_next_sends(std::uint32_t count) noexcept;

 private:
  friend class MemoryBus;
  // Called by the bus with its lock held.
  void push_locked(const CanFrame& frame) noexcept;

  MemoryBus& bus_;
  const Clock& clock_;
  std::array<CanFilter, kMaxFilters> filters_{};
  std::size_t filter_count_{0};
  std::array<CanFrame, kRxCapacity> ring_{};
  std::size_t head_{0};
  std::size_t size_{0};
  std::uint32_t failing_sends_{0};
  bool attached_{false};
  // Guarded by the bus mutex: the sender's thread updates the receiver's counters.
  can::ErrorFrameTracker errors_{};
  CanStatistics stats_{};
};

}  // namespace divepilot::hal::memory
