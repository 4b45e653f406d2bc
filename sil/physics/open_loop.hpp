#pragma once
// Open-loop flight: fixed plane and rpm commands for the scenario's duration, writing one CSV
// row per control step with the truth and every sensor output (validation, vehicle-file tuning).

#include <iosfwd>

#include "physics/simulation.hpp"

namespace divepilot::sil {

void write_csv_header(std::ostream& out);
void write_csv_row(std::ostream& out, const Simulation& sim);

// Runs for duration_s from the simulation's current time (header and the starting row first);
// returns the number of data rows written.
long run_open_loop(Simulation& sim, const Commands& commands, double duration_s, std::ostream& out);

}  // namespace divepilot::sil
