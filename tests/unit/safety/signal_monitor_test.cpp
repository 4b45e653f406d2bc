#include <cmath>
#include <limits>
#include <random>

#include "safety/signal_monitor.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::safety;

namespace {

constexpr double kPeriod = 0.02;

SignalLimits depth_limits() {
  SignalLimits l;
  l.min = -1.0;
  l.max = 300.0;
  l.max_rate_per_s = 3.0;         // REMUS-class vehicles dive at < 1 m/s
  l.rate_noise_allowance = 0.25;  // ~9 sigma of the difference of two samples with 2 cm noise
  l.stale_after_s = 0.1;
  l.stuck_after_s = 2.01;
  l.stuck_epsilon = 1e-4;
  return l;
}

}  // namespace

TEST_GROUP(SignalMonitor){};

TEST(SignalMonitor, NeverReceivedIsStale) {
  SignalMonitor m(depth_limits());
  LONGS_EQUAL(kStale, m.evaluate(0.0, -1.0, 0.0));
}

TEST(SignalMonitor, StaleOnceTheLastFrameIsOlderThanTheLimit) {
  SignalMonitor m(depth_limits());
  LONGS_EQUAL(0, m.evaluate(10.0, 1.00, 1.00));
  LONGS_EQUAL(0, m.evaluate(10.0, 1.00, 1.09));
  LONGS_EQUAL(kStale, m.evaluate(10.0, 1.00, 1.12));
}

TEST(SignalMonitor, NonFiniteAndOutOfRange) {
  SignalMonitor m(depth_limits());
  LONGS_EQUAL(kNonFinite, m.evaluate(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0));
  LONGS_EQUAL(kOutOfRange, m.evaluate(301.0, 0.02, 0.02));
  SignalMonitor shallow(depth_limits());
  LONGS_EQUAL(kOutOfRange, shallow.evaluate(-1.5, 0.04, 0.04));
}

TEST(SignalMonitor, AFiveMetreJumpInOneCycleIsARateFault) {
  SignalMonitor m(depth_limits());
  double t = 0.0;
  for (int k = 0; k < 10; ++k, t += kPeriod) LONGS_EQUAL(0, m.evaluate(10.0 + 0.01 * k, t, t));
  LONGS_EQUAL(kRate, m.evaluate(15.1, t, t));
  t += kPeriod;
  LONGS_EQUAL(0, m.evaluate(15.11, t, t));  // the next sample continues from the new value
}

TEST(SignalMonitor, FrozenValueIsStuckAfterTheConfiguredTime) {
  SignalMonitor m(depth_limits());
  std::uint8_t last = 0;
  int first_stuck = -1;
  for (int k = 0; k < 200; ++k) {
    const double t = k * kPeriod;
    last = m.evaluate(12.3456, t, t);
    if (last == kStuck && first_stuck < 0) first_stuck = k;
  }
  LONGS_EQUAL(kStuck, last);
  LONGS_EQUAL(101, first_stuck);  // the first sample more than 2.01 s after the run began (2.02 s)
}

// No false alarm on a nominal noisy signal: a 30-minute dive profile at 0.5 m/s with 2 cm of
// white noise (the default scenario's pressure sensor) raises no check on any cycle.
TEST(SignalMonitor, NominalNoisyDepthForThirtyMinutesRaisesNothing) {
  SignalMonitor m(depth_limits());
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> noise(0.0, 0.02);
  double t = 0.0;
  int alarms = 0;
  for (int k = 0; k < 30 * 60 * 50; ++k, t += kPeriod) {
    const double truth = 25.0 + 20.0 * std::sin(t / 120.0);  // 5..45 m, |rate| <= 0.17 m/s
    if (m.evaluate(truth + noise(rng), t, t) != 0) ++alarms;
  }
  LONGS_EQUAL(0, alarms);
}

TEST(SignalMonitor, HeldSampleBetweenFramesIsNotARateOrStuckEvent) {
  SignalMonitor m(depth_limits());
  // A 25 Hz sensor read by a 50 Hz cycle: every other cycle sees the same (not fresh) sample.
  double t = 0.0;
  for (int k = 0; k < 400; ++k, t += kPeriod) {
    const double stamp = std::floor(k / 2.0) * 2.0 * kPeriod;
    const double value = 10.0 + 0.001 * std::floor(k / 2.0);
    LONGS_EQUAL(0, m.evaluate(value, stamp, t));
  }
}
