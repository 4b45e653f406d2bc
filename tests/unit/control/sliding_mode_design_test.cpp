#include "control/smc/sliding_mode_controller.hpp"
#include "control/smc/sliding_mode_design.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;

TEST_GROUP(SlidingModeDesign){};

// Cristi1990, sec. VI: U0 = 6 ft/s, q' = -0.7 q - 0.03 theta - 0.035 delta, poles (0, -0.25, -0.27)
// give delta = -5.1429 q + 1.0714 theta (eq. 40) and s ~ [1, 0.52, -0.01125]. By hand:
// k1 = (0.52 - 0.7)/(-0.035) = 5.142857, k2 = (0.0675 - 0.03)/(-0.035) = -1.071429, k3 = 0.
TEST(SlidingModeDesign, ReproducesCristi1990SectionVI) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode({0.7, 0.03, -0.035, 6.0}, {0.0, -0.25, -0.27}, d).ok());
  DOUBLES_EQUAL(-5.1429, -d.k(0), 5e-5);  // coefficient of q in delta
  DOUBLES_EQUAL(1.0714, -d.k(1), 5e-5);   // coefficient of theta
  DOUBLES_EQUAL(0.0, d.k(2), 1e-12);
  DOUBLES_EQUAL(1.0, d.s(0), 0.0);
  DOUBLES_EQUAL(0.52, d.s(1), 5e-5);
  DOUBLES_EQUAL(-0.01125, d.s(2), 5e-8);
  DOUBLES_EQUAL(-0.035, d.s_t_b, 1e-15);
}

TEST(SlidingModeDesign, MissingZeroPoleIsRejected) {
  SlidingModeDesign d;
  const auto st = design_sliding_mode({0.7, 0.03, -0.035, 6.0}, {-0.1, -0.25, -0.27}, d);
  CHECK(st.code == core::DesignError::no_pole_at_zero);
}

TEST(SlidingModeDesign, ZeroPlaneEffectivenessIsNotControllable) {
  SlidingModeDesign d;
  const auto st = design_sliding_mode({0.7, 0.03, 0.0, 6.0}, {0.0, -0.25, -0.27}, d);
  CHECK(st.code == core::DesignError::not_controllable);
}

TEST(SlidingModeDesign, ControlLawIsEquation40) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode({0.7, 0.03, -0.035, 6.0}, {0.0, -0.25, -0.27}, d).ok());
  SlidingModeController smc(d, {4.0, 0.4, 10.0});
  // Inside the boundary layer: delta = -5.142857 q + 1.071429 theta + 4 sigma / 0.4.
  const model::StateVector x(0.01, -0.02, 3.0);
  const double sigma = 0.01 + 0.52 * -0.02 - 0.01125 * 3.0;
  const double want = -5.142857142857 * 0.01 + 1.071428571429 * -0.02 + 4.0 * sigma / 0.4;
  DOUBLES_EQUAL(want, smc.step(x), 1e-9);
  DOUBLES_EQUAL(sigma, smc.sigma(), 1e-12);
}

TEST(SlidingModeDesign, SwitchingTermReducesSigmaOnTheNominalModel) {
  // sigma' = s^T (A x + b delta) = -eta^2 satsgn(sigma/phi): outside the layer sigma' = -kn |s^T b|.
  SlidingModeDesign d;
  const model::DivePlaneModel m{0.7, 0.03, -0.035, 6.0};
  CHECK(design_sliding_mode(m, {0.0, -0.25, -0.27}, d).ok());
  SlidingModeController smc(d, {4.0, 0.4, 10.0});
  const model::StateVector x(0.0, 0.0, -100.0);  // 100 ft above the commanded depth
  const double delta = smc.step(x);
  const double sigma_dot = d.s.dot(m.derivative(x, delta));
  DOUBLES_EQUAL(-4.0 * 0.035, sigma_dot, 1e-12);
}

TEST(SlidingModeDesign, PlaneAngleIsLimited) {
  SlidingModeDesign d;
  CHECK(design_sliding_mode({0.7, 0.03, -0.035, 6.0}, {0.0, -0.25, -0.27}, d).ok());
  SlidingModeController smc(d, {4.0, 0.4, 0.4});
  DOUBLES_EQUAL(0.4, smc.step(model::StateVector(0.0, 0.0, -100.0)), 0.0);
  CHECK(smc.limited());
}
