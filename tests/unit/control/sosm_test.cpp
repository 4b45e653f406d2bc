// Yang2016's building blocks: the fast smooth second-order sliding dynamics (finite time), the
// Hermite functions of the RHNN (orthonormal), the RHNN disturbance observer (a constant and a
// sinusoidal disturbance on the pitch-rate channel of a linear plant; its projection), the
// SOSM-RHNN law and the CSMC on the linear design model (zero steady error under a constant
// disturbance; the CSMC's plane at ±limit while not sliding; non-finite inputs).
#include <cmath>
#include <limits>
#include <numbers>

#include "control/csmc/csmc.hpp"
#include "control/sosm/fast_smooth_sosm.hpp"
#include "control/sosm/rhnn_observer.hpp"
#include "control/sosm/sosm_rhnn.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;

namespace {

constexpr double kDt = 0.02;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// REMUS 100's reduced pitch model at 1.55 m/s (divepilot-design): q' = -a1 q - a2 theta + b delta.
const model::DivePlaneModel kRemus{0.36975, 0.70353, -1.75094, 1.5463};

// The design model as the plant, plus a disturbance d(t) on q' (rad/s^2); Euler at 1 ms.
struct Plant {
  double q{0.0}, theta{0.0}, z{10.0};
  void step(double delta, double d, double dt) {
    const int n = 20;
    const double h = dt / n;
    for (int i = 0; i < n; ++i) {
      const double qd = -kRemus.a1 * q - kRemus.a2 * theta + kRemus.b * delta + d;
      z += -kRemus.u0 * std::sin(theta) * h;
      theta += q * h;
      q += qd * h;
    }
  }
};

LawInput input_of(const Plant& p, double zd, double previous_plane) {
  LawInput in;
  in.error = model::StateVector{p.q, p.theta, p.z - zd};
  in.measured = model::StateVector{p.q, p.theta, p.z};
  in.previous_plane_rad = previous_plane;
  in.dt_s = kDt;
  in.heave_velocity_m_s = 0.0;  // the design model has no heave
  in.speed_m_s = kRemus.u0;
  return in;
}

}  // namespace

TEST_GROUP(FastSmoothSosm){};

// On sigma' = v(sigma) from sigma0 = 1 with the paper's gains (k1 = k3 = 0.1, k2 = 0.2, m = 3):
// the first zero comes within 3 sigma0^(1/3) / k1 = 30 s (fast_smooth_sosm.hpp), and sigma is
// held at zero to within 1e-6 from 40 s on, where the linear term alone would still be at
// e^(-0.2 * 40) = 3e-4.
TEST(FastSmoothSosm, ReachesZeroInFiniteTimeWithinTheBound) {
  FastSmoothSosm s(SosmGains{0.1, 0.2, 0.1, 3.0});
  double sigma = 1.0;
  const double h = 1e-3;
  double first_zero = -1.0;
  double worst_after_40 = 0.0;
  for (int k = 0; k < 60000; ++k) {
    const double t = k * h;
    const double v = s.rate(sigma);
    s.advance(sigma, h, false);
    const double next = sigma + v * h;
    if (first_zero < 0.0 && next * sigma <= 0.0) first_zero = t;
    sigma = next;
    if (t >= 40.0) worst_after_40 = std::fmax(worst_after_40, std::fabs(sigma));
  }
  CHECK(first_zero > 0.0);
  CHECK_TEXT(first_zero <= 30.0, std::to_string(first_zero).c_str());
  CHECK_TEXT(worst_after_40 < 1e-6, std::to_string(worst_after_40).c_str());
}

TEST(FastSmoothSosm, HeldIntegratorOnlyUnwinds) {
  FastSmoothSosm s(SosmGains{0.1, 0.2, 0.1, 3.0});
  s.advance(1.0, 1.0, true);  // would wind y negative from 0: held
  DOUBLES_EQUAL(0.0, s.y(), 0.0);
  s.reset(0.5);
  s.advance(1.0, 1.0, true);  // y = 0.5, step -0.1: unwinding, allowed
  DOUBLES_EQUAL(0.4, s.y(), 1e-12);
}

TEST_GROUP(Rhnn){};

// The orthonormal Hermite functions: integral of h_m h_n over the real line is 1 for m = n, 0
// otherwise (trapezoid rule on [-12, 12], step 1e-3).
TEST(Rhnn, HermiteFunctionsAreOrthonormal) {
  for (int m = 0; m < 5; ++m) {
    for (int n = 0; n < 5; ++n) {
      double sum = 0.0;
      for (int k = -12000; k <= 12000; ++k) {
        const double s = k * 1e-3;
        sum += RhnnObserver::hermite_function(m, s) * RhnnObserver::hermite_function(n, s) * 1e-3;
      }
      DOUBLES_EQUAL_TEXT(m == n ? 1.0 : 0.0, sum, 1e-9, (std::to_string(m) + "," + std::to_string(n)).c_str());
    }
  }
}

