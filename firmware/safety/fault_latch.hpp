#pragma once
// One named fault's state: raised after `raise_after` consecutive bad cycles, cleared after
// `clear_after` consecutive good ones (hysteresis, so a noisy signal near a limit does not make
// the mode manager flap), with the counters a post-dive report needs.

#include <cstdint>
#include <limits>

namespace divepilot::safety {

class FaultLatch {
 public:
  /// Both counts at least 1 (smaller values are taken as 1).
  FaultLatch(std::uint16_t raise_after, std::uint16_t clear_after) noexcept;
  /// Raise on the first bad cycle, clear on the first good one (a bank reconfigures it).
  FaultLatch() noexcept : FaultLatch(1, 1) {}

  enum class Change : std::uint8_t { none, raised, cleared };

  /// Evaluate one cycle; `bad` is this cycle's verdict of the monitor.
  Change update(bool bad, double time_s) noexcept;

  [[nodiscard]] bool active() const noexcept { return active_; }
  [[nodiscard]] std::uint32_t times_raised() const noexcept { return raised_; }
  [[nodiscard]] std::uint32_t bad_cycles() const noexcept { return bad_cycles_; }
  /// Time the fault was first raised; NaN if never.
  [[nodiscard]] double first_raised_s() const noexcept { return first_raised_s_; }
  [[nodiscard]] double last_change_s() const noexcept { return last_change_s_; }

 private:
  std::uint16_t raise_after_;
  std::uint16_t clear_after_;
  std::uint16_t run_{0};  // consecutive cycles disagreeing with the present state
  bool active_{false};
  std::uint32_t raised_{0};
  std::uint32_t bad_cycles_{0};
  double first_raised_s_{std::numeric_limits<double>::quiet_NaN()};
  double last_change_s_{std::numeric_limits<double>::quiet_NaN()};
};

}  // namespace divepilot::safety
