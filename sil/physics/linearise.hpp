#pragma once
// Jacobian linearisation of the nonlinear vehicle about straight, level flight at speed U, for
// controller design from the same vehicle file the simulator flies.

#include <complex>
#include <string>
#include <vector>

#include "physics/linear_vehicle.hpp"
#include "physics/remus100_vehicle.hpp"

namespace divepilot::sil {

// Cristi1990's design model q̇ = −a1 q − a2 θ + b δ, ż = −U0 θ (controller configs use these names).
struct ReducedPitchModel {
  double a1 = 0.0;
  double a2 = 0.0;
  double b = 0.0;
  double speed_m_s = 0.0;
};

struct Linearisation {
  LinearModelMatrices model;                       // A, b on [w, q, θ, z], u held at U
  std::vector<std::complex<double>> eigenvalues;   // of A, sorted by real part
  std::vector<std::complex<double>> depth_zeros;   // of z/δ = c(sI − A)⁻¹b, sorted by real part
  double depth_gain = 0.0;                         // leading numerator coefficient of z/δ
  ReducedPitchModel pitch;                         // pitch row alone, heave dropped
  // The linearisation point: level flight (ż = 0, q = 0) at u = U, trimmed in pitch and plane so
  // that ẇ = q̇ = 0. With W = B and x_G = 0 that is θ = w = δ = 0. If no trim exists within
  // |δ| ≤ 0.5 rad, |θ| ≤ 0.5 rad, the point stays at θ = w = δ = 0 and trimmed is false.
  bool trimmed = true;
  double trim_pitch_rad = 0.0;
  double trim_heave_m_s = 0.0;
  double trim_plane_rad = 0.0;
  // ẇ, q̇ left at the linearisation point (0 when trimmed): a constant disturbance the design
  // model does not contain.
  double trim_heave_accel_m_s2 = 0.0;
  double trim_pitch_accel_rad_s2 = 0.0;
};

// Central-difference Jacobian (step 1e-7 in each state and δ) of the model's own forces about the
// trimmed level-flight point at u = U (surge held: the 2×2 heave/pitch mass block is used), the
// shaft speed balancing axial drag at U.
[[nodiscard]] Linearisation linearise(const Remus100Vehicle& vehicle, double speed_m_s);

// The same numbers for a linear model (its own A, b; the reduced model read from its pitch row).
[[nodiscard]] Linearisation analyse_linear_model(const LinearModelMatrices& model);

// Entry point for divepilot-design --vehicle FILE --speed U: loads the vehicle file (remus100 or
// linear) and linearises it. Throws ConfigError (file, key, value, range) on a bad file, or when
// a linear model is asked for a speed other than its own speed_m_s.
[[nodiscard]] Linearisation linearise_vehicle_file(const std::string& path, double speed_m_s);

// Human-readable text and JSON renderings of the same numbers (for divepilot-design).
[[nodiscard]] std::string format_linearisation_text(const Linearisation& lin);
[[nodiscard]] std::string format_linearisation_json(const Linearisation& lin);

// Roots of c0 + c1 s + ... + cn s^n (coefficients low order first, cn ≠ 0), sorted by real part.
[[nodiscard]] std::vector<std::complex<double>> polynomial_roots(const std::vector<double>& coeffs);

}  // namespace divepilot::sil
