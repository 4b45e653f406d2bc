#pragma once
// Narrow-beam echo sounder: slant range to the seabed along a beam fixed in the body, tilted
// forward from the body's down axis by beam_angle; no return (invalid sample) beyond max range.

#include <cmath>

#include "physics/seabed.hpp"
#include "physics/sensor_channel.hpp"

namespace divepilot::sil {

struct EchoSounderConfig {
  SensorChannelConfig channel;  // metres
  double beam_angle_rad = 0.0;  // 0: straight down in the body; > 0 looks ahead
  double max_range_m = 50.0;
};

class EchoSounder {
 public:
  explicit EchoSounder(const EchoSounderConfig& c) : c_(c), channel_(c.channel) {}

  void update(double t_s, double dt_s, double x_m, double z_m, double theta_rad, const Seabed& seabed) noexcept {
    // Beam in body axes (sin γ, cos γ) rotated by pitch into earth axes (x fwd, z down).
    const double g = c_.beam_angle_rad;
    const double bx = std::sin(g), bz = std::cos(g);
    const double ex = bx * std::cos(theta_rad) + bz * std::sin(theta_rad);
    const double ez = -bx * std::sin(theta_rad) + bz * std::cos(theta_rad);
    const auto range = seabed.ray_range_m(x_m, z_m, ex, ez, c_.max_range_m);
    true_range_m_ = range.value_or(-1.0);
    if (range) {
      channel_.update(t_s, dt_s, *range);
    } else {
      channel_.update_no_return(t_s, dt_s);
    }
  }
  [[nodiscard]] const SensorReading& reading() const noexcept { return channel_.reading(); }
  [[nodiscard]] double true_range_m() const noexcept { return true_range_m_; }  // −1: no return

 private:
  EchoSounderConfig c_;
  SensorChannel channel_;
  double true_range_m_ = -1.0;
};

}  // namespace divepilot::sil
