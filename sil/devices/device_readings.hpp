#pragma once
// What each emulated device would report, as hal's typed readings, from the simulation's sensor
// models: the values every device frame carries. Pure mapping plus the two small electrical
// models a real servo and thruster add (motor current), kept apart from any CAN code so a test can
// compare them with the Simulation directly.
//
// Conventions are the same on both sides (no sign flips): depth positive down, pitch nose-up
// positive, plane positive = trailing edge down = nose-down moment (Prestero; the firmware's b < 0).

#include <cstdint>

#include "divepilot/hal/device_data.hpp"
#include "physics/scenario.hpp"
#include "physics/simulation.hpp"

namespace divepilot::sil::devices {

// Counts of values a device had to clip to its frame's range (a real device saturates too).
struct SaturationCounters {
  std::uint32_t pressure{0};
  std::uint32_t attitude{0};
  std::uint32_t servo{0};
  std::uint32_t thruster{0};
  std::uint32_t echo{0};
  std::uint32_t speed_log{0};
};

class DeviceReadings {
 public:
  // Water temperature the pressure sensor reports (the simulated world has no thermocline).
  static constexpr double kWaterTemperatureDegC = 10.0;

  explicit DeviceReadings(const Scenario& scenario);

  // Recomputes every reading from the simulation's current sensor outputs; call once per control
  // step (after construction of the Simulation and after each step). Allocation-free.
  void sample(const Simulation& sim) noexcept;

  [[nodiscard]] const hal::PressureReading& pressure() const noexcept { return pressure_; }
  [[nodiscard]] const hal::AttitudeReading& attitude() const noexcept { return attitude_; }
  [[nodiscard]] const hal::SternServoFeedback& servo() const noexcept { return servo_; }
  [[nodiscard]] const hal::ThrusterFeedback& thruster() const noexcept { return thruster_; }
  // kEchoDown (ECHO_SOUNDER_DOWN's values) or kEchoAhead (ECHO_SOUNDER_AHEAD's).
  [[nodiscard]] const hal::EchoSounderReading& echo(int i) const noexcept {
    return echo_[i == kEchoDown ? kEchoDown : kEchoAhead];
  }
  [[nodiscard]] const hal::SpeedLogReading& speed_log() const noexcept { return speed_log_; }
  [[nodiscard]] const SaturationCounters& saturations() const noexcept { return saturated_; }

  // The electrical models, exposed for tests: illustrative magnitudes for a REMUS-class vehicle,
  // not validated against a datasheet; the autopilot only logs them.
  [[nodiscard]] static double servo_current_a(double angle_rate_rad_s, double rate_limit_rad_s) noexcept;
  [[nodiscard]] static double thruster_current_a(double rpm, double rpm_max) noexcept;

 private:
  DepthSensorConfig depth_;
  double servo_rate_limit_rad_s_;
  double rpm_max_;
  double echo_max_range_m_[2];
  double previous_plane_rad_{0.0};
  double previous_time_s_{-1.0};
  hal::PressureReading pressure_{};
  hal::AttitudeReading attitude_{};
  hal::SternServoFeedback servo_{};
  hal::ThrusterFeedback thruster_{};
  hal::EchoSounderReading echo_[2]{};
  hal::SpeedLogReading speed_log_{};
  SaturationCounters saturated_{};
};

}  // namespace divepilot::sil::devices