namespace {
// The observer on the plant's pitch-rate channel with a plane doublet; returns the largest
// estimation error over [t0, t1] for the disturbance d(t).
// With faster learning than the paper's beta = 2 (rhnn_observer.hpp): beta_P 20, beta_I 100.
RhnnParams fast_learning() {
  RhnnParams p;
  p.beta_p = 20.0;
  p.beta_i = 100.0;
  return p;
}

template <class D>
double observer_error(D d, double t0, double t1, double* final_estimate = nullptr, RhnnParams prm = fast_learning()) {
  RhnnObserver o(prm);
  Plant p;
  double worst = 0.0;
  double delta = 0.0;
  for (int k = 0; k * kDt < t1; ++k) {
    const double t = k * kDt;
    delta = 0.05 * std::sin(2.0 * std::numbers::pi * t / 15.0);
    const double f = -kRemus.a1 * p.q - kRemus.a2 * p.theta + kRemus.b * delta;
    const double est = o.update(p.q, f, p.theta, kDt);
    if (t >= t0) worst = std::fmax(worst, std::fabs(est - d(t)));
    p.step(delta, d(t), kDt);
  }
  if (final_estimate) *final_estimate = o.estimate();
  return worst;
}
}  // namespace

// A constant 0.02 rad/s^2 (about a 9 N buoyancy couple on REMUS 100): within 10 % of it after
// 30 s (measured 4 %). With the paper's beta = 2 it is still 24 % off: slower, not wrong.
TEST(Rhnn, ConvergesToAConstantDisturbance) {
  double est = 0.0;
  const double worst = observer_error([](double) { return 0.02; }, 30.0, 60.0, &est);
  CHECK_TEXT(worst < 0.002, std::to_string(worst).c_str());
  DOUBLES_EQUAL(0.02, est, 0.002);
  const double paper = observer_error([](double) { return 0.02; }, 30.0, 60.0, nullptr, RhnnParams{});
  CHECK_TEXT(paper > 0.002 && paper < 0.006, std::to_string(paper).c_str());
  const double late = observer_error([](double) { return 0.02; }, 150.0, 180.0, nullptr, RhnnParams{});
  CHECK_TEXT(late < paper, std::to_string(late).c_str());  // it does converge
}

// A wave-like 0.02 rad/s^2 sinusoid of period 8 s: within 30 % of its amplitude after 30 s.
TEST(Rhnn, TracksASinusoidalDisturbance) {
  const double worst = observer_error([](double t) { return 0.02 * std::sin(2.0 * std::numbers::pi * t / 8.0); },
                                      30.0, 90.0);
  CHECK_TEXT(worst < 0.006, std::to_string(worst).c_str());
}

// A persistent error the network cannot explain (a model far off): the integral weights stay in
// the ball of radius M_I, and the robust bound at its cap.
TEST(Rhnn, ProjectionKeepsTheWeightsInTheBall) {
  RhnnParams prm = fast_learning();
  prm.max_weight = 0.5;
  RhnnObserver o(prm);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    (void)o.update(0.3 * std::sin(0.01 * k), 5.0, 0.1, kDt);  // the model says q' = 5 rad/s^2
    worst = std::fmax(worst, o.weight_norm());
  }
  CHECK(worst <= 0.5 * (1.0 + 1e-12));
  CHECK(worst > 0.4);  // it did press against the bound
  CHECK(o.bound() <= prm.max_bound);
}

TEST(Rhnn, NonFiniteInputsChangeNothing) {
  RhnnObserver o;
  (void)o.update(0.01, 0.0, 0.0, kDt);
  const double before = o.estimate();
  DOUBLES_EQUAL(before, o.update(kNaN, 0.0, 0.0, kDt), 0.0);
  DOUBLES_EQUAL(before, o.update(0.0, std::numeric_limits<double>::infinity(), 0.0, kDt), 0.0);
  CHECK(std::isfinite(o.estimate()));
}

TEST_GROUP(SosmRhnn){};

