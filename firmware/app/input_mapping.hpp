#pragma once
// Drivers -> autopilot::Inputs: the latest accepted value of every device, with its receive time
// in seconds on the flight clock (stamp_s = -1 while nothing was ever accepted), the heartbeat
// and EMCY of every watched node, each driver's rejected-frame count, and the bus health of this
// cycle. Pure copying: no judgement of staleness or of counts, which is the core's.

#include <cstdint>

#include "cycle/autopilot_io.hpp"
#include "divepilot/hal/can_port.hpp"
#include "divepilot/hal/drivers/autopilot_devices.hpp"
#include "divepilot/hal/time.hpp"

namespace divepilot::app {

/// Seconds of `t` after `epoch` (the first slot start), so every log starts at t = 0.
[[nodiscard]] double flight_seconds(hal::Nanoseconds t, hal::Nanoseconds epoch) noexcept;

struct CycleContext {
  std::uint32_t cycle{0};
  hal::Nanoseconds slot_start{0};
  hal::Nanoseconds epoch{0};
  hal::BusState bus{hal::BusState::kErrorActive};
  std::uint32_t missing_mask{0};  // AutopilotDevices::missing_this_cycle()
  std::uint32_t overruns{0};      // FlightStatistics::overruns before this cycle (saturating)
};

/// Link down counts as bus-off for the core: either way no frame gets through.
[[nodiscard]] autopilot::Inputs map_inputs(const hal::drivers::AutopilotDevices& dev,
                                           const CycleContext& ctx) noexcept;

}  // namespace divepilot::app
