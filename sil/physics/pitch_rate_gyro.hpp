#pragma once
// Pitch-rate gyro: white noise, constant bias and a bias random walk (rate random walk,
// σ_b·sqrt(dt) per step, unit rad/s/√s), the dominant drift of MEMS gyros over a mission.

#include <cmath>

#include "physics/sensor_channel.hpp"

namespace divepilot::sil {

struct PitchRateGyroConfig {
  SensorChannelConfig channel;  // rad/s
  double bias_random_walk = 0.0;  // rad/s/√s
};

class PitchRateGyro {
 public:
  explicit PitchRateGyro(const PitchRateGyroConfig& c)
      : c_(c), channel_(c.channel), walk_rng_(c.channel.seed ^ 0x9e3779b97f4a7c15ULL) {}

  void update(double t_s, double dt_s, double true_rate_rad_s) noexcept {
    if (c_.bias_random_walk > 0.0) walk_ += c_.bias_random_walk * std::sqrt(dt_s) * walk_rng_.normal();
    channel_.update(t_s, dt_s, true_rate_rad_s, walk_);
  }
  [[nodiscard]] const SensorReading& reading() const noexcept { return channel_.reading(); }
  [[nodiscard]] double drifting_bias_rad_s() const noexcept { return walk_; }

 private:
  PitchRateGyroConfig c_;
  SensorChannel channel_;
  Random walk_rng_;
  double walk_ = 0.0;
};

}  // namespace divepilot::sil
