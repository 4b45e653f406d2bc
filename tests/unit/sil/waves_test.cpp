#include <algorithm>
#include <cmath>
#include <string>
#include <numbers>

#include "physics/waves.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;

namespace {

// REMUS 100 hull for the strip integral: (B/g − Zẇ)/L with B = 308 N, Zẇ = −35.5 kg, L = 1.33 m.
WaveHull remus_hull() { return WaveHull{1.33, (308.0 / 9.81 + 35.5) / 1.33}; }

WaveConfig regular(double a, double w, double beta = 0.0) {
  WaveConfig c;
  c.kind = WaveConfig::Kind::regular;
  c.amplitude_m = a;
  c.frequency_rad_s = w;
  c.encounter_angle_rad = beta;
  return c;
}

double heave_amplitude(const WaveField& f, double z, double w) {
  double peak = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * (2.0 * std::numbers::pi / w) / 2000.0;
    peak = std::max(peak, std::abs(f.loads(t, 0.0, z, 0.0, 0.0, 0.0).value.heave_force_N));
  }
  return peak;
}

}  // namespace

TEST_GROUP(Waves){};

TEST(Waves, PiersonMoskowitzIntegratesToHsSquaredOverSixteen) {
  // ∫S dω = 8.1e-3 g²/(4·3.11/Hs²) = 0.062665 Hs² (the PM constants give 1/15.96, not exactly 1/16).
  double m0 = 0.0;
  for (double w = 0.05; w < 40.0; w += 1e-4) m0 += pierson_moskowitz_density(w, 2.0) * 1e-4;
  DOUBLES_EQUAL(8.1e-3 * 9.81 * 9.81 / (4.0 * 3.11) * 4.0, m0, 1e-4);
  DOUBLES_EQUAL(4.0 / 16.0, m0, 0.005 * 4.0 / 16.0);
}

// The check: the simulated elevation's variance over a long run against Hs²/16, within
// 5 %. Hs = 1 m, 30 components, 4 h at 0.5 s. Measured 0.06234 m² against 0.0625 (−0.26 %): the
// band keeps 99.4 % of the energy and the PM constants give m0 = Hs²/15.96.
TEST(Waves, SimulatedElevationVarianceMatchesHsSquaredOverSixteen) {
  WaveConfig c;
  c.kind = WaveConfig::Kind::pierson_moskowitz;
  c.significant_height_m = 1.0;
  c.components = 30;
  c.seed = 99;
  const WaveField f(c, remus_hull());
  LONGS_EQUAL(30, f.components().size());
  double sum = 0.0, sum2 = 0.0;
  const int n = 28800;
  for (int k = 0; k < n; ++k) {
    const double e = f.elevation_m(0.0, k * 0.5);
    sum += e;
    sum2 += e * e;
  }
  const double var = sum2 / n - (sum / n) * (sum / n);
  DOUBLES_EQUAL(1.0 / 16.0, var, 0.05 / 16.0);
  DOUBLES_EQUAL(1.0 / 16.0, f.component_variance_m2(), 0.01 / 16.0);
}

// Regular wave a = 0.5 m, ω = 1 rad/s (k = 0.10194 /m), level hull at rest, β = 0:
// Z = (B/g − Zẇ)·aω²·e^{−kz}·sin(kL/2)/(kL/2) = 66.897·0.5·e^{−kz}·0.99923.
TEST(Waves, RegularWaveHeaveForceIsFroudeKrylovPlusAddedMassAndFallsAsExpMinusKz) {
  const WaveField f(regular(0.5, 1.0), remus_hull());
  const double k = 1.0 / 9.81;
  const double kl2 = k * 1.33 / 2.0;
  const double at5 = heave_amplitude(f, 5.0, 1.0);
  const double at10 = heave_amplitude(f, 10.0, 1.0);
  DOUBLES_EQUAL((308.0 / 9.81 + 35.5) * 0.5 * std::exp(-5.0 * k) * std::sin(kl2) / kl2, at5, 1e-4);
  DOUBLES_EQUAL(20.08, at5, 0.01);
  DOUBLES_EQUAL(std::exp(-5.0 * k), at10 / at5, 1e-5);
}

