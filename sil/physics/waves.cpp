#include "physics/waves.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "physics/random.hpp"

// Strip theory for a submerged slender hull in linear deep-water waves
// ---------------------------------------------------------------------
// Wave component i, travelling at angle β to the vehicle's track x (earth frame, z down):
//   elevation  η = a cos φ,   φ = k x cos β − ω t + ε,   k = ω²/g,
//   orbital velocity at depth ζ:  v_h = a ω e^{−kζ} cos φ (along the travel), v_z = −a ω e^{−kζ} sin φ,
//   its acceleration:             a_h = a ω² e^{−kζ} sin φ,                  a_z =  a ω² e^{−kζ} cos φ.
// In the vehicle's vertical plane only the cos β part of v_h, a_h acts (the rest is sway).
// A section at body station ξ sits at x_s = x + ξ cos θ, ζ_s = z − ξ sin θ; its normal (body z)
// in earth axes is (sin θ, cos θ), so the normal fluid acceleration is a_n = a_x sin θ + a_z cos θ.
// The force per metre on the section is the Froude-Krylov term ρS·a_n (the undisturbed pressure
// gradient of linear waves is −ρ Dv/Dt, integrated over the section) plus the added-mass term
// m_a·a_n of the accelerating flow (G. I. Taylor 1928; Newman, Marine Hydrodynamics, 1977, ch. 4):
//   Z = ∫ (ρS + m_a) a_n dξ,   M = −∫ ξ (ρS + m_a) a_n dξ      (M = z F_x − x F_z about the CB).
// The cross-flow of the orbital velocity enters through the hull's own lift and drag terms: the
// hull-mean orbital velocity is passed as water velocity, so Zuw·u_r·w_r, Zww·w_r|w_r| etc. see it.
// We take ρS + m_a uniform over −L/2..L/2 with total (B/g − Zẇ): it reproduces the heave
// excitation (ρ∇ + A33)·a of a hull short against the wave, and the pitch moment of the gradient
// along it; a tapered profile would add the small Mẇ-type asymmetry, which we neglect.
// With c = (ρS + m_a), E₀ = e^{−kz + iφ₀}, s = k (sin θ + i cos β cos θ) and
//   a_n(ξ) = a ω² Re[(cos θ − i cos β sin θ) E₀ e^{sξ}],
// the integrals are closed-form: I₀ = ∫e^{sξ}dξ = 2 sinh(sL/2)/s, I₁ = ∫ξ e^{sξ}dξ = (L cosh(sL/2) − I₀)/s,
// evaluated by their Taylor series in sL/2 (finite as s → 0; see hull series below) and in closed
// form for waves so short that the series would need more than 24 terms. The depth attenuation e^{−kz}
// is exactly the |E₀| factor. The encounter frequency ω_e = ω − k U cos β appears by itself
// because φ is evaluated at the moving x.

