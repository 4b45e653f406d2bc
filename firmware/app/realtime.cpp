#include "app/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace divepilot::app {

RealtimeResult enter_realtime(int priority) noexcept {
  RealtimeResult r;
  std::string missing;
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    r.memory_locked = true;
  } else {
    missing += std::string("mlockall: ") + std::strerror(errno);
  }
  sched_param param{};
  param.sched_priority = priority;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (rc == 0) {
    r.fifo_scheduling = true;
  } else {
    if (!missing.empty()) missing += "; ";
    missing += "SCHED_FIFO " + std::to_string(priority) + ": " + std::strerror(rc);
  }
  if (!missing.empty()) {
    r.warning = "real-time not granted (" + missing +
                "); the cycle runs with normal scheduling and overruns are more likely";
  }
  return r;
}

}  // namespace divepilot::app