// The pitch moment of a wave short enough to vary along the hull falls by the same e^{−kΔz}.
TEST(Waves, RegularWavePitchMomentFallsAsExpMinusKz) {
  const WaveField f(regular(0.5, 3.0), remus_hull());
  const double k = 9.0 / 9.81;
  double m5 = 0.0, m8 = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double t = i * (2.0 * std::numbers::pi / 3.0) / 2000.0;
    m5 = std::max(m5, std::abs(f.loads(t, 0.0, 5.0, 0.0, 0.0, 0.0).value.pitch_moment_Nm));
    m8 = std::max(m8, std::abs(f.loads(t, 0.0, 8.0, 0.0, 0.0, 0.0).value.pitch_moment_Nm));
  }
  CHECK(m5 > 0.0);
  DOUBLES_EQUAL(std::exp(-3.0 * k), m8 / m5, 1e-4);
}

// Moving at U = 1.5 m/s in following seas the heave force comes at ω_e = ω − kU = 0.84709 rad/s
// (ω = 1); in head seas at 1.15291 rad/s. Measured from zero crossings over 40 encounters.
TEST(Waves, ForcesComeAtTheEncounterFrequency) {
  for (const double beta : {0.0, std::numbers::pi}) {
    const WaveField f(regular(0.5, 1.0, beta), remus_hull());
    double last = 0.0, first_cross = -1.0, last_cross = 0.0;
    int crossings = 0;
    for (int i = 0; i < 400000; ++i) {
      const double t = i * 0.001;
      const double z = f.loads(t, 1.5 * t, 5.0, 0.0, 1.5, 0.0).value.heave_force_N;
      if (i > 0 && last < 0.0 && z >= 0.0) {
        if (first_cross < 0.0) first_cross = t;
        last_cross = t;
        ++crossings;
      }
      last = z;
    }
    const double we = 2.0 * std::numbers::pi * (crossings - 1) / (last_cross - first_cross);
    DOUBLES_EQUAL(1.0 - std::cos(beta) * 1.5 / 9.81, we, 1e-3);
  }
}

// The rate the simulator uses for its first-order hold is the time derivative of the loads.
TEST(Waves, ReportedRateIsTheTimeDerivative) {
  WaveConfig c;
  c.kind = WaveConfig::Kind::pierson_moskowitz;
  c.significant_height_m = 1.0;
  c.components = 30;
  c.encounter_angle_rad = 0.785;
  c.seed = 4;
  const WaveField f(c, remus_hull());
  const double t = 12.3, h = 1e-5, U = 1.5, x = 20.0, z = 6.0, zr = 0.1;
  const WaveLoads now = f.loads(t, x, z, 0.05, U, zr);
  const WaveLoads p = f.loads(t + h, x + U * h, z + zr * h, 0.05, U, zr);
  const WaveLoads m = f.loads(t - h, x - U * h, z - zr * h, 0.05, U, zr);
  DOUBLES_EQUAL((p.value.heave_force_N - m.value.heave_force_N) / (2 * h), now.rate.heave_force_N,
                1e-5 * std::abs(now.rate.heave_force_N) + 1e-8);
  DOUBLES_EQUAL((p.value.pitch_moment_Nm - m.value.pitch_moment_Nm) / (2 * h), now.rate.pitch_moment_Nm,
                1e-5 * std::abs(now.rate.pitch_moment_Nm) + 1e-8);
  DOUBLES_EQUAL((p.value.water_z_m_s - m.value.water_z_m_s) / (2 * h), now.rate.water_z_m_s, 1e-7);
}

