#pragma once
// Linear dive-plane design model of Cristi1990, eq. 2: x = [q, theta, z], input delta (stern plane).

#include <Eigen/Core>

namespace divepilot::model {

using StateVector = Eigen::Matrix<double, 3, 1>;
using StateMatrix = Eigen::Matrix<double, 3, 3>;
using StateRow = Eigen::Matrix<double, 1, 3>;

inline constexpr int kPitchRate = 0;
inline constexpr int kPitch = 1;
inline constexpr int kDepth = 2;

/// q' = -a1 q - a2 theta + b delta, theta' = q, z' = -U0 theta (z positive down, theta nose-up).
/// Units follow the caller: Cristi1990 uses feet and ft/s for z and U0; the gains of s scale with it.
struct DivePlaneModel {
  double a1{0.7};    // pitch damping, 1/s
  double a2{0.03};   // hydrostatic restoring (CG/CB separation), 1/s^2
  double b{-0.035};  // plane effectiveness, 1/s^2 per rad (negative: +delta pitches nose down)
  double u0{6.0};    // forward speed, length unit/s

  [[nodiscard]] StateMatrix a_matrix() const noexcept;
  [[nodiscard]] StateVector b_vector() const noexcept;
  /// x' = A x + b delta.
  [[nodiscard]] StateVector derivative(const StateVector& x, double delta) const noexcept;
  [[nodiscard]] bool finite() const noexcept;
};

}  // namespace divepilot::model
