#pragma once
// The normal form of the redefined depth output (output_redefinition.hpp) that Chockalingam's
// depth laws fly in (thesis §4.5, §4.7): with ya = C x of relative degree 3 on x = [w, q, θ, z],
//     ξ = [ya, ẏa, ÿa] = [C x, C A x, C A² x],   ⃛ya = C A³ x + C A² b δ,
// so the plane δ = (v − C A³ x) / (C A² b) makes ⃛ya = v: a chain of three integrators the laws
// close with v. Shared by the inverse law with its servocompensator (inverse_servo.hpp) and the
// integral SMC (integral_smc.hpp). Design at init; the rest is three dot products.

#include <Eigen/Core>

#include "control/nmp/output_redefinition.hpp"
#include "core/design_status.hpp"
#include "model/heave_pitch_model.hpp"

namespace divepilot::control {

class DepthNormalForm {
 public:
  /// Redefines the depth output of `m`; a failed design leaves this one as it was.
  [[nodiscard]] core::DesignStatus init(const model::HeavePitchModel& m) noexcept;

  /// ξ of the state x.
  [[nodiscard]] Eigen::Vector3d xi(const model::HeavePitchVector& x) const noexcept {
    return {(r_.c * x)(0), (ca_ * x)(0), (ca2_ * x)(0)};
  }
  /// C A³ x: ⃛ya with the plane at 0.
  [[nodiscard]] double drift(const model::HeavePitchVector& x) const noexcept { return (ca3_ * x)(0); }
  /// The plane that makes ⃛ya = third (before any limit).
  [[nodiscard]] double plane_for(double third, const model::HeavePitchVector& x) const noexcept {
    return (third - drift(x)) / b_star_;
  }
  [[nodiscard]] const OutputRedefinition& redefinition() const noexcept { return r_; }
  /// C A² b: the plane's gain on ⃛ya.
  [[nodiscard]] double b_star() const noexcept { return b_star_; }

 private:
  OutputRedefinition r_{};
  model::HeavePitchRow ca_{model::HeavePitchRow::Zero()};
  model::HeavePitchRow ca2_{model::HeavePitchRow::Zero()};
  model::HeavePitchRow ca3_{model::HeavePitchRow::Zero()};
  double b_star_{1.0};
};

}  // namespace divepilot::control