namespace divepilot::sil {
namespace {

constexpr double kG = 9.81;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kInvTwoPi = 1.0 / kTwoPi;
using cplx = std::complex<double>;

// The hull integrals need sinh(x)/x and (cosh x − sinh(x)/x)/x² at x = (kL/2)·d, where
// d = sin θ + i cos β cos θ (|d| ≤ 1) is the same for every component. Their series
//   sinh(x)/x = Σ x^{2n}/(2n+1)!,   (cosh x − sinh(x)/x)/x² = Σ x^{2n}·2(n+1)/(2n+3)!
// therefore become Σ [c_n (kL/2)^{2n}] (d²)^n: real coefficients fixed per component at load and
// powers of d² computed once per call, so a component costs a few multiply-adds, not a complex
// power series. Terms are kept until the next is below 1e-17 of the first at |d| = 1.
double sinhc_coefficient(int n) {
  double c = 1.0;
  for (int j = 1; j <= n; ++j) c /= (2.0 * j) * (2.0 * j + 1.0);
  return c;
}
double coshc_coefficient(int n) {
  double f = 1.0;  // 1/(2n+3)!
  for (int j = 2; j <= 2 * n + 3; ++j) f /= j;
  return 2.0 * (n + 1.0) * f;
}

}  // namespace

double pierson_moskowitz_density(double omega, double hs) noexcept {
  if (omega <= 0.0 || hs <= 0.0) return 0.0;
  const double w4 = omega * omega * omega * omega;
  return 8.1e-3 * kG * kG / (w4 * omega) * std::exp(-3.11 / (hs * hs * w4));
}

WaveField::WaveField(const WaveConfig& config, const WaveHull& hull)
    : hull_(hull), cos_beta_(std::cos(config.encounter_angle_rad)) {
  Random rng(config.seed);
  if (config.kind == WaveConfig::Kind::regular) {
    const double w = config.frequency_rad_s;
    components_.push_back({config.amplitude_m, w, w * w / kG, 2.0 * std::numbers::pi * rng.uniform()});
  } else if (config.kind == WaveConfig::Kind::pierson_moskowitz && config.significant_height_m > 0.0) {
    // The cumulative PM energy is m0·exp(−B/ω⁴), B = 3.11/Hs². The band keeps 0.1 %..99.5 % of it;
    // log-spaced bins (midpoint frequencies) have irrational frequency ratios, so the record does
    // not repeat every 2π/Δω as an equally spaced set would.
    const double hs = config.significant_height_m;
    const double B = 3.11 / (hs * hs);
    const double w_lo = std::pow(B / -std::log(0.001), 0.25);
    const double w_hi = std::pow(B / -std::log(0.995), 0.25);
    const int n = config.components;
    const double r = std::pow(w_hi / w_lo, 1.0 / n);
    for (int i = 0; i < n; ++i) {
      const double lo = w_lo * std::pow(r, i);
      const double hi = lo * r;
      const double w = std::sqrt(lo * hi);
      const double a = std::sqrt(2.0 * pierson_moskowitz_density(w, hs) * (hi - lo));
      components_.push_back({a, w, w * w / kG, 2.0 * std::numbers::pi * rng.uniform()});
    }
  }
  for (const auto& c : components_) {
    max_wavenumber_ = std::max(max_wavenumber_, c.wavenumber_rad_m);
    max_frequency_ = std::max(max_frequency_, c.frequency_rad_s);
  }
  const std::size_t N = components_.size();
  sinhc_.assign(N * kSeriesTerms, 0.0);
  coshc_.assign(N * kSeriesTerms, 0.0);
  closed_form_.assign(N, 1);
  for (std::size_t i = 0; i < N; ++i) {
    const double x2 = std::pow(components_[i].wavenumber_rad_m * hull_.length_m / 2.0, 2);
    double p = 1.0;
    for (std::size_t n = 0; n < kSeriesTerms; ++n, p *= x2) {
      const double sc = sinhc_coefficient(static_cast<int>(n)) * p;
      const double cc = coshc_coefficient(static_cast<int>(n)) * p;
      sinhc_[n * N + i] = sc;
      coshc_[n * N + i] = cc;
      if (sc < 1e-17 && cc < 1e-17 / 3.0) {
        closed_form_[i] = 0;
        series_terms_ = std::max(series_terms_, n + 1);
        break;
      }
    }
    if (closed_form_[i] != 0) {  // the series would not converge in kSeriesTerms: not used
      for (std::size_t n = 0; n < kSeriesTerms; ++n) sinhc_[n * N + i] = coshc_[n * N + i] = 0.0;
    }
  }
}

double WaveField::elevation_m(double x, double t) const noexcept {
  double eta = 0.0;
  for (const auto& c : components_) {
    eta += c.amplitude_m * std::cos(c.wavenumber_rad_m * x * cos_beta_ - c.frequency_rad_s * t + c.phase_rad);
  }
  return eta;
}

double WaveField::component_variance_m2() const noexcept {
  double v = 0.0;
  for (const auto& c : components_) v += 0.5 * c.amplitude_m * c.amplitude_m;
  return v;
}

std::complex<double> WaveField::exact_e0(const WaveComponent& c, double t, double x, double z) const noexcept {
  const double k = c.wavenumber_rad_m;
  // Reduced to [−π, π] first: sin/cos of a long run's ωt (10⁴ rad) is twice as slow as of the
  // reduced angle, and the reduction loses nothing the double phase had not already lost.
  double phase = k * x * cos_beta_ - c.frequency_rad_s * t + c.phase_rad;
  phase -= kTwoPi * std::nearbyint(phase * kInvTwoPi);
  return std::exp(-k * z) * cplx(std::cos(phase), std::sin(phase));
}

WaveLoads WaveField::loads(double t, double x, double z, double theta, double x_rate, double z_rate) const noexcept {
  if (components_.empty()) return {};
  std::array<cplx, kMaxComponents> e0;
  for (std::size_t i = 0; i < components_.size(); ++i) e0[i] = exact_e0(components_[i], t, x, z);
  return sum_loads(e0.data(), theta, x_rate, z_rate);
}

WaveLoads WaveField::loads(WavePhasors& cache, double t, double x, double z, double theta, double x_rate,
                           double z_rate) const noexcept {
  if (components_.empty()) return {};
  const double dt = t - cache.t, dx = x - cache.x, dz = z - cache.z;
  // e^{c}, c = −kΔz + iθ_step, by Taylor series: with |Re c| ≤ 0.05 and |Im c| ≤ 0.2 the first
  // dropped terms are 0.05⁷/7! = 1.6e-13·… and 0.2¹¹/11! = 5e-16, below the resync drift bound.
  const bool small = std::abs(max_wavenumber_ * dz) <= 0.05 &&
                     max_frequency_ * std::abs(dt) + max_wavenumber_ * std::abs(cos_beta_ * dx) <= 0.2;
  if (cache.since_sync < 0 || cache.since_sync >= 250 || !small) {
    for (std::size_t i = 0; i < components_.size(); ++i) cache.e0[i] = exact_e0(components_[i], t, x, z);
    cache.since_sync = 0;
  } else {
    for (std::size_t i = 0; i < components_.size(); ++i) {
      const WaveComponent& c = components_[i];
      const double a = -c.wavenumber_rad_m * dz;
      const double y = c.wavenumber_rad_m * cos_beta_ * dx - c.frequency_rad_s * dt;
      const double y2 = y * y;
      const double ea = 1.0 + a * (1.0 + a * (0.5 + a * (1.0 / 6 + a * (1.0 / 24 + a * (1.0 / 120 + a * (1.0 / 720 + a / 5040))))));
      const double sy = y * (1.0 - y2 * (1.0 / 6 - y2 * (1.0 / 120 - y2 * (1.0 / 5040 - y2 * (1.0 / 362880 - y2 / 39916800)))));
      const double cy = 1.0 - y2 * (0.5 - y2 * (1.0 / 24 - y2 * (1.0 / 720 - y2 * (1.0 / 40320 - y2 * (1.0 / 3628800 - y2 / 479001600)))));
      cache.e0[i] *= cplx(ea * cy, ea * sy);
    }
    ++cache.since_sync;
  }
  cache.t = t;
  cache.x = x;
  cache.z = z;
  return sum_loads(cache.e0.data(), theta, x_rate, z_rate);
}

WaveLoads WaveField::sum_loads(const cplx* e0, double theta, double x_rate, double z_rate) const noexcept {
  WaveLoads out;
  if (hull_.length_m <= 0.0) return out;  // no hull (the linear model): elevation only
  const double ct = std::cos(theta);
  const double st = std::sin(theta);
  const double L = hull_.length_m;
  const double half = 0.5 * L;
  const cplx accel_dir(ct, -cos_beta_ * st);  // a_n = aω² Re[accel_dir · E]
  // Powers of d² shared by every component's hull series.
  const cplx d(st, cos_beta_ * ct);
  const cplx d2 = d * d;
  // The series for every component at once, term by term: independent multiply-adds across
  // components instead of one dependent chain per component (the loop vectorises).
  const std::size_t N = components_.size();
  std::array<double, kMaxComponents> sr, si, cr, ci;  // only the first N are used: not zeroed beyond
  std::fill_n(sr.begin(), N, 0.0);
  std::fill_n(si.begin(), N, 0.0);
  std::fill_n(cr.begin(), N, 0.0);
  std::fill_n(ci.begin(), N, 0.0);
  cplx p = 1.0;
  for (std::size_t n = 0; n < series_terms_; ++n, p *= d2) {
    const double* sc = &sinhc_[n * N];
    const double* cc = &coshc_[n * N];
    const double pr = p.real(), pi = p.imag();
    for (std::size_t i = 0; i < N; ++i) {
      sr[i] += sc[i] * pr;
      si[i] += sc[i] * pi;
      cr[i] += cc[i] * pr;
      ci[i] += cc[i] * pi;
    }
  }
  // Σ aω²·E₀I₀ and Σ aω²·E₀I₁ (heave, pitch), Σ aω·E₀I₀ (hull-mean velocity) and their rates;
  // the common factors (accel_dir, cos β, the sectional mass) are applied once after the sum.
  cplx SP = 0.0, SQ = 0.0, SV = 0.0, dSP = 0.0, dSQ = 0.0, dSV = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    const WaveComponent& c = components_[i];
    const double k = c.wavenumber_rad_m;
    const double w = c.frequency_rad_s;
    const cplx s = k * d;
    cplx sinhc(sr[i], si[i]), coshc(cr[i], ci[i]);
    if (closed_form_[i] != 0) {  // a wave much shorter than the hull (x is far from 0 here)
      const cplx x = s * half;
      sinhc = std::sinh(x) / x;
      coshc = (std::cosh(x) - sinhc) / (x * x);
    }
    const cplx I0 = L * sinhc;                      // 2 sinh(sL/2)/s
    const cplx I1 = s * (half * half * L) * coshc;  // (L cosh(sL/2) − I0)/s
    const cplx P = e0[i] * I0;
    const cplx Q = e0[i] * I1;
    // d/dt of E₀ along the track is E₀·g: −k ż (depth) + i(k ẋ cos β − ω) (−ω_e for a steady run).
    const cplx g(-k * z_rate, k * x_rate * cos_beta_ - w);
    const cplx dP = P * g;
    const double aw = c.amplitude_m * w;
    const double aw2 = aw * w;
    SP += aw2 * P;
    SQ += aw2 * Q;
    SV += aw * P;
    dSP += aw2 * dP;
    dSQ += aw2 * (Q * g);
    dSV += aw * dP;
  }
  const double cm = hull_.sectional_mass_kg_m;
  // Heave Z = Σ aω² Re[accel_dir·P], pitch M = −Σ aω² Re[accel_dir·Q]; hull-mean orbital
  // velocity in earth axes v_x = aω cos β Re[P]/L, v_z = −aω Im[P]/L.
  out.value = {cos_beta_ * SV.real() / L, -SV.imag() / L, cm * std::real(accel_dir * SP), -cm * std::real(accel_dir * SQ)};
  out.rate = {cos_beta_ * dSV.real() / L, -dSV.imag() / L, cm * std::real(accel_dir * dSP), -cm * std::real(accel_dir * dSQ)};
  return out;
}

}  // namespace divepilot::sil
