#pragma once
// divepilot-sim on a SocketCAN interface (vcan0 by default): the simulated vehicle and every
// device node, facing the real `divepilot` binary in another process. Lockstep (default): each
// SYNC is answered with the sensor frames for t_k, the commands are awaited, then the simulation
// integrates to t_k+1. Real time: the simulation integrates on the wall clock.

#include "sim_options.hpp"

namespace divepilot::sil::app {

// Returns the exit status (sim_options.hpp).
int run_can_mode(const SimOptions& o);

}  // namespace divepilot::sil::app
