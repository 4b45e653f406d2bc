#include "devices/device_readings.hpp"

#include <cmath>

#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/can/signal_codec.hpp"

namespace divepilot::sil::devices {
namespace {

namespace can = hal::can;
constexpr std::uint8_t kValid = 0;
constexpr double kGravity = 9.80665;  // the depth sensor model's g

// Clips to the frame's signal range, counting a clip: the device saturates instead of sending a
// frame the codec (rightly) refuses to encode. NaN (a diverged simulation) becomes the lower end.
template <const can::MessageDefinition& M>
double saturate(std::string_view signal, double value, std::uint32_t& counter) noexcept {
  const can::SignalDefinition& s = M.signals[M.index_of(signal)];
  if (!std::isfinite(value)) {
    ++counter;
    return s.min < 0.0 && s.max > 0.0 ? 0.0 : s.min;
  }
  const double c = can::clamp_physical(s, value);
  if (c != value) ++counter;
  return c;
}

}  // namespace

DeviceReadings::DeviceReadings(const Scenario& scenario)
    : depth_(scenario.sensors.depth),
      servo_rate_limit_rad_s_(scenario.servo.rate_limit_rad_per_s),
      rpm_max_(scenario.thruster.rpm_max),
      echo_max_range_m_{scenario.sensors.echo[kEchoDown].max_range_m, scenario.sensors.echo[kEchoAhead].max_range_m},
      previous_plane_rad_(scenario.initial_plane_rad) {}

double DeviceReadings::servo_current_a(double angle_rate_rad_s, double rate_limit_rad_s) noexcept {
  // Holding current plus a part proportional to slew speed: 0.3 A at rest, 2.3 A at full rate.
  const double r = rate_limit_rad_s > 0.0 ? std::fabs(angle_rate_rad_s) / rate_limit_rad_s : 0.0;
  return 0.3 + 2.0 * std::fmin(r, 1.0);
}

double DeviceReadings::thruster_current_a(double rpm, double rpm_max) noexcept {
  // Fixed-pitch propeller: torque (and motor current) ~ n^2; 0.5 A idle, 8.5 A at rpm_max.
  const double n = rpm_max > 0.0 ? rpm / rpm_max : 0.0;
  return 0.5 + 8.0 * n * n;
}

void DeviceReadings::sample(const Simulation& sim) noexcept {
  const SensorSuite& s = sim.sensors();

  // Pressure: the device's depth output converted back with the device's OWN assumed density and
  // atmosphere, i.e. the transducer's pressure with the sensor's noise, bias and resolution; the
  // autopilot then converts with ITS configured water, so a density mismatch shows as in the sea.
  const SensorReading& d = s.depth().reading();
  pressure_.pressure_pa = saturate<can::kPressure>(
      "pressure", depth_.assumed_atmosphere_Pa + depth_.assumed_density_kg_m3 * kGravity * d.value, saturated_.pressure);
  pressure_.temperature_degc = kWaterTemperatureDegC;
  pressure_.device_status = d.valid ? kValid : can::kStatusInvalid;

  const SensorReading& q = s.pitch_rate().reading();
  const SensorReading& th = s.pitch();
  attitude_.pitch_rate_rad_s = saturate<can::kAttitude>("pitch_rate", q.value, saturated_.attitude);
  attitude_.pitch_rad = saturate<can::kAttitude>("pitch", th.value, saturated_.attitude);
  attitude_.roll_rate_rad_s = 0.0;  // longitudinal model: no roll
  attitude_.device_status = q.valid && th.valid ? kValid : can::kStatusInvalid;

  // Servo current from the true slew rate over the last control step.
  const double plane = sim.plane_rad();
  const double dt = previous_time_s_ < 0.0 ? 0.0 : sim.time_s() - previous_time_s_;
  const double rate = dt > 0.0 ? (plane - previous_plane_rad_) / dt : 0.0;
  previous_plane_rad_ = plane;
  previous_time_s_ = sim.time_s();
  const SensorReading& pf = s.plane();
  servo_.angle_rad = saturate<can::kSternServoStatus>("angle", pf.value, saturated_.servo);
  servo_.current_a = saturate<can::kSternServoStatus>("current", servo_current_a(rate, servo_rate_limit_rad_s_),
                                                      saturated_.servo);
  servo_.device_status = pf.valid ? kValid : can::kStatusInvalid;

  const SensorReading& rf = s.rpm();
  thruster_.speed_rpm = saturate<can::kThrusterStatus>("speed", rf.value, saturated_.thruster);
  thruster_.current_a =
      saturate<can::kThrusterStatus>("current", thruster_current_a(sim.rpm(), rpm_max_), saturated_.thruster);
  thruster_.device_status = rf.valid ? kValid : can::kStatusInvalid;

  const SensorReading& u = s.speed();
  speed_log_.speed_m_s = saturate<can::kSpeedLog>("speed", u.value, saturated_.speed_log);
  speed_log_.device_status = u.valid ? kValid : can::kStatusInvalid;

  for (int i = 0; i < 2; ++i) {
    const EchoSounder& e = s.echo(i);
    const SensorReading& r = e.reading();
    hal::EchoSounderReading& out = echo_[i];
    if (r.valid) {
      out.range_m = saturate<can::kEchoSounderDown>("range", r.value, saturated_.echo);
      // Return strength falls with range; the model has no acoustics, so a linear taper to 50 %.
      const double max_range = echo_max_range_m_[i] > 0.0 ? echo_max_range_m_[i] : 1.0;
      out.quality_percent = std::round(100.0 - 50.0 * std::fmin(out.range_m / max_range, 1.0));
      out.device_status = kValid;
    } else if (e.true_range_m() < 0.0) {
      // No bottom within range: a valid frame that says "no lock" (quality 0), so the autopilot
      // does not keep flying on the last range as it would after a rejected frame.
      out.range_m = 0.0;
      out.quality_percent = 0.0;
      out.device_status = kValid;
    } else {
      // Dropout, disabled, or not sampled yet: the device flags the measurement invalid.
      out.range_m = 0.0;
      out.quality_percent = 0.0;
      out.device_status = can::kStatusInvalid;
    }
  }
}

}  // namespace divepilot::sil::devices
