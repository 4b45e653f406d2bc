#pragma once
// The simulated world for one scenario: vehicle, actuators, environment and sensors advanced one
// control period at a time with RK4 sub-steps. Everything is allocated in the constructor; step()
// allocates nothing (the benchmark and the allocation-counting test check it).

#include <memory>

#include "physics/actuator_faults.hpp"
#include "physics/current.hpp"
#include "physics/scenario.hpp"
#include "physics/sensor_suite.hpp"
#include "physics/stern_plane_servo.hpp"
#include "physics/thruster.hpp"
#include "physics/vehicle_model.hpp"
#include "physics/waves.hpp"

namespace divepilot::sil {

struct Commands {
  double plane_rad = 0.0;
  double rpm = 0.0;
};

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario);

  // Advances by one control period 1/control_rate with the commands held, then samples sensors.
  void step(const Commands& commands) noexcept;

  [[nodiscard]] double time_s() const noexcept { return t_; }
  [[nodiscard]] double control_period_s() const noexcept { return dt_; }
  [[nodiscard]] const StateVector& state() const noexcept { return state_; }
  [[nodiscard]] VehicleOutputs truth() const noexcept { return vehicle_->output(state_); }
  [[nodiscard]] double plane_rad() const noexcept { return servo_.angle_rad(); }
  [[nodiscard]] double rpm() const noexcept { return thruster_.rpm(); }
  [[nodiscard]] const SternPlaneServo& servo() const noexcept { return servo_; }
  [[nodiscard]] const Thruster& thruster() const noexcept { return thruster_; }
  [[nodiscard]] const SensorSuite& sensors() const noexcept { return sensors_; }
  [[nodiscard]] const Seabed& seabed() const noexcept { return seabed_; }
  [[nodiscard]] const WaveField& waves() const noexcept { return waves_; }
  [[nodiscard]] const Current& current() const noexcept { return current_; }
  [[nodiscard]] const VehicleModel& vehicle() const noexcept { return *vehicle_; }
  // Wave loads used over the last step (at its start), for logs.
  [[nodiscard]] const EnvironmentLoads& last_wave_loads() const noexcept { return wave_.value; }

 private:
  [[nodiscard]] SensorTruth sensor_truth() const noexcept;

  std::unique_ptr<VehicleModel> vehicle_;
  SternPlaneServo servo_;
  Thruster thruster_;
  ActuatorFaults actuator_faults_;
  WaveField waves_;
  WavePhasors wave_phasors_;
  double hull_diameter_m_;  // 0: no free surface (the linear model)
  Current current_;
  Seabed seabed_;
  SensorSuite sensors_;
  StateVector state_;
  WaveLoads wave_;
  double t_ = 0.0;
  long steps_ = 0;  // t = steps·dt, so time does not drift by summed round-off
  double dt_;
  int substeps_;
};

// Hull the wave strip integral uses for a vehicle (zero for the linear model: no mass to load).
[[nodiscard]] WaveHull wave_hull_of(const VehicleDescription& d);

}  // namespace divepilot::sil
