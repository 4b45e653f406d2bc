#include <algorithm>
#include <cmath>
#include <complex>

#include "physics/toml_reader.hpp"
#include "physics/linear_vehicle.hpp"
#include "physics/linearise.hpp"
#include "physics/rk4.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;
using namespace divepilot::sil::test;

TEST_GROUP(Linearise){};

// Reference figures, computed by hand from the Prestero set: eigenvalues −2.18, 0.434 ± 0.168i, 0.
// Our figures: −2.1809, 0.4342 ± 0.1682i, 0 (the full 2×2 heave/pitch mass matrix, Zq̇ = Mẇ = −1.93).
TEST(Linearise, EigenvaluesAtOnePointFiveFourMatchTheHandComputation) {
  const Linearisation lin = linearise(Remus100Vehicle(neutral_remus100()), 1.54);
  LONGS_EQUAL(4, lin.eigenvalues.size());
  DOUBLES_EQUAL(-2.1809, lin.eigenvalues[0].real(), 5e-4);
  DOUBLES_EQUAL(0.0, lin.eigenvalues[0].imag(), 1e-9);
  DOUBLES_EQUAL(0.0, lin.eigenvalues[1].real(), 1e-7);
  DOUBLES_EQUAL(0.4342, lin.eigenvalues[2].real(), 5e-4);
  DOUBLES_EQUAL(0.1682, std::abs(lin.eigenvalues[2].imag()), 5e-4);
  DOUBLES_EQUAL(0.4342, lin.eigenvalues[3].real(), 5e-4);
}

// The Munk moment: ∂q̇/∂w > 0 (A(q, w) = M⁻¹ row of Muw·U = +24·1.54 = 37 N·s/m).
TEST(Linearise, MunkMomentMakesPitchOpenLoopUnstable) {
  const Linearisation lin = linearise(Remus100Vehicle(neutral_remus100()), 1.54);
  CHECK(lin.model.A(1, 0) > 4.0);
  CHECK(lin.eigenvalues[3].real() > 0.4);
}

// z/δ has a right-half-plane zero near +6.75 and one near −1.97 (by hand); ours +6.7513, −1.9682.
TEST(Linearise, DepthFromPlaneHasZerosAtPlusSixPointSevenFiveAndMinusOnePointNineSeven) {
  const Linearisation lin = linearise(Remus100Vehicle(neutral_remus100()), 1.54);
  LONGS_EQUAL(2, lin.depth_zeros.size());
  DOUBLES_EQUAL(-1.9682, lin.depth_zeros[0].real(), 5e-4);
  DOUBLES_EQUAL(6.7513, lin.depth_zeros[1].real(), 5e-4);
  DOUBLES_EQUAL(0.0, lin.depth_zeros[0].imag(), 1e-9);
}

// The pitch row of Prestero's model at 1.54 m/s, by hand: q̇ ≈ −0.370 q − 0.704 θ − 1.751 δ, i.e.
// a1 = Muq·U/(Iyy − Mq̇) negated = 2·1.54/8.33 = 0.3697, a2 = zG·W/8.33 = 0.7035,
// b = Muuδ·U²/8.33 = −1.7510.
TEST(Linearise, ReducedPitchModelMatchesTheHandDerivedPitchRow) {
  const Linearisation lin = linearise(Remus100Vehicle(neutral_remus100()), 1.54);
  // 1e-5: the central difference of Mqq·q|q| at q = 0 is Mqq·h (h = 1e-7), not 0.
  DOUBLES_EQUAL(2.0 * 1.54 / 8.33, lin.pitch.a1, 1e-5);
  DOUBLES_EQUAL(0.0196 * 299.0 / 8.33, lin.pitch.a2, 1e-5);
  DOUBLES_EQUAL(-6.15 * 1.54 * 1.54 / 8.33, lin.pitch.b, 1e-5);
  DOUBLES_EQUAL(0.370, lin.pitch.a1, 5e-4);
  DOUBLES_EQUAL(0.704, lin.pitch.a2, 5e-4);
  DOUBLES_EQUAL(-1.751, lin.pitch.b, 5e-4);
  DOUBLES_EQUAL(1.54, lin.pitch.speed_m_s, 0.0);
}

TEST(Linearise, PolynomialRootsOfAKnownCubic) {
  const auto r = polynomial_roots({-6.0, 11.0, -6.0, 1.0});  // (s−1)(s−2)(s−3)
  DOUBLES_EQUAL(1.0, r[0].real(), 1e-9);
  DOUBLES_EQUAL(2.0, r[1].real(), 1e-9);
  DOUBLES_EQUAL(3.0, r[2].real(), 1e-9);
}

