#pragma once
// How long divepilot-sim waits for the autopilot's first SYNC. By default --start-wait counts from
// the moment the simulator is ready. Under a harness (--start-signal) it counts from SIGUSR1,
// which the harness sends once every process on the bus has reported ready: a slow start of the
// flight binary on a loaded machine is the harness's readiness timeout to judge, not ours.

#include "divepilot/hal/clock.hpp"

namespace divepilot::sil::app {

/// Installs the SIGUSR1 handler (once, before the simulator reports ready).
void install_start_signal_handler() noexcept;

class StartWait {
 public:
  StartWait(const hal::Clock& wall, double start_wait_s, bool on_signal) noexcept;
  /// How long the next receive may wait: the rest of the start wait once it runs, else a short
  /// slice after which the signal is looked at again.
  [[nodiscard]] hal::Nanoseconds next_slice() noexcept;
  /// The start wait ran and is over.
  [[nodiscard]] bool expired() const noexcept;

 private:
  [[nodiscard]] bool running() const noexcept;

  const hal::Clock& wall_;
  hal::Nanoseconds wait_;
  bool on_signal_;
  bool started_{false};
  hal::Nanoseconds deadline_{0};
};

}  // namespace divepilot::sil::app
