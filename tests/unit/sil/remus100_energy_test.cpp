#include <cmath>

#include "physics/rk4.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;
using namespace divepilot::sil::test;

TEST_GROUP(Remus100Energy){};

// With drag, propeller and fins removed and only the added-mass (Kirchhoff) parts of the lift terms
// kept (Xwq = Zẇ, Xqq = Zq̇, Zuq = −Xu̇, Muw = Xu̇ − Zẇ (Munk), Muq = −Zq̇), every remaining force is
// either conservative (hydrostatics) or does no work (rigid-body and added-mass Coriolis), so
// ½νᵀMν + V is constant, V = zG·W(1 − cos θ). Neutral buoyancy: with W ≠ B and no drag the vehicle
// would accelerate without bound and the test would measure the step size, not the physics.
TEST(Remus100Energy, MechanicalEnergyIsConservedOverSixtySeconds) {
  Remus100Parameters p = neutral_remus100();
  p.Xuu = p.Zww = p.Zqq = p.Mww = p.Mqq = 0.0;
  p.Zuuds = p.Muuds = 0.0;
  p.thrust_coeff = 0.0;
  p.Xwq = p.Zwdot;
  p.Xqq = p.Zqdot;
  p.Zuw = 0.0;
  p.Zuq = -p.Xudot;
  p.Muw = p.Xudot - p.Zwdot;
  p.Muq = -p.Zqdot;
  const Remus100Vehicle v(p);
  StateVector s;
  s << 1.5, 0.1, 0.05, 0.0, 10.0, 0.1;
  const ActuatorOutputs act;
  const EnvironmentLoads calm;
  const double e0 = v.mechanical_energy_J(s);
  double worst = 0.0;
  double excursion = 0.0;
  const double h = 0.005;
  for (int k = 0; k < 12000; ++k) {
    rk4_step(s, k * h, h, [&](double, const StateVector& x) { return v.derivative(x, act, calm); });
    worst = std::max(worst, std::abs(v.mechanical_energy_J(s) - e0));
    excursion = std::max(excursion, std::abs(s[state_index::theta] - 0.1));
  }
  // Undamped, the Munk moment swings this vehicle through large angles: the check covers them.
  CHECK(excursion > 0.5);
  // Measured: e0 = 35.76 J, worst drift 5.3e-9 J = 1.5e-10 relative (h = 5 ms RK4), θ swings 2.2 rad.
  CHECK_TEXT(worst < 1e-8 * std::abs(e0), std::to_string(worst).c_str());
}
