// The speed loop (control/speed/speed_loop.hpp) on the linearised surge of REMUS 100 about
// 1.5 m/s: u' = (k N - u) / tau, T_M N' + N = N_c, with tau = 6.46 s, T_M = 1 s, k = 0.0010309
// m/s per rpm, and the gains of sil/scenarios/remus100-speed.autopilot.toml (kp = 2448, ki = 379).
#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "control/speed/speed_loop.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::control;

namespace {

constexpr double kTau = 6.46;
constexpr double kShaft = 1.0;
constexpr double kPerRpm = 0.0010309;
constexpr double kKp = 2448.0;
constexpr double kKi = 379.0;
constexpr double kPeriod = 0.02;

SpeedLoopParams remus(double rpm_max = 2000.0, double b = 0.5) { return {kKp, kKi, b, kPerRpm, 0.0, rpm_max}; }

// The plant with its own per-rpm gain (a mismatch the integral must absorb); exact enough with 20
// Euler sub-steps per cycle for a 1 s shaft.
struct Surge {
  double k{kPerRpm};
  double u{1.0};
  double n{1.0 / kPerRpm};
  void step(double command_rpm) {
    const double h = kPeriod / 20.0;
    for (int i = 0; i < 20; ++i) {
      const double du = (k * n - u) / kTau, dn = (command_rpm - n) / kShaft;
      u += h * du;
      n += h * dn;
    }
  }
};

}  // namespace

TEST_GROUP(SpeedLoop){};

// With ki = kp / tau the PI's zero cancels the surge pole: the closed loop [u, N, integral] has the
// poles -1/tau and the roots of T_M s^2 + s + k kp / tau, i.e. -0.5 +- 0.375j (zeta 0.8, wn 0.625).
TEST(SpeedLoop, TheDesignPlacesTheClosedLoopPoles) {
  Eigen::Matrix3d a;
  a << -1.0 / kTau, kPerRpm / kTau, 0.0,  //
      -kKp / kShaft, -1.0 / kShaft, kKi / kShaft,  //
      -1.0, 0.0, 0.0;
  const Eigen::EigenSolver<Eigen::Matrix3d> es(a);
  std::array<std::complex<double>, 3> p{es.eigenvalues()(0), es.eigenvalues()(1), es.eigenvalues()(2)};
  std::sort(p.begin(), p.end(), [](auto x, auto y) { return x.real() < y.real() || (x.real() == y.real() && x.imag() < y.imag()); });
  const double wn = std::sqrt(kPerRpm * kKp / (kTau * kShaft));
  DOUBLES_EQUAL(0.625, wn, 1e-3);
  DOUBLES_EQUAL(0.8, 1.0 / (2.0 * wn * kShaft), 2e-3);
  DOUBLES_EQUAL(-0.5, p[0].real(), 1e-3);
  DOUBLES_EQUAL(-0.375, p[0].imag(), 2e-3);
  DOUBLES_EQUAL(-0.5, p[1].real(), 1e-3);
  DOUBLES_EQUAL(0.375, p[1].imag(), 2e-3);
  DOUBLES_EQUAL(-1.0 / kTau, p[2].real(), 1e-3);
}

// Flies a step 1.0 -> 1.3 m/s from steady 1.0 m/s on a vehicle whose speed per rpm is `mismatch`
// times the feedforward's; returns the peak speed and the last time outside +-2 % of the step.
struct StepFlight {
  double peak{0.0};
  double settle_s{0.0};
  double final_u{0.0};
  double final_rpm{0.0};
};
StepFlight fly_step(double setpoint_weight, double mismatch) {
  SpeedLoop loop;
  CHECK(loop.init(remus(2000.0, setpoint_weight)));
  Surge s;
  s.k = mismatch * kPerRpm;
  s.n = 1.0 / s.k;
  loop.reset(1.0, s.u, s.n);
  StepFlight f;
  for (int k = 0; k < 6000; ++k) {  // 120 s
    const double rpm = loop.step(1.3, s.u, kPeriod);
    CHECK(rpm >= 0.0 && rpm <= 2000.0);
    s.step(rpm);
    f.peak = std::max(f.peak, s.u);
    if (std::fabs(s.u - 1.3) > 0.02 * 0.3) f.settle_s = (k + 1) * kPeriod;
  }
  f.final_u = s.u;
  f.final_rpm = s.n;
  return f;
}

