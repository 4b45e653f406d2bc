#pragma once
// SIGINT/SIGTERM ask the flight loop to stop at the end of the current cycle, so that it can put
// the plane to neutral, stop the thruster, send a last status frame and flush the log.

namespace divepilot::app {

/// Installs handlers for SIGINT and SIGTERM (and ignores SIGPIPE). Call once, before the loop.
void install_shutdown_handlers() noexcept;

/// True once SIGINT or SIGTERM arrived (async-signal-safe flag).
[[nodiscard]] bool shutdown_requested() noexcept;

/// The signal that asked for the stop, 0 if none.
[[nodiscard]] int shutdown_signal() noexcept;

}  // namespace divepilot::app
