// The on-line measurement of the encounter frequency (control/nmp/wave_frequency.hpp).
#include <cmath>
#include <string>

#include "control/nmp/wave_frequency.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::control;

namespace {

constexpr double kDt = 0.02;

// Deterministic noise, uniform in [-1, 1).
struct Lcg {
  unsigned s{7U};
  double next() {
    s = s * 1664525U + 1013904223U;
    return static_cast<double>(s >> 8U) * (2.0 / 16777216.0) - 1.0;
  }
};

}  // namespace

TEST_GROUP(WaveFrequency){};

// A plane oscillating 0.03 rad at 0.657 rad/s about a trim of -0.1 rad, with noise of +-0.005 rad:
// the estimate is valid after 90 s (six periods of 9.56 s and the first crossing) and within 2 % of 0.657.
TEST(WaveFrequency, FindsTheFrequencyOfANoisySinusoidAboutATrim) {
  WaveFrequencyEstimator e;
  CHECK(e.init(WaveFrequencyParams{}, kDt).ok());
  Lcg n;
  bool seen = false;
  for (int k = 0; k * kDt < 150.0; ++k) {
    const double t = k * kDt;
    e.update(-0.1 + 0.03 * std::sin(0.657 * t) + 0.005 * n.next());
    if (t >= 90.0) {
      CHECK_TEXT(e.valid(), std::to_string(t).c_str());
      seen = true;
    }
  }
  CHECK(seen);
  DOUBLES_EQUAL(0.657, e.omega(), 0.02 * 0.657);
  DOUBLES_EQUAL(0.03, e.amplitude(), 0.006);
}

// No sinusoid, no estimate: a step of the trim, noise alone, a sinusoid outside the band; and a
// sea that calms down loses its estimate.
TEST(WaveFrequency, NoSinusoidNoEstimate) {
  Lcg n;
  for (int c = 0; c < 3; ++c) {
    WaveFrequencyEstimator e;
    CHECK(e.init(WaveFrequencyParams{}, kDt).ok());
    for (int k = 0; k * kDt < 200.0; ++k) {
      const double t = k * kDt;
      const double x = c == 0 ? (t > 20.0 ? 0.1 : 0.0) + 0.001 * n.next()
                       : c == 1 ? 0.004 * n.next()
                                : 0.03 * std::sin(3.0 * t);
      e.update(x);
      CHECK_TEXT(!e.valid(), (std::to_string(c) + " at " + std::to_string(t)).c_str());
    }
  }
  WaveFrequencyEstimator e;
  CHECK(e.init(WaveFrequencyParams{}, kDt).ok());
  for (int k = 0; k * kDt < 300.0; ++k) {
    const double t = k * kDt;
    e.update(t < 120.0 ? 0.03 * std::sin(0.6 * t) : 0.0005 * n.next());
    if (std::fabs(t - 119.0) < 1e-9) CHECK(e.valid());
  }
  CHECK(!e.valid());
  DOUBLES_EQUAL(0.6, e.omega(), 0.012);  // the last estimate is kept
}

TEST(WaveFrequency, BadParametersAreRefused) {
  WaveFrequencyEstimator e;
  for (int bad = 0; bad < 5; ++bad) {
    WaveFrequencyParams p;
    if (bad == 0) p.max_rad_s = p.min_rad_s;
    if (bad == 1) p.min_amplitude = 0.0;
    if (bad == 2) p.periods = 1;
    if (bad == 3) p.periods = WaveFrequencyEstimator::kMaxPeriods + 1;
    if (bad == 4) p.highpass_s = std::nan("");
    CHECK_TEXT(!e.init(p, kDt).ok(), std::to_string(bad).c_str());
  }
  CHECK(!e.init(WaveFrequencyParams{}, 0.0).ok());
}
