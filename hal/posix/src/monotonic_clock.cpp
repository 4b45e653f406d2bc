#include "divepilot/hal/posix/monotonic_clock.hpp"

#include <cerrno>
#include <cstdint>
#include <ctime>

namespace divepilot::hal::posix {

namespace {
constexpr std::int64_t kNsPerSecond = 1'000'000'000;
}

Nanoseconds MonotonicClock::now() const noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return Nanoseconds{static_cast<std::int64_t>(ts.tv_sec) * kNsPerSecond + ts.tv_nsec};
}

void MonotonicClock::sleep_until(Nanoseconds deadline) noexcept {
  const std::int64_t ns = deadline.count();
  if (ns <= 0) return;
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / kNsPerSecond);
  ts.tv_nsec = static_cast<long>(ns % kNsPerSecond);
  // Restart after a signal: the deadline is absolute, so retrying loses nothing.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace divepilot::hal::posix
