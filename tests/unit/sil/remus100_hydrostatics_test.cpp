#include <cmath>

#include "physics/rk4.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;
using namespace divepilot::sil::test;

namespace {

// Vertical motion from rest with no thrust. Mww is zeroed: its w|w| moment would pitch the vehicle
// and turn the rise into a glide, which is a different check. Then the heave equation alone is
// (m − Zẇ)ẇ = (W − B) + Zww·w|w|, terminal w = sign(W − B)·sqrt(|W − B| / |Zww|). The only
// residual coupling is the added-mass cross term Mẇ = −1.93 kg·m: the initial heave acceleration
// (9/66 m/s²) nudges the pitch, which the zG·W spring holds; measured ż = −0.26264 m/s against
// sqrt(9/131) = 0.26211 (+0.2 %). With Mww kept the full model rises at 0.2652 m/s, 5 mrad nose-up.
double terminal_heave(double weight_minus_buoyancy) {
  Remus100Parameters p = neutral_remus100();
  p.buoyancy_N = p.weight_N - weight_minus_buoyancy;
  p.Mww = 0.0;
  const Remus100Vehicle v(p);
  StateVector s = StateVector::Zero();
  s[state_index::z] = 20.0;
  const ActuatorOutputs act;
  const EnvironmentLoads calm;
  const double h = 0.01;
  for (int k = 0; k < 6000; ++k) {
    rk4_step(s, k * h, h, [&](double, const StateVector& x) { return v.derivative(x, act, calm); });
  }
  CHECK(std::abs(s[state_index::theta]) < 0.02);
  return v.output(s).depth_rate_m_s;
}

}  // namespace

TEST_GROUP(Remus100Hydrostatics){};

// Prestero's 9 N of positive buoyancy against Zww = −131 kg/m: rises at sqrt(9/131) = 0.2621 m/s.
TEST(Remus100Hydrostatics, NineNewtonsPositiveRisesAtPointTwoSixTwoMetresPerSecond) {
  DOUBLES_EQUAL(-0.2621, -std::sqrt(9.0 / 131.0), 1e-4);
  DOUBLES_EQUAL(-0.2621, terminal_heave(-9.0), 0.01 * 0.2621);
}

TEST(Remus100Hydrostatics, NineNewtonsHeavySinksAtTheSameRate) {
  DOUBLES_EQUAL(0.2621, terminal_heave(9.0), 0.01 * 0.2621);
}

TEST(Remus100Hydrostatics, NeutralStaysPut) { DOUBLES_EQUAL(0.0, terminal_heave(0.0), 1e-15); }
