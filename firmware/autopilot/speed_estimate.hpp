#pragma once
// The speed through the water the cycle uses (guidance's depth-rate limit; later the laws'
// speed-dependent terms): the speed log's while the health monitor calls it valid, else the
// steady-speed estimate from the shaft, U = k |n| (guidance.speed_per_rpm_m_s; the thrust/drag
// balance behind k is in autopilot_config.hpp), else none. The rpm is the thruster model's,
// the speed the shaft is commanded towards, not the feedback, so a lost thruster (its own
// fault) does not make the estimate drop faster than the hull slows.

#include <cmath>

#include "cycle/autopilot_io.hpp"

namespace divepilot::autopilot {

struct SpeedEstimate {
  double m_s{0.0};
  SpeedSource source{SpeedSource::none};
};

[[nodiscard]] inline SpeedEstimate estimate_speed(bool log_valid, double log_m_s, double speed_per_rpm_m_s,
                                                  double model_rpm) noexcept {
  if (log_valid) return {log_m_s, SpeedSource::log};
  if (speed_per_rpm_m_s > 0.0 && std::isfinite(model_rpm)) {
    return {speed_per_rpm_m_s * std::fabs(model_rpm), SpeedSource::rpm};
  }
  return {};
}

}  // namespace divepilot::autopilot
