#include <cmath>

#include "physics/rk4.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;
using namespace divepilot::sil::test;

namespace {

const double kShaft1500 = 1500.0 * kRpmToRadS;
// Steady surge: thrust_coeff·n² = −Xuu·u², so u = n·sqrt(1.569759e-4/1.62) = 157.08·0.009844
// = 1.5463 m/s at 1500 rpm, "about 1.5" (the 1.54 m/s quoted elsewhere uses a rounded 3.86 N).
const double kTrimSpeed = kShaft1500 * std::sqrt(1.569759e-4 / 1.62);

StateVector fly(const Remus100Vehicle& v, StateVector s, double seconds) {
  ActuatorOutputs act;
  act.shaft_speed_rad_s = kShaft1500;
  const EnvironmentLoads calm;
  const double h = 0.02;
  const int steps = static_cast<int>(seconds / h + 0.5);
  for (int k = 0; k < steps; ++k) {
    rk4_step(s, k * h, h, [&](double, const StateVector& x) { return v.derivative(x, act, calm); });
  }
  return s;
}

}  // namespace

TEST_GROUP(Remus100Trim){};

// From rest. zG is zeroed here because the m·zG mass-matrix term is the only path from surge
// acceleration into pitch; with it, the start-up kicks the open-loop unstable pitch mode (next
// tests). Surge time constant (m − Xu̇)/(2·1.62·u) ≈ 6 s, so 300 s is fully settled.
TEST(Remus100Trim, FifteenHundredRpmGivesOnePointFiveFourSixMetresPerSecond) {
  Remus100Parameters p = neutral_remus100();
  p.zG_m = 0.0;
  StateVector s = StateVector::Zero();
  s[state_index::z] = 10.0;
  s = fly(Remus100Vehicle(p), s, 300.0);
  DOUBLES_EQUAL(1.5463, kTrimSpeed, 1e-4);
  DOUBLES_EQUAL(kTrimSpeed, s[state_index::u], 1e-6);
  DOUBLES_EQUAL(10.0, s[state_index::z], 1e-12);
  DOUBLES_EQUAL(0.0, s[state_index::theta], 1e-12);
}

// Neutral buoyancy, zero plane, started at the trim speed: level flight is an equilibrium.
TEST(Remus100Trim, NeutralBuoyancyAtTrimSpeedStaysLevel) {
  StateVector s = StateVector::Zero();
  s[state_index::u] = kTrimSpeed;
  s[state_index::z] = 10.0;
  s = fly(Remus100Vehicle(neutral_remus100()), s, 120.0);
  DOUBLES_EQUAL(kTrimSpeed, s[state_index::u], 1e-9);
  DOUBLES_EQUAL(10.0, s[state_index::z], 1e-9);
  DOUBLES_EQUAL(0.0, s[state_index::theta], 1e-12);
  DOUBLES_EQUAL(120.0 * kTrimSpeed, s[state_index::x], 1e-6);
}

// ... but an unstable one (Munk moment, eigenvalues 0.434 ± 0.168i): a 1e-6 rad pitch
// disturbance grows by e^(0.434·30) ≈ 4.5e5 in 30 s. The quadratic drag (Mqq, Zww) then holds
// it in a bounded oscillation: the vehicle needs its autopilot to stay level.
TEST(Remus100Trim, LevelFlightIsOpenLoopUnstableInPitch) {
  StateVector s = StateVector::Zero();
  s[state_index::u] = kTrimSpeed;
  s[state_index::theta] = 1e-6;
  s = fly(Remus100Vehicle(neutral_remus100()), s, 30.0);
  CHECK(std::abs(s[state_index::theta]) > 1e-2);
  s = fly(Remus100Vehicle(neutral_remus100()), s, 300.0);
  CHECK(std::abs(s[state_index::theta]) < 0.6);
}