namespace {
// A 2 m depth step on the linear plant with a constant disturbance d on q'; the plant after
// `seconds`, and the means of the plane and of the pitch over the last 100 s.
struct Flown {
  Plant plant;
  double mean_plane{0.0};
  double mean_theta{0.0};
};
template <class Law>
Flown fly(Law& law, double d, double seconds) {
  Flown f;
  double plane = 0.0;
  int n = 0;
  for (int k = 0; k * kDt < seconds; ++k) {
    plane = law.step(input_of(f.plant, 12.0, plane));
    f.plant.step(plane, d, kDt);
    if (k * kDt >= seconds - 100.0) {
      f.mean_plane += plane;
      f.mean_theta += f.plant.theta;
      ++n;
    }
  }
  f.mean_plane /= n;
  f.mean_theta /= n;
  return f;
}
}  // namespace

// Steady state under a constant d: q = 0 and z = zd need theta = 0 (z' = -U sin theta) and
// b delta = a2 theta - d, so delta = -d / b: the integral surfaces find it with no steady error.
// Sampled at 50 Hz the homogeneous SOSM terms leave a small limit cycle (measured: +-0.002 rad of
// pitch, +-1 mm of depth, the plane +-0.017 rad about its mean), so the plane and pitch are
// checked as means over the last 100 s.
TEST(SosmRhnn, ZeroSteadyErrorUnderAConstantDisturbance) {
  SosmRhnnParams prm;
  prm.depth = {0.05, 0.1, 0.02, 3.0};
  prm.pitch = {0.3, 0.5, 0.1, 3.0};
  prm.rate = {0.5, 2.0, 0.3, 3.0};
  SosmRhnn law(prm, kRemus, SosmLimits{0.4, 20.0 * std::numbers::pi / 180.0});
  const Flown f = fly(law, 0.02, 300.0);
  DOUBLES_EQUAL(12.0, f.plant.z, 0.005);
  DOUBLES_EQUAL(0.0, f.mean_theta, 5e-4);
  DOUBLES_EQUAL(-0.02 / kRemus.b, f.mean_plane, 1e-3);  // 0.0114 rad
  CHECK(std::fabs(law.disturbance_estimate() - 0.02) < 0.005);  // the RHNN carries the disturbance
}

TEST(SosmRhnn, NonFiniteInputsGiveANeutralPlaneAndChangeNothing) {
  SosmRhnn a(SosmRhnnParams{}, kRemus, SosmLimits{});
  SosmRhnn b(SosmRhnnParams{}, kRemus, SosmLimits{});
  Plant p;
  LawInput bad = input_of(p, 12.0, 0.0);
  bad.error(model::kPitchRate) = kNaN;
  DOUBLES_EQUAL(0.0, a.step(bad), 0.0);
  bad = input_of(p, 12.0, 0.0);
  bad.error(model::kPitch) = std::numeric_limits<double>::infinity();
  DOUBLES_EQUAL(0.0, a.step(bad), 0.0);
  const LawInput good = input_of(p, 12.0, 0.0);
  DOUBLES_EQUAL(b.step(good), a.step(good), 0.0);  // as if the bad cycles had not been
}

TEST(SosmRhnn, ResetFliesThePlaneNowFlown) {
  SosmRhnn law(SosmRhnnParams{}, kRemus, SosmLimits{});
  Plant p;
  p.q = 0.01;
  p.theta = -0.1;
  const LawInput in = input_of(p, 12.0, 0.15);
  law.reset(in, 0.15);
  DOUBLES_EQUAL(0.15, law.step(in), 1e-12);
  SosmRhnnParams prm;
  prm.plane_filter_s = 0.1;  // the filter starts at the plane flown too
  SosmRhnn filtered(prm, kRemus, SosmLimits{});
  filtered.reset(in, 0.15);
  DOUBLES_EQUAL(0.15, filtered.step(in), 1e-12);
}

// The plane filter is the first-order lag y+ = y + (1 - e^(-T/tau)) (u - y) on the command the
// law would give without it: fed the same inputs, the filtered law's output follows the unfiltered
// one's through exactly that recursion (alpha = 1 - e^(-0.2) = 0.1813 at tau 0.1 s, T 0.02 s).
TEST(SosmRhnn, ThePlaneFilterIsAFirstOrderLagOnTheCommand) {
  SosmRhnnParams prm;
  SosmRhnn raw(prm, kRemus, SosmLimits{0.4, 0.35});
  prm.plane_filter_s = 0.1;
  SosmRhnn filtered(prm, kRemus, SosmLimits{0.4, 0.35});
  const double alpha = 1.0 - std::exp(-kDt / 0.1);
  Plant p;
  double y = 0.0;
  double plane = 0.0;
  double largest_step = 0.0;
  for (int k = 0; k < 500; ++k) {
    const LawInput in = input_of(p, 12.0, plane);
    const double u = raw.step(in);
    y += alpha * (u - y);
    const double f = filtered.step(in);
    DOUBLES_EQUAL(y, f, 1e-12);
    largest_step = std::fmax(largest_step, std::fabs(u - f));
    plane = f;
    p.step(plane, 0.0, kDt);
  }
  CHECK(largest_step > 1e-3);  // the two differ: the filter is on
}

