#pragma once
// Long-crested linear deep-water waves (Pierson-Moskowitz spectrum or one regular component) and
// the heave force, pitch moment and hull-mean orbital velocity they put on a submerged slender
// hull. The strip-theory derivation is in waves.cpp.

#include <array>
#include <complex>
#include <cstdint>
#include <vector>

#include "physics/vehicle_state.hpp"

namespace divepilot::sil {

struct WaveConfig {
  enum class Kind { none, pierson_moskowitz, regular };
  Kind kind = Kind::none;
  double significant_height_m = 0.0;   // Hs (Pierson-Moskowitz)
  int components = 30;                 // N (Pierson-Moskowitz), 1..200
  double amplitude_m = 0.0;            // regular wave
  double frequency_rad_s = 0.0;        // regular wave
  double encounter_angle_rad = 0.0;    // β between the vehicle's track and the wave travel: 0 following, π head seas
  std::uint64_t seed = 0;              // random phases
};

// Hull description for the strip integral: a uniform slender body from −L/2 to +L/2 about the CB
// whose sections carry ρ·S (Froude-Krylov) + m_a (added mass) per metre.
struct WaveHull {
  double length_m = 0.0;
  double sectional_mass_kg_m = 0.0;  // (displaced mass + heave added mass) / L
};

struct WaveComponent {
  double amplitude_m;
  double frequency_rad_s;  // ω (absolute frequency)
  double wavenumber_rad_m; // k = ω²/g (deep water)
  double phase_rad;
};

// Wave loads at one instant plus their time rate at fixed pitch, so a step can hold them to first
// order (loads(t0 + τ) ≈ value + rate·τ) instead of re-evaluating every RK4 stage.
struct WaveLoads {
  EnvironmentLoads value;
  EnvironmentLoads rate;
};

// Per-simulation cache of each component's E₀ = e^{−kz + iφ}, advanced step to step by a small
// complex exponent instead of exp/sin/cos (see WaveField::loads(WavePhasors&, ...)).
struct WavePhasors {
  std::vector<std::complex<double>> e0;
  double t = 0.0, x = 0.0, z = 0.0;
  int since_sync = -1;  // < 0: no valid cache yet
};

class WaveField {
 public:
  WaveField(const WaveConfig& config, const WaveHull& hull);

  [[nodiscard]] const std::vector<WaveComponent>& components() const noexcept { return components_; }
  [[nodiscard]] bool active() const noexcept { return !components_.empty(); }

  // Surface elevation (m, up positive) at track position x and time t.
  [[nodiscard]] double elevation_m(double x_m, double t_s) const noexcept;
  // Variance of the elevation implied by the components: Σ aᵢ²/2.
  [[nodiscard]] double component_variance_m2() const noexcept;
  // Loads on the hull with its CB at (x, z), pitch θ, moving at earth-frame speed (ẋ, ż).
  [[nodiscard]] WaveLoads loads(double t_s, double x_m, double z_m, double theta_rad, double x_rate_m_s,
                                double z_rate_m_s) const noexcept;
  // The same loads for a caller that advances (t, x, z) in small steps: E₀ is updated by
  // e^{−kΔz + i(k cos β Δx − ω Δt)} (a polynomial, no libm) and recomputed exactly every
  // 250 calls or when a step is too large, so it agrees with loads() to ~1e-12 relative.
  [[nodiscard]] WavePhasors make_phasors() const { return WavePhasors{std::vector<std::complex<double>>(components_.size()), 0, 0, 0, -1}; }
  [[nodiscard]] WaveLoads loads(WavePhasors& cache, double t_s, double x_m, double z_m, double theta_rad,
                                double x_rate_m_s, double z_rate_m_s) const noexcept;

  static constexpr int kMaxComponents = 200;

 static constexpr int kSeriesTerms = 24;

 private:
  // The hull-integral series in powers of d² (see waves.cpp), stored term-major: coefficient
  // c_n·(k_i L/2)^{2n} of sinh(x)/x at [n·N + i] and of (cosh x − sinh(x)/x)/x² likewise, zero
  // past the terms component i needs, so one loop over i per term runs every component at once.
  std::vector<double> sinhc_;
  std::vector<double> coshc_;
  std::vector<unsigned char> closed_form_;  // |kL/2| too large for the series: use sinh/cosh
  std::size_t series_terms_ = 0;            // the most terms any component needs

  [[nodiscard]] WaveLoads sum_loads(const std::complex<double>* e0, double theta, double x_rate,
                                    double z_rate) const noexcept;
  [[nodiscard]] std::complex<double> exact_e0(const WaveComponent& c, double t, double x, double z) const noexcept;

  std::vector<WaveComponent> components_;
  double max_wavenumber_ = 0.0;
  double max_frequency_ = 0.0;
  WaveHull hull_;
  double cos_beta_;
};

// Pierson-Moskowitz S(ω) = 8.1e-3 g²/ω⁵ · exp(−3.11/(Hs² ω⁴)) (m²·s/rad).
[[nodiscard]] double pierson_moskowitz_density(double omega_rad_s, double hs_m) noexcept;

}  // namespace divepilot::sil
