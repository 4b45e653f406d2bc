#include "divepilot/hal/memory/memory_bus.hpp"

#include "divepilot/hal/memory/memory_can_port.hpp"

namespace divepilot::hal::memory {

void MemoryBus::set_link_up(bool up) noexcept {
  {
    const std::lock_guard lock{mutex_};
    link_up_ = up;
  }
  arrived_.notify_all();  // waiting receivers report the change at once
}

bool MemoryBus::link_up() const noexcept {
  const std::lock_guard lock{mutex_};
  return link_up_;
}

bool MemoryBus::attach(MemoryCanPort* port) noexcept {
  const std::lock_guard lock{mutex_};
  for (auto& slot : ports_) {
    if (slot == nullptr) {
      slot = port;
      return true;
    }
  }
  return false;
}

void MemoryBus::detach(MemoryCanPort* port) noexcept {
  const std::lock_guard lock{mutex_};
  for (auto& slot : ports_) {
    if (slot == port) slot = nullptr;
  }
}

SendStatus MemoryBus::deliver(const MemoryCanPort* sender, const CanFrame& frame) noexcept {
  {
    const std::lock_guard lock{mutex_};
    if (!link_up_) return SendStatus::kLinkDown;
    for (MemoryCanPort* p : ports_) {
      if (p != nullptr && p != sender) p->push_locked(frame);
    }
  }
  arrived_.notify_all();
  return SendStatus::kSent;
}

}  // namespace divepilot::hal::memory
