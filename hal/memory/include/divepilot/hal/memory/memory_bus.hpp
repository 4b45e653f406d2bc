#pragma once

#include <array>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <span>

#include "divepilot/hal/can_frame.hpp"
#include "divepilot/hal/can_port.hpp"
#include "divepilot/hal/clock.hpp"

namespace divepilot::hal::memory {

class MemoryCanPort;

// An in-process CAN bus: every frame sent by one port is delivered to every OTHER attached port
// whose filters accept it (like CAN with loopback to other sockets, without own-message echo), in
// send order. Fixed capacities, no allocation after construction. Thread-safe so the simulator
// may run in its own thread; the lock is the bus's own, never one the logging thread takes.
//
// Fault injection for tests and SIL fault scenarios: error frames, link down, full transmit queue.
class MemoryBus {
 public:
  static constexpr std::size_t kMaxPorts = 8;

  MemoryBus() = default;
  MemoryBus(const MemoryBus&) = delete;
  MemoryBus& operator=(const MemoryBus&) = delete;

  // Link down: sends fail with kLinkDown and receivers report kLinkDown, like `ip link set down`.
  void set_link_up(bool up) noexcept;
  [[nodiscard]] bool link_up() const noexcept;

 private:
  friend class MemoryCanPort;
  bool attach(MemoryCanPort* port) noexcept;
  void detach(MemoryCanPort* port) noexcept;
  SendStatus deliver(const MemoryCanPort* sender, const CanFrame& frame) noexcept;

  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::array<MemoryCanPort*, kMaxPorts> ports_{};
  bool link_up_{true};
};

}  // namespace divepilot::hal::memory
