// The PID cascade against closed forms on the linear dive-plane model (REMUS 100 at 1.55 m/s:
// q' = -a1 q - a2 theta + b delta, theta' = q, z' = -U theta): the steady state of a P-only
// pitch loop, integral action removing a constant moment and a constant vertical current, the
// anti-windup bound, the PX4 guards and bumpless transfer.
#include <cmath>
#include <limits>

#include "control/pid_cascade/pid_cascade.hpp"

// Last: CppUTest's leak detector redefines operator new for what follows.
#include "allocation_scope.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::control;

namespace {

// REMUS 100's design model at 1.5463 m/s (divepilot-design --vehicle sil/vehicles/remus100.toml).
constexpr double kA1 = 0.36975, kA2 = 0.70353, kB = -1.75094, kU = 1.5463;
constexpr double kDt = 0.02;

struct Plant {
  double q{0.0}, theta{0.0}, z{0.0};
  double moment{0.0};    // a constant disturbance, in plane radians: b (delta + moment)
  double current{0.0};   // vertical current, m/s (positive down)
  // Forty explicit Euler sub-steps per period (0.5 ms: far below every time constant here).
  void step(double delta) {
    for (int i = 0; i < 40; ++i) {
      const double h = kDt / 40.0;
      const double qd = -kA1 * q - kA2 * theta + kB * (delta + moment);
      z += (-kU * theta + current) * h;
      theta += q * h;
      q += qd * h;
    }
  }
  double depth_rate() const { return -kU * theta + current; }
};

PidCascadeGains remus_gains() {
  PidCascadeGains g;
  g.depth = {0.2587, 0.0259, 0.0};
  g.pitch = {0.8832, 0.13, 1.1595};
  g.max_pitch_rad = 20.0 * M_PI / 180.0;
  g.plane_limit_rad = 0.2618;
  return g;
}

PidCascadeInput input(const Plant& p, double zd, double theta_d = 0.0, bool depth_style = true) {
  return {depth_style ? p.z - zd : 0.0, p.depth_rate(), p.theta - theta_d, p.q, depth_style};
}

}  // namespace

TEST_GROUP(PidCascade){};

// P only on pitch, no depth loop: theta'' + (a1 + |b| kd) theta' + (a2 + |b| kp) theta = |b| kp theta_d,
// so theta settles at |b| kp theta_d / (a2 + |b| kp), short of theta_d (no integral).
TEST(PidCascade, APOnlyPitchLoopSettlesAtTheClosedFormSteadyState) {
  PidCascadeGains g = remus_gains();
  g.pitch = {0.8832, 0.0, 1.1595};
  PidCascade c(g, kB, kDt);
  Plant p;
  const double theta_d = 0.1;
  double delta = 0.0;
  for (int k = 0; k < 30000; ++k) {
    delta = c.step(input(p, 0.0, theta_d, false));
    p.step(delta);
  }
  const double expected = std::fabs(kB) * 0.8832 * theta_d / (kA2 + std::fabs(kB) * 0.8832);
  DOUBLES_EQUAL(0.068731, expected, 1e-6);
  DOUBLES_EQUAL(expected, p.theta, 1e-9);
  DOUBLES_EQUAL(0.0, p.q, 1e-9);
  // The plane that holds it: b delta = a2 theta.
  DOUBLES_EQUAL(kA2 * expected / kB, delta, 1e-9);
}

// A constant plane-equivalent moment and a constant vertical current: the integrals take them
// out. At rest z' = 0 needs theta = current / U, and q' = 0 needs b (delta + moment) = a2 theta.
TEST(PidCascade, IntegralActionRemovesAConstantMomentAndAVerticalCurrent) {
  PidCascade c(remus_gains(), kB, kDt);
  Plant p;
  p.z = 10.0;
  p.moment = 0.02;
  p.current = 0.03;
  double delta = 0.0;
  for (int k = 0; k < 60000; ++k) {  // 1200 s: the slowest closed-loop pole is -0.106 /s
    delta = c.step(input(p, 10.0));
    p.step(delta);
  }
  DOUBLES_EQUAL(10.0, p.z, 1e-6);
  DOUBLES_EQUAL(0.03 / kU, p.theta, 1e-9);
  DOUBLES_EQUAL(kA2 * (0.03 / kU) / kB - 0.02, delta, 1e-8);
  // Without the integrals the same plant holds off the target.
  PidCascadeGains pd = remus_gains();
  pd.depth.ki = 0.0;
  pd.pitch.ki = 0.0;
  PidCascade c2(pd, kB, kDt);
  Plant p2 = Plant{};
  p2.z = 10.0;
  p2.moment = 0.02;
  p2.current = 0.03;
  for (int k = 0; k < 60000; ++k) p2.step(c2.step(input(p2, 10.0)));
  CHECK(std::fabs(p2.z - 10.0) > 0.05);
}

