#pragma once
// The one interface every simulated vehicle implements: its state derivative (what the integrator
// needs) and its truth outputs (what sensors sample). Chosen at load time from the vehicle file.

#include <string_view>

#include "physics/vehicle_state.hpp"

namespace divepilot::sil {

// Truth quantities sensors and logs read; derived from the state by kinematics only.
struct VehicleOutputs {
  double depth_m = 0.0;
  double pitch_rad = 0.0;
  double pitch_rate_rad_s = 0.0;
  double surge_m_s = 0.0;
  double heave_m_s = 0.0;
  double depth_rate_m_s = 0.0;  // earth-frame ż
  double forward_m = 0.0;
};

class VehicleModel {
 public:
  VehicleModel() = default;
  VehicleModel(const VehicleModel&) = default;
  VehicleModel& operator=(const VehicleModel&) = default;
  virtual ~VehicleModel() = default;

  [[nodiscard]] virtual std::string_view kind() const noexcept = 0;

  // ẋ for the full 6-state vector; noexcept and allocation-free (called four times per RK4 step).
  [[nodiscard]] virtual StateVector derivative(const StateVector& s, const ActuatorOutputs& act,
                                               const EnvironmentLoads& env) const noexcept = 0;

  [[nodiscard]] VehicleOutputs output(const StateVector& s) const noexcept;
};

}  // namespace divepilot::sil
