#pragma once
// firmware.csv: the column contract of tools/lib/divepilot_tools/run_directory.py. Header and rows
// come from ONE column table (csv_log.cpp), so they cannot drift apart. Runs in the logging thread
// (formatting, fault names, stdio), never in the cycle.

#include <cstdio>
#include <string>

#include "app/cycle_record.hpp"

namespace divepilot::app {

/// The header line (no newline): time_s,cycle,mode,faults,depth_m,pitch_rad,pitch_rate_rad_s,...
[[nodiscard]] std::string csv_header();

/// One row with its newline. mode is autopilot::to_string(mode); faults are kFaultNames joined by
/// '|', empty when none (unknown bits print as "bit<N>"). Matches LogWriter::FormatRow.
void write_csv_row(std::FILE* out, const CycleRecord& r);

}  // namespace divepilot::app
