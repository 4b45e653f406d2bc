#pragma once
// Nonlinear surge/heave/pitch model in the form of Prestero's REMUS model (MIT MS thesis, 2001;
// docs/references.md), restricted to the vertical plane; the constant 3×3 mass matrix (rigid body
// + added mass) is inverted once.

#include <Eigen/Core>

#include "physics/remus100_parameters.hpp"
#include "physics/vehicle_model.hpp"

namespace divepilot::sil {

// Generalised forces [X, Z, M] that do not depend on accelerations.
using GeneralisedForces = Eigen::Vector3d;

class Remus100Vehicle final : public VehicleModel {
 public:
  explicit Remus100Vehicle(const Remus100Parameters& p);

  [[nodiscard]] std::string_view kind() const noexcept override { return "remus100"; }
  [[nodiscard]] StateVector derivative(const StateVector& s, const ActuatorOutputs& act,
                                       const EnvironmentLoads& env) const noexcept override;

  // Right-hand side of M ν̇ = f: hydrostatics, hydrodynamics, rigid-body coupling, fin, propeller
  // and wave loads. Exposed so the linearisation can read the pitch row alone.
  [[nodiscard]] GeneralisedForces forces(const StateVector& s, const ActuatorOutputs& act,
                                         const EnvironmentLoads& env) const noexcept;

  [[nodiscard]] const Eigen::Matrix3d& mass_matrix() const noexcept { return mass_; }
  [[nodiscard]] const Remus100Parameters& parameters() const noexcept { return p_; }

  // Kinetic energy ½νᵀMν (rigid body + added mass) plus the hydrostatic potential; conserved when
  // drag, lift other than the added-mass (Munk) part, fins and propeller are zero.
  [[nodiscard]] double mechanical_energy_J(const StateVector& s) const noexcept;

 private:
  // forces() with cos θ and sin θ already known (derivative() needs them for the kinematics too:
  // one sin/cos pair per evaluation instead of two, a quarter of the calm-water step cost).
  [[nodiscard]] GeneralisedForces forces(const StateVector& s, const ActuatorOutputs& act, const EnvironmentLoads& env,
                                         double cos_theta, double sin_theta) const noexcept;

  Remus100Parameters p_;
  Eigen::Matrix3d mass_;
  Eigen::Matrix3d mass_inverse_;
};

}  // namespace divepilot::sil
