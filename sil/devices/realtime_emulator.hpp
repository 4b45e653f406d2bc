#pragma once
// Real time: the simulation integrates on the wall clock, one control period per period of wall
// time, with whatever commands arrived last; the autopilot's SYNC only triggers the sensor frames
// (of the state at that moment). The mission frames and heartbeats follow the simulated steps.
// Command accounting is per SYNC: a SYNC whose cycle brought no command counts as missing.

#include <cstdint>
#include <optional>

#include "devices/bus_devices.hpp"
#include "divepilot/hal/can_port.hpp"
#include "divepilot/hal/clock.hpp"
#include "physics/simulation.hpp"

namespace divepilot::sil::devices {

enum class PeriodResult : std::uint8_t { kOk, kAutopilotStopped, kLinkDown, kPortError };

class RealtimeEmulator {
 public:
  RealtimeEmulator(Simulation& sim, BusDevices& devices, hal::CanPort& port, const hal::Clock& wall_clock) noexcept;

  // Before the first period: waits (up to `deadline` on the port's clock) for the autopilot's
  // first SYNC and answers it, so the simulated time starts when the autopilot does. False if
  // none came.
  [[nodiscard]] bool wait_for_first_sync(hal::Nanoseconds deadline) noexcept;

  // Sends the periodic frames of the current step, serves the bus until `until` (on the port's
  // clock), then integrates one control period with the latest commands.
  [[nodiscard]] PeriodResult run_period(hal::Nanoseconds until) noexcept;

  [[nodiscard]] std::int64_t step() const noexcept { return step_; }
  [[nodiscard]] const Commands& applied() const noexcept { return applied_; }
  // Wall time of the last SYNC, if any came.
  [[nodiscard]] std::optional<hal::Nanoseconds> last_sync_time() const noexcept { return last_sync_; }

 private:
  Simulation& sim_;
  BusDevices& devices_;
  hal::CanPort& port_;
  const hal::Clock& clock_;
  std::int64_t step_{0};
  bool cycle_open_{false};
  std::optional<hal::Nanoseconds> last_sync_{};
  Commands applied_{};
};

}  // namespace divepilot::sil::devices
