#pragma once
// The progress line on stderr: simulated time / total and speed in multiples of real time,
// rewritten in place with '\r' a few times a second (never per step: stderr is unbuffered).

#include <chrono>

namespace divepilot::sil::app {

class ProgressLine {
 public:
  ProgressLine(double total_s, bool enabled) noexcept;
  void update(double simulated_s) noexcept;
  // Starts the wall clock again: called when the autopilot's first SYNC came, so the time spent
  // waiting for it to start does not count against the simulation's speed.
  void restart() noexcept;
  // The final state and a newline (if anything was printed).
  void finish(double simulated_s) noexcept;
  [[nodiscard]] double wall_s() const noexcept;
  // Simulated seconds per wall second so far.
  [[nodiscard]] double speed(double simulated_s) const noexcept;

 private:
  void print(double simulated_s) noexcept;
  double total_s_;
  bool enabled_;
  bool printed_{false};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace divepilot::sil::app
