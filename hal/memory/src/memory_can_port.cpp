#include "divepilot/hal/memory/memory_can_port.hpp"

#include <mutex>

namespace divepilot::hal::memory {

MemoryCanPort::MemoryCanPort(MemoryBus& bus, const Clock& clock, std::span<const CanFilter> filters) noexcept
    : bus_{bus}, clock_{clock} {
  if (filters.size() > filters_.size()) return;  // refused: attached() stays false
  for (const CanFilter& f : filters) filters_[filter_count_++] = f;
  attached_ = bus_.attach(this);
}

MemoryCanPort::~MemoryCanPort() {
  if (attached_) bus_.detach(this);
}

void MemoryCanPort::push_locked(const CanFrame& frame) noexcept {
  bool accepted = false;
  for (std::size_t i = 0; i < filter_count_ && !accepted; ++i) accepted = filters_[i].accepts(frame.id);
  if (!accepted) return;
  if (size_ == ring_.size()) {
    ++stats_.rx_overflow;  // the newest frame is lost, as in a full socket receive queue
    return;
  }
  CanFrame& slot = ring_[(head_ + size_) % ring_.size()];
  slot = frame;
  slot.stamp = clock_.now();
  ++size_;
}

SendStatus MemoryCanPort::send(const CanFrame& frame) noexcept {
  if (!is_valid_classic_frame(frame)) return SendStatus::kInvalidFrame;
  if (!attached_) return SendStatus::kError;
  {
    const std::lock_guard lock{bus_.mutex_};
    if (failing_sends_ > 0U) {
      --failing_sends_;
      ++stats_.tx_dropped;
      return SendStatus::kQueueFull;
    }
  }
  const SendStatus s = bus_.deliver(this, frame);
  const std::lock_guard lock{bus_.mutex_};
  if (s == SendStatus::kSent) {
    ++stats_.tx_frames;
  } else {
    ++stats_.tx_failed;
  }
  return s;
}

ReceiveStatus MemoryCanPort::receive(CanFrame& out, Nanoseconds deadline) noexcept {
  std::unique_lock lock{bus_.mutex_};
  for (;;) {
    if (size_ > 0U) {
      out = ring_[head_];
      head_ = (head_ + 1U) % ring_.size();
      --size_;
      ++stats_.rx_frames;
      return ReceiveStatus::kFrame;
    }
    if (!bus_.link_up_) return ReceiveStatus::kLinkDown;
    const Nanoseconds remaining = deadline - clock_.now();
    if (remaining <= Nanoseconds{0}) return ReceiveStatus::kTimeout;
    // A lockstep clock does not move while we wait, so one wall-clock wait of `remaining` is the
    // bound: after it times out we return rather than recompute a remaining time that never shrinks.
    if (bus_.arrived_.wait_for(lock, remaining) == std::cv_status::timeout && size_ == 0U) {
      return bus_.link_up_ ? ReceiveStatus::kTimeout : ReceiveStatus::kLinkDown;
    }
  }
}

BusState MemoryCanPort::state() noexcept {
  const std::lock_guard lock{bus_.mutex_};
  return bus_.link_up_ ? errors_.state() : BusState::kLinkDown;
}

CanStatistics MemoryCanPort::statistics() const noexcept {
  const std::lock_guard lock{bus_.mutex_};
  return stats_;
}

void MemoryCanPort::inject_error_frame(std::uint32_t error_class, const std::array<std::uint8_t, 8>& data) noexcept {
  const std::lock_guard lock{bus_.mutex_};
  errors_.apply(can::error_frame::kFlag | error_class, data, stats_);
}

void MemoryCanPort::fail_next_sends(std::uint32_t count) noexcept {
  const std::lock_guard lock{bus_.mutex_};
  failing_sends_ = count;
}

}  // namespace divepilot::hal::memory
