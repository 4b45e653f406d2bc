// A uniform current that is constant in the earth frame changes nothing but the vehicle's motion
// over ground (Fossen 2011, Handbook of Marine Craft Hydrodynamics, §10.3: with ν_r = ν − ν_c
// and ν̇_c = −S(ω)ν_c for an irrotational current, the rigid-body terms in ν equal those in ν_r).
// So a REMUS 100 started at the same velocity RELATIVE to the water, with the same plane and
// shaft, must fly the same relative velocities, pitch and depth with and without a horizontal
// current. The added mass acts on the relative acceleration, which differs from the body-frame
// ground acceleration by the current's rotation with pitch, (−q w_c, q u_c, 0).
#include <cmath>

#include "physics/rk4.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;
using namespace divepilot::sil::test;

namespace {

struct Trajectory {
  double max_dw{0.0}, max_dq{0.0}, max_dtheta{0.0}, max_dz{0.0}, max_du{0.0};
  double max_q{0.0};  // the manoeuvre really pitches
};

// 60 s of a plane doublet (+/-0.2 rad) at 1500 rpm, with a current of `vx` m/s along the earth x
// axis, against the same manoeuvre in still water.
Trajectory compare(double vx) {
  const Remus100Vehicle v(shipped_remus100());
  StateVector still;
  still << 1.5463, 0.0, 0.0, 0.0, 20.0, 0.0;
  StateVector moving = still;
  moving[state_index::u] += vx;  // θ = 0: the body x axis is the earth x axis
  EnvironmentLoads calm;
  EnvironmentLoads current;
  current.water_x_m_s = vx;
  Trajectory t;
  const double h = 0.005;
  for (int k = 0; k < 12000; ++k) {
    ActuatorOutputs act;
    act.shaft_speed_rad_s = 1500.0 * kRpmToRadS;
    act.plane_rad = k < 2000 ? 0.0 : (k < 4000 ? 0.2 : (k < 6000 ? -0.2 : 0.0));
    rk4_step(still, k * h, h, [&](double, const StateVector& x) { return v.derivative(x, act, calm); });
    rk4_step(moving, k * h, h, [&](double, const StateVector& x) { return v.derivative(x, act, current); });
    const double th = moving[state_index::theta];
    const double ur = moving[state_index::u] - vx * std::cos(th);  // body-frame relative velocity
    const double wr = moving[state_index::w] - vx * std::sin(th);
    t.max_du = std::fmax(t.max_du, std::fabs(ur - still[state_index::u]));
    t.max_dw = std::fmax(t.max_dw, std::fabs(wr - still[state_index::w]));
    t.max_dq = std::fmax(t.max_dq, std::fabs(moving[state_index::q] - still[state_index::q]));
    t.max_dtheta = std::fmax(t.max_dtheta, std::fabs(th - still[state_index::theta]));
    t.max_dz = std::fmax(t.max_dz, std::fabs(moving[state_index::z] - still[state_index::z]));
    t.max_q = std::fmax(t.max_q, std::fabs(still[state_index::q]));
  }
  return t;
}

}  // namespace

TEST_GROUP(Remus100Current){};

TEST(Remus100Current, AHorizontalCurrentLeavesTheMotionThroughTheWaterUnchanged) {
  for (double vx : {0.5, -0.5}) {
    const Trajectory t = compare(vx);
    CHECK(t.max_q > 0.05);  // a real manoeuvre: pitch rates of several degrees per second
    // RK4 at 5 ms integrates the two forms of the same equations: agreement to integration error.
    CHECK_TEXT(t.max_dz < 1e-6, std::to_string(t.max_dz).c_str());
    CHECK_TEXT(t.max_dtheta < 1e-8, std::to_string(t.max_dtheta).c_str());
    CHECK_TEXT(t.max_dq < 1e-8, std::to_string(t.max_dq).c_str());
    CHECK_TEXT(t.max_dw < 1e-8, std::to_string(t.max_dw).c_str());
    CHECK_TEXT(t.max_du < 1e-8, std::to_string(t.max_du).c_str());
  }
}
