#pragma once
// truth.csv of a SIL run directory (tools/lib/divepilot_tools/run_directory.py): the simulator's
// truth, one row per control step, read by tools/metrics and tools/plot. The contract's columns
// come first (time_s, depth_m, pitch_rad, plane_rad, rpm); the rest is for plots and debugging.
// Undefined values (no seabed) are written as "nan", which the tools read as numbers.

#include <cstdio>

#include "physics/simulation.hpp"

namespace divepilot::sil {

// The header line with its newline.
void write_truth_header(std::FILE* out);

// One row for the simulation's current state. `commands` are the ones in force over the step
// that ended at this row (for row 0: the initial actuator state). No allocation.
void write_truth_row(std::FILE* out, const Simulation& sim, const Commands& commands);

}  // namespace divepilot::sil
