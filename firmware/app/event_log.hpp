#pragma once
// The human-readable lines of a flight (every fault has a name, a counter and a log line), one
// per event, formatted by the LOGGING THREAD from the cycle's record; the cycle
// itself never formats or writes anything:
//   divepilot: t=12.34 s fault raised: depth_stale (count 1)
//   divepilot: t=12.34 s mode DEPTH -> ABORT (fault depth_stale)
//   divepilot: t=15.00 s fault cleared: depth_stale (count 1)
//   divepilot: t=3.00 s request depth rejected: not_armed (mode IDLE)
// "count" is how often the fault was raised so far (the number in its EMCY). Raised faults come
// first, so a fault and the transition it caused read in that order.

#include <cstdio>

#include "app/cycle_record.hpp"

namespace divepilot::app {

/// Writes this record's event lines (none on most cycles). Same signature as write_csv_row so it
/// plugs into LogWriter as its event formatter.
void write_event_lines(std::FILE* out, const CycleRecord& r);

}  // namespace divepilot::app
