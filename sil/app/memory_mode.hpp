#pragma once
// divepilot-sim --bus memory: ONE process runs the simulator and the autopilot's FlightCycle (the
// divepilot_flight library, the same cycle code the divepilot binary runs) on hal's MemoryBus with
// a LockstepClock, in one thread: begin() sends SYNC, the emulators answer, finish() steps the
// autopilot and sends its commands, the emulators apply them and integrate. For fast batch runs;
// it is not the flight binary over a CAN socket, and it says so. Writes DIR/firmware.csv with the
// same formatter as divepilot, so a lockstep run over vcan and this one can be compared byte for byte.

#include "sim_options.hpp"

namespace divepilot::sil::app {

// Compiled only when the divepilot_flight library exists; otherwise an explanatory failure.
[[nodiscard]] bool memory_mode_available() noexcept;
int run_memory_mode(const SimOptions& o);

}  // namespace divepilot::sil::app
