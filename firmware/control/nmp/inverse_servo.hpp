#pragma once
// Chockalingam's inverse control of the redefined output with integral action (thesis §4.5),
// and its servocompensator against waves (§4.6), on the 4-state model x = [w, q, θ, z]. With
// ya = C x of relative degree 3 (output_redefinition.hpp), ξ = [ya, ẏa, ÿa] = [C x, CA x, CA² x]
// and ⃛ya = CA³ x + CA² b δ, the plane
//     δ = (zr⃛ + v − CA³ x) / (CA² b)
// makes ξ̃ = ξ − [zr, żr, z̈r] a chain of three integrators driven by v. Without the
// servocompensator, v = −p3 ξ̃3 − p2 ξ̃2 − p1 ξ̃1 − p0 ∫ξ̃1 with s⁴ + p3 s³ + p2 s² + p1 s + p0
// from four configured (real, negative) poles: the closed loop's eigenvalues are those four and
// the zero dynamics, Ha's stable zero. With it (ω0 > 0), the internal model of a sinusoid at ω0,
// xc1' = xc2, xc2' = −ω0² xc1 + ξ̃1, joins the chain and v = −F [ξ̃1, ξ̃2, ξ̃3, ∫ξ̃1, xc1, xc2] with
// F the LQR gain of that 6-state chain (core/riccati.hpp; weights q on ξ̃1, ∫ξ̃1 and the servo
// states, 1 on ξ̃2, ξ̃3, r on v): it rejects a disturbance at ω0 (internal model principle).
// The integrals hold while the plane is clipped (anti-windup). x is the deviation from the
// linearisation point, so a trim offset is the integral's to remove. Allocation-free.
//
// servo_auto (beyond the thesis): ω0 is measured on line from the plane flown (wave_frequency.hpp)
// and F taken from a bank designed at init for kBank frequencies spaced evenly in log ω over the
// estimator's band; the internal model runs at the measured ω itself, F interpolated in log ω
// between the bank's neighbours. The servocompensator is on while the estimate is valid (a sea is
// felt) and off otherwise (calm water). Every change (on, off, a new estimate) is bumpless: the
// integral is moved so that v, hence the plane, is the same as before it; the servo states start
// at 0 when it comes on and are kept across a change of frequency.

#include <array>

#include <Eigen/Core>

#include "control/nmp/depth_normal_form.hpp"
#include "control/nmp/wave_frequency.hpp"
#include "core/design_status.hpp"
#include "model/heave_pitch_model.hpp"

namespace divepilot::control {

struct InverseServoParams {
  std::array<double, 4> poles{-0.6, -0.7, -0.8, -0.9};  // 1/s, the chain with its integral
  double servo_omega_rad_s{0.0};   // ω0 of the servocompensator; 0: off
  double servo_weight{1.0};        // LQR weight q on ξ̃1, ∫ξ̃1 and the servo states
  double servo_effort{1.0};        // LQR weight r on v
  double plane_limit_rad{0.26};
  bool servo_auto{false};          // ω0 measured on line (servo_omega_rad_s = "auto")
  WaveFrequencyParams wave{};      // the measurement's band and thresholds
};

class InverseServo {
 public:
  [[nodiscard]] core::DesignStatus init(const model::HeavePitchModel& m, const InverseServoParams& p,
                                        double period_s) noexcept;

  /// The plane, rad, from the state estimate [w, q, θ, z] and the reference with its derivatives;
  /// `plane_offset` is a known offset on the plane (the 4-state observer's d: x' = A x + b (δ + d)),
  /// subtracted. A non-finite state or reference: 0 (neutral), nothing integrated.
  double step(const model::HeavePitchVector& x, double zr, double zr_dot, double zr_ddot, double zr_dddot,
              double plane_offset = 0.0) noexcept;
  void reset() noexcept;
  /// Starts afresh with the integral set so that this step's inputs would fly `plane_now`
  /// (bumpless transfer; the servo states start at 0).
  void reset_to(const model::HeavePitchVector& x, double zr, double zr_dot, double zr_ddot, double zr_dddot,
                double plane_offset, double plane_now) noexcept;
  /// ξ̃1 = ya − zr of the last step: the redefined output's tracking error.
  [[nodiscard]] double tracking_error() const noexcept { return e1_; }
  [[nodiscard]] double diagnostic() const noexcept { return tracking_error(); }

  /// The plane flown over the last cycle, for servo_auto's measurement (no effect otherwise).
  void observe_plane(double plane_rad) noexcept;
  /// ω0 in force, rad/s; 0 while the servocompensator is off.
  [[nodiscard]] double servo_omega() const noexcept { return servo_ ? omega_ : 0.0; }

  static constexpr int kBank = 12;

  [[nodiscard]] const OutputRedefinition& redefinition() const noexcept { return nf_.redefinition(); }
  [[nodiscard]] std::array<double, 4> polynomial() const noexcept { return {p0_, p1_, p2_, p3_}; }
  [[nodiscard]] double b_star() const noexcept { return nf_.b_star(); }

 private:
  // v from the tracking errors and the integral/servo states (ξ̃ = e).
  [[nodiscard]] double v_of(double e1, double e2, double e3) const noexcept;
  // servo_auto: the ω0 the estimate asks for (0: off), and the bumpless change to it.
  [[nodiscard]] double wanted_omega() const noexcept;
  void switch_to(double omega, double e1, double e2, double e3) noexcept;

  DepthNormalForm nf_{};
  double p0_{0.0}, p1_{0.0}, p2_{0.0}, p3_{0.0};
  bool servo_{false};
  double omega_{0.0};
  Eigen::Matrix<double, 1, 6> f_{Eigen::Matrix<double, 1, 6>::Zero()};
  double limit_{0.26};
  double dt_{0.02};
  double integral_{0.0};
  double xc1_{0.0}, xc2_{0.0};
  double e1_{0.0};
  bool auto_{false};
  std::array<double, kBank> bank_omega_{};
  std::array<Eigen::Matrix<double, 1, 6>, kBank> bank_f_{};
  WaveFrequencyEstimator wave_{};
};

}  // namespace divepilot::control
