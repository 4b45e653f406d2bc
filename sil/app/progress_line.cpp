#include "progress_line.hpp"

#include <cstdio>

namespace divepilot::sil::app {

namespace {
constexpr auto kInterval = std::chrono::milliseconds{250};
}

ProgressLine::ProgressLine(double total_s, bool enabled) noexcept
    : total_s_(total_s), enabled_(enabled), start_(std::chrono::steady_clock::now()), last_(start_) {}

double ProgressLine::wall_s() const noexcept {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double ProgressLine::speed(double simulated_s) const noexcept {
  const double w = wall_s();
  return w > 0.0 ? simulated_s / w : 0.0;
}

void ProgressLine::print(double simulated_s) noexcept {
  std::fprintf(stderr, "\rdivepilot-sim: %7.1f / %.1f s simulated, %6.1fx real time", simulated_s, total_s_,
               speed(simulated_s));
  printed_ = true;
}

void ProgressLine::restart() noexcept {
  start_ = std::chrono::steady_clock::now();
  last_ = start_;
}

void ProgressLine::update(double simulated_s) noexcept {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < kInterval) return;
  last_ = now;
  print(simulated_s);
}

void ProgressLine::finish(double simulated_s) noexcept {
  if (!enabled_) return;
  print(simulated_s);
  std::fputc('\n', stderr);
}

}  // namespace divepilot::sil::app
