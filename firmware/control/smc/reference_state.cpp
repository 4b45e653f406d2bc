#include "control/smc/reference_state.hpp"

#include <Eigen/LU>

namespace divepilot::control {

bool dive_trim(const model::HeavePitchModel& m, DiveTrim& out) noexcept {
  using model::kHpDepth, model::kHpHeave, model::kHpPitch, model::kHpPitchRate;
  // Unknowns [w, theta, delta]: w' = 0, q' = 0 (q = 0), z' = 1.
  Eigen::Matrix3d lhs;
  lhs << m.a(kHpHeave, kHpHeave), m.a(kHpHeave, kHpPitch), m.b(kHpHeave),  //
      m.a(kHpPitchRate, kHpHeave), m.a(kHpPitchRate, kHpPitch), m.b(kHpPitchRate),  //
      m.a(kHpDepth, kHpHeave), m.a(kHpDepth, kHpPitch), m.b(kHpDepth);
  if (!lhs.allFinite() || !(std::abs(lhs.determinant()) > 1e-12 * std::pow(lhs.norm(), 3))) return false;
  const Eigen::Vector3d x = lhs.partialPivLu().solve(Eigen::Vector3d(0.0, 0.0, 1.0));
  if (!x.allFinite()) return false;
  out = {x(1), x(2)};
  return true;
}

}  // namespace divepilot::control