// A 30 m step saturates both loops for tens of seconds; the integrals never exceed their loop's
// output limit, the pitch set point stays within +-max_pitch, and the step ends with little
// overshoot (no wind-up to unwind).
TEST(PidCascade, AntiWindupBoundsTheIntegralsThroughALongSaturation) {
  const PidCascadeGains g = remus_gains();
  PidCascade c(g, kB, kDt);
  Plant p;
  double deepest = 0.0, max_theta = 0.0;
  long saturated_cycles = 0;
  for (int k = 0; k < 15000; ++k) {
    const double delta = c.step(input(p, 30.0));
    CHECK(std::fabs(delta) <= g.plane_limit_rad);
    CHECK(std::fabs(c.pitch_setpoint_offset_rad()) <= g.max_pitch_rad);
    CHECK(std::fabs(c.depth_loop().integral()) <= g.max_pitch_rad);
    CHECK(std::fabs(c.pitch_loop().integral()) <= g.plane_limit_rad);
    if (c.depth_loop().saturated()) ++saturated_cycles;
    p.step(delta);
    deepest = std::fmax(deepest, p.z);
    max_theta = std::fmax(max_theta, std::fabs(p.theta));
  }
  CHECK(saturated_cycles > 1000);  // it really was saturated (> 20 s)
  CHECK(deepest < 30.0 * 1.02);    // < 2 % overshoot
  DOUBLES_EQUAL(30.0, p.z, 1e-3);
  CHECK(max_theta < g.max_pitch_rad + 0.02);
}

TEST(PidCascade, NonFiniteInputGivesANeutralPlaneAndKeepsTheIntegrals) {
  PidCascade c(remus_gains(), kB, kDt);
  Plant p;
  p.z = 2.0;
  for (int k = 0; k < 100; ++k) p.step(c.step(input(p, 5.0)));
  const double i_outer = c.depth_loop().integral(), i_inner = c.pitch_loop().integral();
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    PidCascadeInput in = input(p, 5.0);
    in.pitch_rate_rad_s = bad;
    DOUBLES_EQUAL(0.0, c.step(in), 0.0);
    in = input(p, 5.0);
    in.depth_error_m = bad;
    DOUBLES_EQUAL(0.0, c.step(in), 0.0);
  }
  DOUBLES_EQUAL(i_outer, c.depth_loop().integral(), 0.0);
  DOUBLES_EQUAL(i_inner, c.pitch_loop().integral(), 0.0);
}

// Taking over mid-flight (a mode change, another law handing over): the first command is the
// plane already flown, the pitch set point the pitch already held, as long as the integrals can
// carry them (within their loop's limit: a depth error far beyond the outer loop's linear range
// still asks for the limit pitch at once, by its P term).
TEST(PidCascade, ResetIsBumpless) {
  PidCascade c(remus_gains(), kB, kDt);
  Plant p;
  p.z = 11.8;
  p.theta = -0.12;
  p.q = 0.01;
  const PidCascadeInput in = input(p, 12.0);
  c.reset(in, 0.05);
  DOUBLES_EQUAL(0.05, c.step(in), 1e-12);
  DOUBLES_EQUAL(-0.12, c.pitch_setpoint_offset_rad(), 1e-12);
  // PITCH style: the outer loop is out, the plane continues.
  const PidCascadeInput pitch_in = input(p, 0.0, 0.1, false);
  c.reset(pitch_in, -0.03);
  DOUBLES_EQUAL(-0.03, c.step(pitch_in), 1e-12);
  DOUBLES_EQUAL(0.0, c.depth_loop().integral(), 0.0);
}

TEST(PidCascade, TheGainsArePositiveWhateverThePlaneSign) {
  // The same vehicle with the plane's sign convention flipped (b > 0): the same trajectory.
  PidCascade neg(remus_gains(), kB, kDt), pos(remus_gains(), -kB, kDt);
  Plant p;
  p.z = 3.0;
  for (int k = 0; k < 500; ++k) {
    const PidCascadeInput in = input(p, 6.0);
    const double d = neg.step(in);
    DOUBLES_EQUAL(-d, pos.step(in), 0.0);
    p.step(d);
  }
  CHECK(p.z > 3.5);  // it went down towards 6 m
}

TEST(PidCascade, StepAllocatesNothing) {
  PidCascade c(remus_gains(), kB, kDt);
  Plant p;
  divepilot::test::AllocationScope scope;
  for (int k = 0; k < 100000; ++k) p.step(c.step(input(p, 10.0)));
  scope.stop();
  LONGS_EQUAL(0, static_cast<long>(scope.count()));
}
