#include "start_wait.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>

namespace divepilot::sil::app {
namespace {

volatile std::sig_atomic_t g_start = 0;

extern "C" void on_start_signal(int) { g_start = 1; }

// Receives return early on SIGUSR1 (EINTR is retried up to the deadline, so this bounds how late
// the start clock begins; it is not a guess at anybody's start-up time).
constexpr hal::Nanoseconds kSignalSlice = std::chrono::milliseconds(50);

}  // namespace

void install_start_signal_handler() noexcept {
  struct sigaction sa {};
  sa.sa_handler = on_start_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGUSR1, &sa, nullptr);
}

StartWait::StartWait(const hal::Clock& wall, double start_wait_s, bool on_signal) noexcept
    : wall_(wall), wait_(hal::from_seconds(start_wait_s)), on_signal_(on_signal) {}

bool StartWait::running() const noexcept { return !on_signal_ || g_start != 0; }

hal::Nanoseconds StartWait::next_slice() noexcept {
  if (!running()) return kSignalSlice;
  if (!started_) {
    started_ = true;
    deadline_ = wall_.now() + wait_;
  }
  return std::max(hal::Nanoseconds{0}, deadline_ - wall_.now());
}

bool StartWait::expired() const noexcept { return started_ && wall_.now() >= deadline_; }

}  // namespace divepilot::sil::app
