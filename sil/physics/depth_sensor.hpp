#pragma once
// Pressure depth sensor: the transducer sees p = p_atm + ρ g z (true sea density and
// atmosphere); the device converts with its own assumed density and atmosphere, so a wrong
// density is a scale error and a wrong atmosphere an offset, as on a real vehicle.

#include "physics/sensor_channel.hpp"

namespace divepilot::sil {

struct DepthSensorConfig {
  SensorChannelConfig channel;  // noise, bias, quantum in metres of depth
  double water_density_kg_m3 = 1025.0;
  double assumed_density_kg_m3 = 1025.0;
  double atmosphere_Pa = 101325.0;
  double assumed_atmosphere_Pa = 101325.0;
};

class DepthSensor {
 public:
  explicit DepthSensor(const DepthSensorConfig& c) : c_(c), channel_(c.channel) {}

  void update(double t_s, double dt_s, double true_depth_m) noexcept {
    constexpr double g = 9.80665;
    const double pressure = c_.atmosphere_Pa + c_.water_density_kg_m3 * g * true_depth_m;
    pressure_Pa_ = pressure;
    channel_.update(t_s, dt_s, (pressure - c_.assumed_atmosphere_Pa) / (c_.assumed_density_kg_m3 * g));
  }
  [[nodiscard]] const SensorReading& reading() const noexcept { return channel_.reading(); }
  [[nodiscard]] double true_pressure_Pa() const noexcept { return pressure_Pa_; }

 private:
  DepthSensorConfig c_;
  SensorChannel channel_;
  double pressure_Pa_ = 0.0;
};

}  // namespace divepilot::sil
