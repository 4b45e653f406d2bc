#pragma once
// The dive-plane linear model ẋ = A x + b δ on [w, q, θ, z] at a constant speed U0 (Cristi1990's
// linear cases, or a Jacobian linearisation). Surge is held at U0 and x advances at U0.

#include <Eigen/Core>

#include "physics/vehicle_model.hpp"

namespace divepilot::sil {

struct LinearModelMatrices {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();  // states [w, q, θ, z]
  Eigen::Vector4d b = Eigen::Vector4d::Zero();  // input δ (rad)
  double speed_m_s = 0.0;                       // U0
};

// Cristi1990 eq. 2: q̇ = −a1 q − a2 θ + b δ, θ̇ = q, ż = −U0 θ, heave w absent (stays 0).
[[nodiscard]] LinearModelMatrices linear_model_from_pitch(double a1, double a2, double b,
                                                          double speed_m_s);

class LinearVehicle final : public VehicleModel {
 public:
  explicit LinearVehicle(const LinearModelMatrices& m) : m_(m) {}

  [[nodiscard]] std::string_view kind() const noexcept override { return "linear"; }
  // Ignores the environment's wave loads and horizontal current (a linear model has no mass to
  // apply them to); a vertical current adds directly to ż.
  [[nodiscard]] StateVector derivative(const StateVector& s, const ActuatorOutputs& act,
                                       const EnvironmentLoads& env) const noexcept override;
  [[nodiscard]] const LinearModelMatrices& matrices() const noexcept { return m_; }

 private:
  LinearModelMatrices m_;
};

}  // namespace divepilot::sil