// The nonlinear truth against its own Jacobian for a 0.01° plane step from trim at 1500 rpm: every
// state's deviation agrees within 2 % of its peak over 2 s (surge free in the nonlinear model;
// measured: w 0.46 %, q 1.05 %, θ 0.47 %, z 0.24 %). "Small" has to be very small for this hull:
// the quadratic pitch damping Mqq·q|q| is 188|q| against the linear Muq·U = 3.08, i.e. 61|q| of
// it, so the worst-state error is 10 % for a 0.1° step and 35 % for 0.5° (q peaks 0.057 rad/s):
// the real vehicle is better damped than its Jacobian, which makes the linear design pessimistic.
TEST(Linearise, SmallPlaneStepResponseMatchesTheJacobianWithinTwoPercentOverTwoSeconds) {
  const Remus100Vehicle nl(neutral_remus100());
  const double n = 1500.0 * kRpmToRadS;
  const double U = n * std::sqrt(1.569759e-4 / 1.62);
  const Linearisation lin = linearise(nl, U);
  const LinearVehicle lv(lin.model);
  StateVector a = StateVector::Zero(), b = StateVector::Zero();
  a[state_index::u] = b[state_index::u] = U;
  // Deep, as the linearisation assumes (free_surface.hpp); z is compared as the change from there.
  constexpr double kDepth = 50.0;
  a[state_index::z] = kDepth;
  ActuatorOutputs act;
  act.shaft_speed_rad_s = n;
  act.plane_rad = 0.01 * 3.141592653589793 / 180.0;
  const EnvironmentLoads calm;
  const int idx[4] = {state_index::w, state_index::q, state_index::theta, state_index::z};
  double peak[4] = {0, 0, 0, 0}, err[4] = {0, 0, 0, 0};
  const double h = 0.001;
  for (int k = 0; k < 2000; ++k) {
    rk4_step(a, k * h, h, [&](double, const StateVector& x) { return nl.derivative(x, act, calm); });
    rk4_step(b, k * h, h, [&](double, const StateVector& x) { return lv.derivative(x, act, calm); });
    for (int i = 0; i < 4; ++i) {
      const double an = a[idx[i]] - (idx[i] == state_index::z ? kDepth : 0.0);
      peak[i] = std::max(peak[i], std::abs(b[idx[i]]));
      err[i] = std::max(err[i], std::abs(an - b[idx[i]]));
    }
  }
  for (int i = 0; i < 4; ++i) {
    CHECK(peak[i] > 0.0);
    CHECK_TEXT(err[i] < 0.02 * peak[i], ("state " + std::to_string(i) + " rel err " + std::to_string(err[i] / peak[i])).c_str());
  }
}

TEST(Linearise, TextAndJsonCarryTheNumbers) {
  const Linearisation lin = linearise(Remus100Vehicle(neutral_remus100()), 1.54);
  const std::string text = format_linearisation_text(lin);
  const std::string json = format_linearisation_json(lin);
  CHECK(text.find("a1 = 0.36975") != std::string::npos);
  CHECK(text.find("6.7513") != std::string::npos);
  CHECK(text.find("(trimmed)") != std::string::npos);
  CHECK(json.find("\"reduced_pitch\": {\"a1\": 0.36975") != std::string::npos);
  CHECK(json.find("\"trimmed\": true") != std::string::npos);
}

// Prestero's 9 N of positive buoyancy: level flight at 1.54 m/s needs a down plane and a
// nose-down attitude; the linearisation is taken there (ẇ = q̇ = 0 to 1e-12).
TEST(Linearise, PositivelyBuoyantVehicleIsTrimmedBeforeLinearising) {
  const Linearisation lin = linearise(Remus100Vehicle(shipped_remus100()), 1.54);
  CHECK(lin.trimmed);
  DOUBLES_EQUAL(0.0, lin.trim_heave_accel_m_s2, 1e-9);
  DOUBLES_EQUAL(0.0, lin.trim_pitch_accel_rad_s2, 1e-9);
  DOUBLES_EQUAL(1.54 * std::tan(lin.trim_pitch_rad), lin.trim_heave_m_s, 1e-12);
  CHECK(lin.trim_plane_rad != 0.0);
}

// The design tool's entry point: a vehicle file in, the same numbers out; a linear file is
// analysed as it stands (Cristi1990 nominal: a1 = 0.7, a2 = 0.03, b = −0.035, poles −0.0486, −0.6514).
TEST(Linearise, VehicleFileEntryPointHandlesBothKinds) {
  const Linearisation r = linearise_vehicle_file(sil_path("vehicles/remus100.toml"), 1.54);
  CHECK(r.trimmed);
  const Linearisation l = linearise_vehicle_file(sil_path("vehicles/cristi1990-nominal-linear.toml"), 1.8288);
  DOUBLES_EQUAL(0.7, l.pitch.a1, 1e-15);
  DOUBLES_EQUAL(0.03, l.pitch.a2, 1e-15);
  DOUBLES_EQUAL(-0.035, l.pitch.b, 1e-15);
  DOUBLES_EQUAL((-0.7 - std::sqrt(0.49 - 0.12)) / 2.0, l.eigenvalues[0].real(), 1e-9);
  DOUBLES_EQUAL((-0.7 + std::sqrt(0.49 - 0.12)) / 2.0, l.eigenvalues[1].real(), 1e-9);
  try {
    (void)linearise_vehicle_file(sil_path("vehicles/cristi1990-nominal-linear.toml"), 1.5);
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()).find(": not the speed of the linear vehicle ") != std::string::npos);
  }
}
