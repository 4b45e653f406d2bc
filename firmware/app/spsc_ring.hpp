#pragma once
// Fixed-capacity single-producer/single-consumer ring between the control cycle (producer) and
// the logging thread (consumer). Wait-free on both sides: the cycle never blocks on the logger and
// never allocates; when the logger falls behind, push() fails and the caller counts the drop.
//
// Memory order (the classic Lamport ring with C++11 atomics, e.g. Boost.Lockfree spsc_queue):
// the producer writes the slot, then publishes head with release; the consumer reads head with
// acquire, copies the slot, then frees it by publishing tail with release.

#include <array>
#include <atomic>
#include <cstddef>
#include <type_traits>

namespace divepilot::app {

template <typename T, std::size_t Capacity>
class SpscRing {
  static_assert(std::is_trivially_copyable_v<T>, "records are copied by value between threads");
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "Capacity must be a power of two");

 public:
  /// Producer side. False when the ring is full (the record is not stored).
  bool push(const T& item) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == Capacity) return false;
    slots_[head & (Capacity - 1)] = item;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  /// Consumer side. False when the ring is empty.
  bool pop(T& out) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (head_.load(std::memory_order_acquire) == tail) return false;
    out = slots_[tail & (Capacity - 1)];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  [[nodiscard]] std::size_t size() const noexcept {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }
  [[nodiscard]] static constexpr std::size_t capacity() noexcept { return Capacity; }

 private:
  // Separate cache lines: producer and consumer each write only their own index.
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
  alignas(64) std::array<T, Capacity> slots_{};
};

}  // namespace divepilot::app
