#pragma once

#include <string>

namespace divepilot::hal::can {

// Host-side exports of kMessageSet (start-up/tool code: these allocate; never call them on the cycle).

// The message set as a Vector DBC file (candump | cantools decode, SavvyCAN, ...). Deterministic:
// the same table always gives the same bytes, so tools/can/divepilot.dbc can be checked equal.
[[nodiscard]] std::string dbc_text(double cycle_hz = 50.0);

// Per-frame and total worst-case bus load, one line per periodic frame, for a human.
[[nodiscard]] std::string bus_load_report(double bitrate_bps = 500'000.0, double cycle_hz = 50.0);

}  // namespace divepilot::hal::can
