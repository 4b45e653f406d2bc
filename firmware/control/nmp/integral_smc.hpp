#pragma once
// Chockalingam's sliding mode control of the redefined depth output (thesis §4.7, eqs. 4.43-4.52)
// in the normal form of depth_normal_form.hpp, with ξ̃ = ξ − [zr, żr, z̈r]:
//     S = ξ̃3 + λ2 ξ̃2 + λ1 ξ̃1 + λ0 ∫ξ̃1        (s³ + λ2 s² + λ1 s + λ0 Hurwitz)
//     v = −λ2 ξ̃3 − λ1 ξ̃2 − λ0 ξ̃1 − k1 S − k2 sat(S/ε),   δ = (zr⃛ + v − CA³ x) / (CA² b)
// so that Ṡ = −k1 S − k2 sat(S/ε) on the model, and on S = 0 the error obeys the Hurwitz
// polynomial. The λ come from three configured real poles; the thesis prints no gains (its
// figures are qualitative), so the defaults are this project's, measured on REMUS 100 (issue 15).
// The integral holds while the plane is clipped (anti-windup). Allocation-free.

#include <array>

#include <Eigen/Core>

#include "control/nmp/depth_normal_form.hpp"
#include "core/design_status.hpp"
#include "model/heave_pitch_model.hpp"

namespace divepilot::control {

struct IntegralSmcParams {
  std::array<double, 3> poles{-0.6, -0.7, -0.8};  // 1/s: the roots of s³ + λ2 s² + λ1 s + λ0
  double k1_per_s{1.0};        // the reaching law's linear rate
  double k2_m_s3{0.02};        // its switching gain
  double epsilon_m_s2{0.02};   // the boundary layer of sat(S/ε)
  double plane_limit_rad{0.26};
};

class IntegralSmc {
 public:
  [[nodiscard]] core::DesignStatus init(const model::HeavePitchModel& m, const IntegralSmcParams& p,
                                        double period_s) noexcept;

  /// As InverseServo::step (inverse_servo.hpp): the plane from [w, q, θ, z], the reference with its
  /// derivatives and a known plane offset; non-finite input gives 0, nothing integrated.
  double step(const model::HeavePitchVector& x, double zr, double zr_dot, double zr_ddot, double zr_dddot,
              double plane_offset = 0.0) noexcept;
  void reset() noexcept;
  /// Starts afresh with the integral set so that this step's inputs would fly `plane_now`.
  void reset_to(const model::HeavePitchVector& x, double zr, double zr_dot, double zr_ddot, double zr_dddot,
                double plane_offset, double plane_now) noexcept;

  /// S of the last step.
  [[nodiscard]] double surface() const noexcept { return s_; }
  [[nodiscard]] double diagnostic() const noexcept { return surface(); }
  [[nodiscard]] std::array<double, 3> lambdas() const noexcept { return {l0_, l1_, l2_}; }
  [[nodiscard]] const DepthNormalForm& normal_form() const noexcept { return nf_; }

 private:
  // k1 S + k2 sat(S/ε): strictly increasing in S.
  [[nodiscard]] double reaching(double s) const noexcept;

  DepthNormalForm nf_{};
  double l0_{0.0}, l1_{0.0}, l2_{0.0};
  double k1_{1.0}, k2_{0.0}, eps_{1.0};
  double limit_{0.26};
  double dt_{0.02};
  double integral_{0.0};
  double s_{0.0};
};

}  // namespace divepilot::control
