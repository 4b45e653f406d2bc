#include "physics/sensor_channel.hpp"

#include <cmath>

namespace divepilot::sil {

SensorChannel::SensorChannel(const SensorChannelConfig& c) : c_(c), rng_(c.seed) {}

bool SensorChannel::in_dropout(double t) const noexcept {
  for (const auto& d : c_.dropouts) {
    if (t >= d.start_s && t < d.end_s) return true;
  }
  return false;
}

bool SensorChannel::due(double t) noexcept {
  reading_.fresh = false;
  if (!c_.enabled) {
    reading_.valid = false;
    return false;
  }
  // Half a nanosecond of slack: sample times are sums of the control period and must not slip a
  // whole step on round-off.
  if (t + 5e-10 < next_sample_s_) return false;
  const double period = 1.0 / c_.rate_hz;
  next_sample_s_ += period * std::floor((t + 5e-10 - next_sample_s_) / period + 1.0);
  return true;
}

void SensorChannel::update(double t, double dt, double truth, double extra_offset) noexcept {
  if (!primed_) {
    lagged_ = truth;
    primed_ = true;
  } else if (c_.lag_s > 0.0) {
    lagged_ += (1.0 - std::exp(-dt / c_.lag_s)) * (truth - lagged_);
  } else {
    lagged_ = truth;
  }
  if (!due(t)) return;
  // Draw the noise even in a dropout so the stream (and everything after it) does not depend on
  // the dropout schedule.
  const double noise = c_.noise_sd > 0.0 ? c_.noise_sd * rng_.normal() : 0.0;
  reading_.fresh = true;
  if (in_dropout(t)) {
    reading_.valid = false;
    return;
  }
  double v = lagged_ + c_.bias + extra_offset + noise;
  if (c_.quantum > 0.0) v = std::round(v / c_.quantum) * c_.quantum;
  reading_.value = v;
  reading_.valid = true;
}

void SensorChannel::update_no_return(double t, double) noexcept {
  if (!due(t)) return;
  if (c_.noise_sd > 0.0) (void)rng_.normal();
  reading_.fresh = true;
  reading_.valid = false;
}

}  // namespace divepilot::sil