// With set-point weight 0.5 (the REMUS configuration's) the step settles within 2 % in 12.5 s
// without overshoot, also on a vehicle 10 % slower per rpm than the feedforward assumes, whose
// 10 % the integral takes up (no steady error). With b = 1 the proportional term repeats the
// set-point step the feedforward already made: 22 % overshoot.
TEST(SpeedLoop, AStepIsFlownWithoutOvershootOrSteadyErrorDespiteAGainMismatch) {
  for (const double mismatch : {1.0, 0.9}) {
    const StepFlight f = fly_step(0.5, mismatch);
    DOUBLES_EQUAL(1.3, f.final_u, 1e-6);
    DOUBLES_EQUAL(1.3 / (mismatch * kPerRpm), f.final_rpm, 1e-2);
    CHECK_TEXT(f.peak < 1.3 + 0.003, std::to_string(f.peak).c_str());
    CHECK_TEXT(f.settle_s > 10.0 && f.settle_s < 14.0, std::to_string(f.settle_s).c_str());
  }
  const StepFlight one = fly_step(1.0, 1.0);
  CHECK_TEXT(one.peak > 1.3 + 0.15 * 0.3, std::to_string(one.peak).c_str());
  DOUBLES_EQUAL(1.3, one.final_u, 1e-6);
}

// At the rpm limit with the error still asking for more, the integral is held; back inside, it runs.
TEST(SpeedLoop, TheIntegralIsHeldAtAnRpmLimit) {
  SpeedLoop loop;
  CHECK(loop.init(remus(1525.0)));
  loop.reset(1.5, 1.5, 1455.0);
  const double i0 = loop.integral_m();
  for (int k = 0; k < 500; ++k) DOUBLES_EQUAL(1525.0, loop.step(2.0, 1.5, kPeriod), 0.0);
  CHECK(loop.limited());
  DOUBLES_EQUAL(i0, loop.integral_m(), 0.0);
  loop.step(1.5, 1.49, kPeriod);  // inside the limits again
  CHECK_FALSE(loop.limited());
  DOUBLES_EQUAL(i0 + 0.01 * kPeriod, loop.integral_m(), 1e-12);
  // The lower limit alike: no reverse thrust, and no integral of an error it cannot act on.
  loop.reset(1.0, 2.0, 0.0);
  loop.step(1.0, 2.0, kPeriod);  // exactly at 0 rpm: this one still integrates, then it is below
  const double i1 = loop.integral_m();
  for (int k = 0; k < 100; ++k) DOUBLES_EQUAL(0.0, loop.step(1.0, 2.0, kPeriod), 0.0);
  DOUBLES_EQUAL(i1, loop.integral_m(), 0.0);
}

TEST(SpeedLoop, AResetFliesTheRpmFlownAndNoSpeedMeansTheFeedforward) {
  SpeedLoop loop;
  CHECK(loop.init(remus()));
  loop.reset(1.5, 1.4, 1234.0);
  DOUBLES_EQUAL(1234.0, loop.step(1.5, 1.4, kPeriod), 1e-9);
  SpeedLoop blind;
  CHECK(blind.init(remus()));
  DOUBLES_EQUAL(1.8 / kPerRpm, blind.step(1.8, NAN, kPeriod), 1e-9);
  DOUBLES_EQUAL(0.0, blind.integral_m(), 0.0);
}

TEST(SpeedLoop, ParametersThatMakeNoLoopAreRefused) {
  SpeedLoop loop;
  CHECK_FALSE(loop.init({kKp, kKi, 0.5, 0.0, 0.0, 2000.0}));   // no feedforward
  CHECK_FALSE(loop.init({-1.0, kKi, 0.5, kPerRpm, 0.0, 2000.0}));
  CHECK_FALSE(loop.init({kKp, NAN, 0.5, kPerRpm, 0.0, 2000.0}));
  CHECK_FALSE(loop.init({kKp, kKi, 0.5, kPerRpm, 2000.0, 2000.0}));
  CHECK_FALSE(loop.init({kKp, kKi, 1.5, kPerRpm, 0.0, 2000.0}));
  CHECK(std::isnan(loop.step(1.0, 1.0, kPeriod)));  // commands nothing
  CHECK(loop.init(remus()));
  CHECK(std::isnan(loop.step(NAN, 1.0, kPeriod)));
}
