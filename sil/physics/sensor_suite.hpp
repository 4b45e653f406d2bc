#pragma once
// All the vehicle's sensors, updated together once per control step from the truth.

#include <array>

#include "physics/depth_sensor.hpp"
#include "physics/echo_sounder.hpp"
#include "physics/pitch_rate_gyro.hpp"
#include "physics/sensor_channel.hpp"
#include "physics/vehicle_model.hpp"

namespace divepilot::sil {

// The two echo sounders, as indices of SensorSuiteConfig::echo and SensorSuite::echo(): the one
// looking straight down (ECHO_SOUNDER_DOWN, altitude) and the one tilted ahead (ECHO_SOUNDER_AHEAD,
// the seabed ahead); the scenario's [sensors.echo_sounder_down] and [sensors.echo_sounder_ahead].
inline constexpr int kEchoDown = 0;
inline constexpr int kEchoAhead = 1;

struct SensorSuiteConfig {
  DepthSensorConfig depth;
  PitchRateGyroConfig pitch_rate;
  SensorChannelConfig pitch;          // attitude, rad
  SensorChannelConfig speed;          // forward speed through the water, m/s
  std::array<EchoSounderConfig, 2> echo;  // [kEchoDown], [kEchoAhead]
  SensorChannelConfig plane;          // servo feedback, rad
  SensorChannelConfig rpm;            // thruster feedback, rpm
};

struct SensorTruth {
  VehicleOutputs vehicle;
  double water_speed_m_s = 0.0;  // surge relative to the water
  double plane_rad = 0.0;
  double rpm = 0.0;
};

class SensorSuite {
 public:
  explicit SensorSuite(const SensorSuiteConfig& c)
      : depth_(c.depth), pitch_rate_(c.pitch_rate), pitch_(c.pitch), speed_(c.speed),
        echo_{EchoSounder(c.echo[kEchoDown]), EchoSounder(c.echo[kEchoAhead])}, plane_(c.plane), rpm_(c.rpm) {}

  void update(double t_s, double dt_s, const SensorTruth& truth, const Seabed& seabed) noexcept {
    depth_.update(t_s, dt_s, truth.vehicle.depth_m);
    pitch_rate_.update(t_s, dt_s, truth.vehicle.pitch_rate_rad_s);
    pitch_.update(t_s, dt_s, truth.vehicle.pitch_rad);
    speed_.update(t_s, dt_s, truth.water_speed_m_s);
    for (auto& e : echo_) e.update(t_s, dt_s, truth.vehicle.forward_m, truth.vehicle.depth_m, truth.vehicle.pitch_rad, seabed);
    plane_.update(t_s, dt_s, truth.plane_rad);
    rpm_.update(t_s, dt_s, truth.rpm);
  }

  [[nodiscard]] const DepthSensor& depth() const noexcept { return depth_; }
  [[nodiscard]] const PitchRateGyro& pitch_rate() const noexcept { return pitch_rate_; }
  [[nodiscard]] const SensorReading& pitch() const noexcept { return pitch_.reading(); }
  [[nodiscard]] const SensorReading& speed() const noexcept { return speed_.reading(); }
  // kEchoDown or kEchoAhead.
  [[nodiscard]] const EchoSounder& echo(int i) const noexcept { return echo_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] const SensorReading& plane() const noexcept { return plane_.reading(); }
  [[nodiscard]] const SensorReading& rpm() const noexcept { return rpm_.reading(); }

 private:
  DepthSensor depth_;
  PitchRateGyro pitch_rate_;
  SensorChannel pitch_;
  SensorChannel speed_;
  std::array<EchoSounder, 2> echo_;
  SensorChannel plane_;
  SensorChannel rpm_;
};

}  // namespace divepilot::sil