// The simulator's cached phasors (advanced by a polynomial exponent each step, resynchronised
// every 250 steps) give the same loads as the exact evaluation: 60 s at 50 Hz along a diving,
// pitching run, every load within 1e-9 of its scale.
TEST(Waves, CachedPhasorsAgreeWithTheExactLoads) {
  WaveConfig c;
  c.kind = WaveConfig::Kind::pierson_moskowitz;
  c.significant_height_m = 1.0;
  c.components = 30;
  c.encounter_angle_rad = 0.785;
  c.seed = 8;
  const WaveField f(c, remus_hull());
  WavePhasors cache = f.make_phasors();
  double worst = 0.0, scale = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * 0.02, x = 1.5 * t, z = 5.0 + 0.1 * t, th = 0.1 * std::sin(0.3 * t);
    const WaveLoads a = f.loads(t, x, z, th, 1.5, 0.1);
    const WaveLoads b = f.loads(cache, t, x, z, th, 1.5, 0.1);
    scale = std::max(scale, std::abs(a.value.heave_force_N));
    worst = std::max({worst, std::abs(a.value.heave_force_N - b.value.heave_force_N),
                      std::abs(a.value.pitch_moment_Nm - b.value.pitch_moment_Nm),
                      std::abs(a.rate.heave_force_N - b.rate.heave_force_N)});
  }
  CHECK(scale > 1.0);
  CHECK_TEXT(worst < 1e-9 * scale, std::to_string(worst).c_str());
}

// The closed-form hull integrals (and their truncated series) against a brute-force strip sum of
// the section forces written out in waves.cpp's derivation: Simpson's rule over 2000 stations of
// a_n(ξ) = Σ aω² e^{−kζ_s} (cos β sin φ_s sin θ + cos φ_s cos θ), x_s = x + ξ cos θ,
// ζ_s = z − ξ sin θ. Short steep waves (Hs 2 m reaches k L/2 ≈ 2.7) in following, quartering and
// head seas, pitched 0.3 rad: heave force and pitch moment within 1e-9 of their scale.
TEST(Waves, HullIntegralsMatchABruteForceStripSum) {
  for (const double beta : {0.0, 0.785, 2.4, std::numbers::pi}) {
    WaveConfig c;
    c.kind = WaveConfig::Kind::pierson_moskowitz;
    c.significant_height_m = 2.0;
    c.components = 30;
    c.encounter_angle_rad = beta;
    c.seed = 3;
    const WaveHull hull = remus_hull();
    const WaveField f(c, hull);
    for (const double th : {-0.3, 0.0, 0.12}) {
      const double t = 7.3, x = 2.1, z = 4.0;
      const WaveLoads l = f.loads(t, x, z, th, 0.0, 0.0);
      const int n = 2000;
      const double L = hull.length_m, h = L / n;
      double Z = 0.0, M = 0.0, scale = 0.0;
      for (int i = 0; i <= n; ++i) {
        const double xi = -0.5 * L + i * h;
        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
        double an = 0.0;
        for (const WaveComponent& wc : f.components()) {
          const double xs = x + xi * std::cos(th), zs = z - xi * std::sin(th);
          const double phi = wc.wavenumber_rad_m * xs * std::cos(beta) - wc.frequency_rad_s * t + wc.phase_rad;
          const double g = wc.amplitude_m * wc.frequency_rad_s * wc.frequency_rad_s * std::exp(-wc.wavenumber_rad_m * zs);
          an += g * (std::cos(beta) * std::sin(phi) * std::sin(th) + std::cos(phi) * std::cos(th));
          scale = std::max(scale, g * L * hull.sectional_mass_kg_m);
        }
        Z += w * an;
        M -= w * xi * an;
      }
      Z *= hull.sectional_mass_kg_m * h / 3.0;
      M *= hull.sectional_mass_kg_m * h / 3.0;
      const std::string where = "beta " + std::to_string(beta) + " theta " + std::to_string(th);
      DOUBLES_EQUAL_TEXT(Z, l.value.heave_force_N, 1e-9 * scale, where.c_str());
      DOUBLES_EQUAL_TEXT(M, l.value.pitch_moment_Nm, 1e-9 * scale * L, where.c_str());
    }
  }
}
