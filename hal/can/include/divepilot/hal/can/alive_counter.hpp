#pragma once

#include <cstdint>

namespace divepilot::hal::can {

enum class AliveVerdict { kAccepted, kFirst, kRepeated, kSkipped };

struct AliveCounterStatistics {
  std::uint32_t accepted{0};
  std::uint32_t repeated{0};  // same counter again: a stuck sender or a replayed frame
  std::uint32_t skipped{0};   // jumped by more than max_delta: frames lost or a sender restart
  std::uint32_t bad_crc{0};   // counted here so one object holds all integrity rejections
};

// Receiver side of a 4-bit alive counter (E2E profile-1 style). A repeat is rejected and does not
// move the reference (the real next frame still passes). A skip is rejected but re-synchronises on
// the new value, so one lost frame costs one rejected frame rather than locking the stream out.
class AliveCounterChecker {
 public:
  static constexpr std::uint8_t kModulo = 16;

  explicit constexpr AliveCounterChecker(std::uint8_t max_delta = 1) noexcept : max_delta_{max_delta} {}

  constexpr AliveVerdict check(std::uint8_t counter) noexcept {
    counter = static_cast<std::uint8_t>(counter % kModulo);
    if (!synchronised_) {
      synchronised_ = true;
      last_ = counter;
      ++stats_.accepted;
      return AliveVerdict::kFirst;
    }
    const auto delta = static_cast<std::uint8_t>((counter + kModulo - last_) % kModulo);
    if (delta == 0U) {
      ++stats_.repeated;
      return AliveVerdict::kRepeated;
    }
    last_ = counter;
    if (delta > max_delta_) {
      ++stats_.skipped;
      return AliveVerdict::kSkipped;
    }
    ++stats_.accepted;
    return AliveVerdict::kAccepted;
  }

  constexpr void count_bad_crc() noexcept { ++stats_.bad_crc; }
  // After a timeout the next frame starts a new sequence instead of counting as a skip.
  constexpr void resynchronise() noexcept { synchronised_ = false; }
  [[nodiscard]] constexpr const AliveCounterStatistics& statistics() const noexcept { return stats_; }

 private:
  std::uint8_t max_delta_;
  std::uint8_t last_{0};
  bool synchronised_{false};
  AliveCounterStatistics stats_{};
};

[[nodiscard]] constexpr bool is_accepted(AliveVerdict v) noexcept {
  return v == AliveVerdict::kAccepted || v == AliveVerdict::kFirst;
}

// Sender side: 0, 1, ..., 15, 0, ...
class AliveCounterGenerator {
 public:
  constexpr std::uint8_t next() noexcept {
    const std::uint8_t c = value_;
    value_ = static_cast<std::uint8_t>((value_ + 1U) % AliveCounterChecker::kModulo);
    return c;
  }

 private:
  std::uint8_t value_{0};
};

}  // namespace divepilot::hal::can