// A pitch-rate limit: qc never exceeds it, and while it is clipped the depth and pitch loops do
// not wind up. On a 10 m step of the linear plant the pitch then stays within 2 deg of max_pitch
// (20 deg), where without the limit it overshoots it by more (measured: 20.8 deg with, 22.5 without).
TEST(SosmRhnn, ThePitchRateCommandIsClippedToItsLimit) {
  SosmRhnnParams prm;
  prm.depth = {0.05, 0.1, 0.02, 3.0};
  prm.pitch = {0.3, 0.5, 0.1, 3.0};
  prm.rate = {0.5, 2.0, 0.3, 3.0};
  const double max_pitch = 20.0 * std::numbers::pi / 180.0;
  double worst_pitch[2] = {0.0, 0.0};
  for (int limited = 0; limited < 2; ++limited) {
    prm.max_pitch_rate_rad_s = limited ? 0.12 : 0.0;
    SosmRhnn law(prm, kRemus, SosmLimits{0.26, max_pitch});
    Plant p;
    double plane = 0.0;
    for (int k = 0; k * kDt < 120.0; ++k) {
      plane = law.step(input_of(p, 20.0, plane));
      if (limited) CHECK(std::fabs(law.rate_command()) <= 0.12);
      p.step(plane, 0.0, kDt);
      worst_pitch[limited] = std::fmax(worst_pitch[limited], std::fabs(p.theta));
    }
    DOUBLES_EQUAL(20.0, p.z, 0.05);
  }
  CHECK(worst_pitch[1] < max_pitch + 2.0 * std::numbers::pi / 180.0);
  CHECK(worst_pitch[0] > max_pitch + 2.0 * std::numbers::pi / 180.0);
}

TEST_GROUP(Csmc){};

// Outside the sliding phase (|sigma_q| well away from 0) the switching term outweighs the
// equivalent control: the plane is at +-limit exactly, and both signs occur (it chatters).
TEST(Csmc, ThePlaneIsAtItsLimitsOutsideTheSlidingPhase) {
  Csmc law(CsmcParams{}, kRemus, SosmLimits{0.4, 20.0 * std::numbers::pi / 180.0});
  Plant p;
  int off_limit = 0;
  int outside = 0;
  bool plus = false, minus = false;
  double plane = 0.0;
  for (int k = 0; k < 3000; ++k) {
    plane = law.step(input_of(p, 12.0, plane));
    if (std::fabs(law.diagnostic()) > 0.05) {
      ++outside;
      if (std::fabs(std::fabs(plane) - 0.4) > 1e-12) ++off_limit;
    }
    plus = plus || plane == 0.4;
    minus = minus || plane == -0.4;
    p.step(plane, 0.0, kDt);
  }
  CHECK(outside > 10);
  LONGS_EQUAL(0, off_limit);
  CHECK(plus && minus);
}

TEST(Csmc, NonFiniteInputsGiveANeutralPlane) {
  Csmc law(CsmcParams{}, kRemus, SosmLimits{});
  Plant p;
  LawInput bad = input_of(p, 12.0, 0.0);
  bad.error(model::kPitchRate) = kNaN;
  DOUBLES_EQUAL(0.0, law.step(bad), 0.0);
}

// Its integral surfaces integrate although the plane is bang-bang (anti-windup on the equivalent
// control): under a constant disturbance the integrals take up the offset, so the mean depth
// error over the last 50 s is smaller than without integral action (c = 0). The chattering
// itself (the depth's oscillation about its mean) is the same either way.
TEST(Csmc, TheIntegralSurfacesIntegrateDespiteTheBangBangPlane) {
  const auto final_error = [](double c) {
    CsmcParams p;
    p.c_depth = p.c_pitch = p.c_rate = c;
    Csmc law(p, kRemus, SosmLimits{0.4, 20.0 * std::numbers::pi / 180.0});
    Plant pl;
    double plane = 0.0;
    double sum = 0.0;
    int n = 0;
    for (int k = 0; k * kDt < 300.0; ++k) {
      plane = law.step(input_of(pl, 12.0, plane));
      pl.step(plane, 0.05, kDt);
      if (k * kDt >= 250.0) {
        sum += pl.z - 12.0;
        ++n;
      }
    }
    return std::fabs(sum / n);
  };
  const double with_integral = final_error(0.1);
  const double without = final_error(0.0);
  CHECK_TEXT(with_integral < 0.5 * without,
             (std::to_string(with_integral) + " vs " + std::to_string(without)).c_str());
}
