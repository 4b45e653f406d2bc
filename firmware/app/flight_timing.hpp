#pragma once
// When the cycle runs and how long it may wait: the only timing knobs of FlightCycle.

#include <chrono>

#include "divepilot/hal/time.hpp"

namespace divepilot::app {

struct FlightTiming {
  hal::Nanoseconds period{std::chrono::milliseconds{20}};  // 50 Hz, the default cycle rate
  // Real time: the sensor frames of a cycle are collected until slot start + collect_window.
  hal::Nanoseconds collect_window{std::chrono::milliseconds{10}};
  // A cycle that wakes later than this after its slot start counts as an overrun.
  hal::Nanoseconds overrun_tolerance{std::chrono::milliseconds{2}};
  // Lockstep: the clock does not move while the cycle waits, so a "deadline inside the period"
  // means nothing; each receive instead waits at most this much WALL time (now + wait on a clock
  // that stands still) for the simulator to answer.
  bool lockstep{false};
  hal::Nanoseconds lockstep_wait{std::chrono::seconds{2}};
};

}  // namespace divepilot::app
