#include <cmath>

#include "physics/linear_vehicle.hpp"
#include "physics/rk4.hpp"
#include "physics/vehicle_file.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;
using namespace divepilot::sil::test;

TEST_GROUP(LinearVehicle){};

// Cristi1990's nominal model: a constant plane gives the steady pitch θ = b·δ/a2 (q̇ = 0), here
// −0.035/0.03 · 0.01 = −0.011667 rad, and the depth rate ż = −U0·θ = +0.021336 m/s (dives).
// Poles −0.0486 and −0.6514: 400 s is 19 time constants of the slow one.
TEST(LinearVehicle, Cristi1990NominalModelSettlesToTheClosedFormPitch) {
  const VehicleDescription d = load_vehicle_file(sil_path("vehicles/cristi1990-nominal-linear.toml"));
  STRCMP_EQUAL("linear", d.kind.c_str());
  const auto v = make_vehicle(d);
  StateVector s = StateVector::Zero();
  s[state_index::u] = 1.8288;
  ActuatorOutputs act;
  act.plane_rad = 0.01;
  const EnvironmentLoads calm;
  for (int k = 0; k < 40000; ++k) {
    rk4_step(s, 0.0, 0.01, [&](double, const StateVector& x) { return v->derivative(x, act, calm); });
  }
  DOUBLES_EQUAL(-0.035 / 0.03 * 0.01, s[state_index::theta], 1e-8);
  DOUBLES_EQUAL(0.0, s[state_index::q], 1e-9);
  DOUBLES_EQUAL(0.021336, v->output(s).depth_rate_m_s, 1e-6);
  DOUBLES_EQUAL(400.0 * 1.8288, s[state_index::x], 1e-6);
}

// Cristi1990's robustness case: plane effectiveness × 0.25 by name.
TEST(LinearVehicle, PerturbationScalesTheNamedEntry) {
  const VehicleDescription d = load_vehicle_file(sil_path("vehicles/cristi1990-nominal-linear.toml"));
  Perturbation p;
  p.scale["b_q"] = 0.25;
  const VehicleDescription t = perturbed(d, p);
  DOUBLES_EQUAL(-0.035 * 0.25, t.linear.b[1], 1e-15);
  DOUBLES_EQUAL(-0.7, t.linear.A(1, 1), 0.0);
}
