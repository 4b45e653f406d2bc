#include <cmath>
#include <complex>

#include "model/arx_model.hpp"
#include "model/dive_plane_model.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::model;

TEST_GROUP(ArxModel){};

// Cristi1990, Table I. The poles follow from z^2 - a1 z - a2 = 0. The table's a1, a2 are printed to
// three decimals and its poles were evidently computed from unrounded values: from the printed
// coefficients we get 0.9691/0.6439 (table 0.967/0.645) and 0.961 +- 0.0669i (table 0.961 +-
// 0.07i, 0.072i in the paper's text). The tolerances below (3e-3 real, 6e-3 imaginary) are the
// effect of a +-5e-4 rounding of a1 and a2 on these roots; 300 rpm reproduces to 1e-12.
TEST(ArxModel, TableIPolesAt500Rpm) {
  const ArxPoles p = arx_poles({1.613, -0.624, -0.0024, 0.0402});
  CHECK(!p.complex_pair);
  DOUBLES_EQUAL(0.967, p.p1.real(), 3e-3);
  DOUBLES_EQUAL(0.645, p.p2.real(), 3e-3);
  DOUBLES_EQUAL(1.613, (p.p1 + p.p2).real(), 1e-12);   // exact: sum and product of the roots
  DOUBLES_EQUAL(0.624, (p.p1 * p.p2).real(), 1e-12);
}

TEST(ArxModel, TableIPolesAt300Rpm) {
  const ArxPoles p = arx_poles({1.745, -0.756, -0.001, -0.016});
  CHECK(!p.complex_pair);
  DOUBLES_EQUAL(0.945, p.p1.real(), 1e-12);
  DOUBLES_EQUAL(0.800, p.p2.real(), 1e-12);
}

TEST(ArxModel, TableIPolesAt100RpmAreAComplexPair) {
  const ArxPoles p = arx_poles({1.922, -0.928, -0.0006, -0.0023});
  CHECK(p.complex_pair);
  DOUBLES_EQUAL(0.961, p.p1.real(), 1e-12);
  DOUBLES_EQUAL(0.07, p.p1.imag(), 6e-3);
  DOUBLES_EQUAL(0.5 * std::sqrt(4 * 0.928 - 1.922 * 1.922), p.p1.imag(), 1e-12);
  DOUBLES_EQUAL(-p.p1.imag(), p.p2.imag(), 0.0);
}

TEST(ArxModel, ZeroOfNumerator) {
  // 300 rpm: B(z) = -0.001 z - 0.016, zero at -16 (table prints z + 15.9).
  DOUBLES_EQUAL(-16.0, arx_zero({1.745, -0.756, -0.001, -0.016}), 1e-12);
}

TEST(ArxModel, ContinuousToArxIsTheZohEquivalent) {
  // q/delta = b s / (s^2 + 0.7 s + 0.03): poles s = (-0.7 +- sqrt(0.37))/2.
  const DivePlaneModel m{0.7, 0.03, -0.035, 6.0};
  const double t = 0.1;
  ArxModel arx;
  CHECK(continuous_to_arx(m, t, arx).ok());
  const double s1 = 0.5 * (-0.7 + std::sqrt(0.37)), s2 = 0.5 * (-0.7 - std::sqrt(0.37));
  DOUBLES_EQUAL(std::exp(s1 * t) + std::exp(s2 * t), arx.a1, 1e-14);
  DOUBLES_EQUAL(-std::exp((s1 + s2) * t), arx.a2, 1e-14);
  DOUBLES_EQUAL(-0.035 * (std::exp(s1 * t) - std::exp(s2 * t)) / (s1 - s2), arx.b1, 1e-15);
  DOUBLES_EQUAL(-arx.b1, arx.b2, 0.0);
}

TEST(ArxModel, RoundTripRealPoles) {
  const DivePlaneModel m{0.7, 0.03, -0.035, 6.0};
  ArxModel arx;
  CHECK(continuous_to_arx(m, 0.02, arx).ok());
  ContinuousFromArx back;
  CHECK(arx_to_continuous(arx, 0.02, 6.0, back).ok());
  DOUBLES_EQUAL(0.7, back.model.a1, 1e-9);
  DOUBLES_EQUAL(0.03, back.model.a2, 1e-9);
  DOUBLES_EQUAL(-0.035, back.model.b, 1e-11);
  DOUBLES_EQUAL(0.0, back.structural_residual, 1e-16);
}

TEST(ArxModel, RoundTripComplexPoles) {
  const DivePlaneModel m{0.4, 0.5, -0.05, 6.0};  // s = -0.2 +- 0.678i
  ArxModel arx;
  CHECK(continuous_to_arx(m, 0.1, arx).ok());
  CHECK(arx_poles(arx).complex_pair);
  ContinuousFromArx back;
  CHECK(arx_to_continuous(arx, 0.1, 6.0, back).ok());
  DOUBLES_EQUAL(0.4, back.model.a1, 1e-12);
  DOUBLES_EQUAL(0.5, back.model.a2, 1e-12);
  DOUBLES_EQUAL(-0.05, back.model.b, 1e-13);
}

TEST(ArxModel, LowFrequencySlopeMatchesToSecondOrder) {
  // The gain mapping matches the low-frequency slope: K T / A(1) = b / a2c (1 + O((sT)^2)).
  const DivePlaneModel m{0.7, 0.03, -0.035, 6.0};
  const double t = 0.05;
  ArxModel arx;
  CHECK(continuous_to_arx(m, t, arx).ok());
  const double slope_discrete = arx.b1 * t / (1.0 - arx.a1 - arx.a2);
  const double slope_continuous = m.b / m.a2;
  const double s_fast = 0.5 * (0.7 + std::sqrt(0.37));
  CHECK(std::abs(slope_discrete / slope_continuous - 1.0) < (s_fast * t) * (s_fast * t));
}

TEST(ArxModel, NegativeRealPoleHasNoContinuousEquivalent) {
  ContinuousFromArx out;
  const auto st = arx_to_continuous({-0.5, 0.1, 0.01, -0.01}, 0.1, 6.0, out);
  CHECK(st.code == divepilot::core::DesignError::unstable_model);
}

TEST(ArxModel, ModelMatricesFollowCristi1990Equation2) {
  const DivePlaneModel m{0.7, 0.03, -0.035, 6.0};
  const StateMatrix a = m.a_matrix();
  DOUBLES_EQUAL(-0.7, a(0, 0), 0.0);
  DOUBLES_EQUAL(-0.03, a(0, 1), 0.0);
  DOUBLES_EQUAL(1.0, a(1, 0), 0.0);
  DOUBLES_EQUAL(-6.0, a(2, 1), 0.0);
  DOUBLES_EQUAL(-0.035, m.b_vector()(0), 0.0);
}
