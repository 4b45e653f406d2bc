#pragma once
// Chockalingam's output redefinition (thesis ch. 2, Lemma 2.1; §4.3 for the undersea vehicle).
// REMUS 100's depth-from-plane transfer function H(s) = c (sI − A)⁻¹ b on x = [w, q, θ, z] has a
// zero in the right half plane (+7.13 1/s at 1.54 m/s with the vehicle file's 308 N): the plane
// first moves the depth the wrong way, and inverting z exactly would make the zero dynamics
// unstable. The new output ya = C x has the transfer function Ha(s) = H(s) / (1 − s/μ): every pole,
// the stable zeros and the DC gain of H, without the unstable zero μ. Then z = ya − ẏa/μ exactly
// (H = Ha (1 − s/μ)), so ya → z* (ẏa → 0) gives z → z*; and ya has relative degree 3, so the
// inverse law works on ξ = [ya, ẏa, ÿa] = [C x, C A x, C A² x] with ⃛ya = C A³ x + C A² b δ.
//
// Lemma 2.1, in the form used here: with det(sI − A) = sⁿ + c(n−1) sⁿ⁻¹ + ... + c0 and the
// Faddeev-LeVerrier matrices M1 = I, Mk = A M(k−1) + c(n−k+1) I, adj(sI − A) = Σk Mk sⁿ⁻ᵏ, so the
// numerator of C (sI − A)⁻¹ b is Σk (C Mk b) sⁿ⁻ᵏ = C L sᵀ with L = [M1 b, ..., Mn b]. Asking for
// the numerator coefficients Q of Ha gives C L = Q, one solution when (A, b) is controllable
// (L is the controllability matrix times an invertible triangular Toeplitz matrix).
// Design-time, allocation-free (fixed-size Eigen).

#include <array>
#include <complex>

#include "core/design_status.hpp"
#include "model/heave_pitch_model.hpp"

namespace divepilot::control {

struct OutputRedefinition {
  model::HeavePitchRow c{model::HeavePitchRow::Zero()};  // ya = C x
  double unstable_zero{0.0};                            // μ, 1/s: the zero of H dropped
  double stable_zero{0.0};                              // the zero Ha keeps, 1/s
  double high_frequency_gain{0.0};                      // of H: s² H(s) → it (z has relative degree 2)
  std::array<double, 4> denominator{};                  // c0 .. c3 of det(sI − A) (monic)
  std::array<double, 4> h_numerator{};                  // H's numerator, s⁰ .. s³
  std::array<double, 4> ha_numerator{};                // Ha's numerator, s⁰ .. s³
};

/// The redefined output of the depth row of `m`. Fails unless the depth-from-plane numerator has
/// degree 2 with two real zeros, one in each half plane (the vertical plane of a torpedo-shaped
/// vehicle: the case the thesis treats), and (A, b) is controllable.
[[nodiscard]] core::DesignStatus redefine_depth_output(const model::HeavePitchModel& m,
                                                       OutputRedefinition& out) noexcept;

/// c (sI − A)⁻¹ b at s (for checks and plots).
[[nodiscard]] std::complex<double> transfer_at(const model::HeavePitchMatrix& a, const model::HeavePitchVector& b,
                                               const model::HeavePitchRow& c, std::complex<double> s) noexcept;

}  // namespace divepilot::control
