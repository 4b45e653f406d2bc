#pragma once
// The 4-state design model of the vertical plane, x = [w, q, theta, z] (heave velocity m/s, pitch
// rate rad/s, pitch rad, depth m positive down), x' = A x + b delta: the vehicle's Jacobian at its
// cruise speed (the one `divepilot-design --vehicle` prints). Unlike Cristi1990's 3-state pitch
// model it keeps heave, and with it the Munk moment and the heave-pitch coupling that make the
// pitch a depth-only observer infers on REMUS ~35 % short.
// Valid near the speed it was linearised at: min_speed_m_s .. max_speed_m_s.

#include <Eigen/Core>

namespace divepilot::model {

using HeavePitchVector = Eigen::Matrix<double, 4, 1>;
using HeavePitchMatrix = Eigen::Matrix<double, 4, 4>;
using HeavePitchRow = Eigen::Matrix<double, 1, 4>;

inline constexpr int kHpHeave = 0;
inline constexpr int kHpPitchRate = 1;
inline constexpr int kHpPitch = 2;
inline constexpr int kHpDepth = 3;

struct HeavePitchModel {
  HeavePitchMatrix a{HeavePitchMatrix::Zero()};
  HeavePitchVector b{HeavePitchVector::Zero()};
  double speed_m_s{0.0};      // the linearisation speed
  double min_speed_m_s{0.0};  // the stated validity range in speed
  double max_speed_m_s{0.0};

  [[nodiscard]] bool finite() const noexcept { return a.allFinite() && b.allFinite(); }
  [[nodiscard]] bool valid_at(double speed_m_s_now) const noexcept {
    return speed_m_s_now >= min_speed_m_s && speed_m_s_now <= max_speed_m_s;
  }
};

}  // namespace divepilot::model
