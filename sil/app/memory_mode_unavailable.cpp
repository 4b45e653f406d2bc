// Built instead of memory_mode.cpp when the divepilot_flight library (firmware/app) is absent.
#include <cstdio>

#include "memory_mode.hpp"

namespace divepilot::sil::app {

bool memory_mode_available() noexcept { return false; }

int run_memory_mode(const SimOptions&) {
  std::fprintf(stderr, "divepilot-sim: --bus memory needs the divepilot_flight library (firmware/app), "
                       "which this build does not have\n");
  return kExitBadInput;
}

}  // namespace divepilot::sil::app
