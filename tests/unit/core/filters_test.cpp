#include <cmath>
#include <limits>

#include "core/low_pass.hpp"
#include "core/rate_limiter.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::core;

TEST_GROUP(Filters){};

TEST(Filters, RateLimiterMovesAtMostRateTimesPeriod) {
  RateLimiter r(0.5, 0.02);  // 0.5 rad/s at 50 Hz: 0.01 rad per step
  DOUBLES_EQUAL(0.01, r.step(0.4), 1e-15);
  DOUBLES_EQUAL(0.02, r.step(0.4), 1e-15);
  for (int i = 0; i < 100; ++i) r.step(0.4);
  DOUBLES_EQUAL(0.4, r.value(), 1e-15);   // reached, no overshoot
  DOUBLES_EQUAL(0.39, r.step(-1.0), 1e-15);
}

TEST(Filters, RateLimiterHoldsOnNan) {
  RateLimiter r(1.0, 0.1, 0.3);
  DOUBLES_EQUAL(0.3, r.step(std::numeric_limits<double>::quiet_NaN()), 0.0);
}

TEST(Filters, LowPassStepResponseIsExactExponential) {
  const double tau = 0.5, t = 0.02;
  LowPass f(tau, t);
  for (int k = 1; k <= 50; ++k) {
    const double y = f.step(2.0);
    DOUBLES_EQUAL(2.0 * (1.0 - std::exp(-k * t / tau)), y, 1e-13);
  }
}

TEST(Filters, LowPassWithoutTimeConstantPassesThrough) {
  LowPass f(0.0, 0.02);
  DOUBLES_EQUAL(1.25, f.step(1.25), 0.0);
}
