#pragma once
// Real-time set-up of the flight process: lock memory and run the cycle thread under SCHED_FIFO
// when permitted. A SIL run on a laptop is usually not permitted; that is reported once, not fatal.

#include <string>

namespace divepilot::app {

struct RealtimeResult {
  bool memory_locked = false;
  bool fifo_scheduling = false;
  std::string warning;  // one line when something was not granted, empty otherwise
};

/// mlockall(MCL_CURRENT | MCL_FUTURE) and SCHED_FIFO at `priority` (1..99) for the calling thread.
RealtimeResult enter_realtime(int priority) noexcept;

}  // namespace divepilot::app
