#include <cmath>
#include <vector>

#include "physics/depth_sensor.hpp"
#include "physics/echo_sounder.hpp"
#include "physics/pitch_rate_gyro.hpp"
#include "physics/sensor_channel.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;

namespace {

struct Stats {
  double mean = 0.0;
  double sd = 0.0;
};

// Samples a channel at 50 Hz calls for n fresh samples of a constant truth.
Stats measure(SensorChannel& ch, double truth, int n) {
  double sum = 0.0, sum2 = 0.0;
  int got = 0;
  for (int k = 1; got < n; ++k) {
    ch.update(k * 0.02, 0.02, truth);
    if (!ch.reading().fresh) continue;
    const double e = ch.reading().value - truth;
    sum += e;
    sum2 += e * e;
    ++got;
  }
  Stats s;
  s.mean = sum / n;
  s.sd = std::sqrt(sum2 / n - s.mean * s.mean);
  return s;
}

}  // namespace

TEST_GROUP(Sensors){};

// 100 000 samples: the mean is known to σ/√N = 3e-4, the sd to σ/√(2N) = 2e-4 (1 sigma).
TEST(Sensors, MeasuredNoiseAndBiasMatchTheConfiguration) {
  SensorChannelConfig c;
  c.noise_sd = 0.1;
  c.bias = 0.3;
  c.seed = 11;
  SensorChannel ch(c);
  const Stats s = measure(ch, 5.0, 100000);
  DOUBLES_EQUAL(0.3, s.mean, 0.0015);
  DOUBLES_EQUAL(0.1, s.sd, 0.0015);
}

// Quantum q with noise σ: output on the grid, variance σ² + q²/12 (Sheppard's correction holds
// for σ ≳ q/2, here σ = q).
TEST(Sensors, QuantisationPutsSamplesOnTheGridWithSheppardVariance) {
  SensorChannelConfig c;
  c.noise_sd = 0.05;
  c.quantum = 0.05;
  c.seed = 12;
  SensorChannel ch(c);
  const Stats s = measure(ch, 1.013, 100000);
  DOUBLES_EQUAL(std::sqrt(0.05 * 0.05 + 0.05 * 0.05 / 12.0), s.sd, 0.001);
  const double v = ch.reading().value / 0.05;
  DOUBLES_EQUAL(std::round(v), v, 1e-9);
  SensorChannelConfig nq;
  nq.quantum = 0.05;
  SensorChannel plain(nq);
  plain.update(0.0, 0.0, 1.013);
  DOUBLES_EQUAL(1.0, plain.reading().value, 1e-12);  // |error| ≤ q/2 without noise
}

TEST(Sensors, RateDecimatesTheControlSteps) {
  SensorChannelConfig c;
  c.rate_hz = 10.0;
  SensorChannel ch(c);
  int fresh = 0;
  for (int k = 0; k <= 500; ++k) {  // 10 s at 50 Hz calls, t = 0 included
    ch.update(k * 0.02, 0.02, 1.0);
    fresh += ch.reading().fresh ? 1 : 0;
  }
  LONGS_EQUAL(101, fresh);
}

TEST(Sensors, LagIsFirstOrder) {
  SensorChannelConfig c;
  c.lag_s = 0.5;
  SensorChannel ch(c);
  ch.update(0.0, 0.0, 0.0);
  for (int k = 1; k <= 25; ++k) ch.update(k * 0.02, 0.02, 1.0);
  DOUBLES_EQUAL(1.0 - std::exp(-1.0), ch.reading().value, 1e-12);
}

TEST(Sensors, ScheduledDropoutInvalidatesSamples) {
  SensorChannelConfig c;
  c.dropouts = {{1.0, 2.0}};
  SensorChannel ch(c);
  ch.update(0.98, 0.02, 1.0);
  CHECK(ch.reading().valid);
  ch.update(1.0, 0.02, 1.0);
  CHECK_FALSE(ch.reading().valid);
  ch.update(1.98, 0.02, 1.0);
  CHECK_FALSE(ch.reading().valid);
  ch.update(2.0, 0.02, 1.0);
  CHECK(ch.reading().valid);
}

// Bias random walk σ_b = 1e-4 rad/s/√s: increments over 1 s have sd 1e-4 (2 000 windows: ±3 %).
TEST(Sensors, GyroBiasWalkGrowsAsTheSquareRootOfTime) {
  PitchRateGyroConfig c;
  c.bias_random_walk = 1e-4;
  c.channel.seed = 5;
  PitchRateGyro g(c);
  double last = 0.0, sum2 = 0.0;
  for (int k = 1; k <= 100000; ++k) {
    g.update(k * 0.02, 0.02, 0.0);
    if (k % 50 == 0) {
      const double d = g.drifting_bias_rad_s() - last;
      sum2 += d * d;
      last = g.drifting_bias_rad_s();
    }
  }
  DOUBLES_EQUAL(1e-4, std::sqrt(sum2 / 2000.0), 0.06e-4);
  DOUBLES_EQUAL(g.drifting_bias_rad_s(), g.reading().value, 1e-15);
}

// 10 m of sea water (1025 kg/m³) = 100 518 Pa gauge. A device that assumes 1000 kg/m³ reads
// 2.5 % deep; one whose atmosphere is 1000 Pa low reads 1000/(1025·9.80665) = 0.0995 m deep.
TEST(Sensors, DepthFromPressureCarriesDensityAndAtmosphereErrors) {
  DepthSensorConfig c;
  DepthSensor exact(c);
  exact.update(0.0, 0.0, 10.0);
  DOUBLES_EQUAL(10.0, exact.reading().value, 1e-12);
  DOUBLES_EQUAL(101325.0 + 1025.0 * 9.80665 * 10.0, exact.true_pressure_Pa(), 1e-6);
  c.assumed_density_kg_m3 = 1000.0;
  DepthSensor fresh_water(c);
  fresh_water.update(0.0, 0.0, 10.0);
  DOUBLES_EQUAL(10.25, fresh_water.reading().value, 1e-12);
  c.assumed_density_kg_m3 = 1025.0;
  c.assumed_atmosphere_Pa = 100325.0;
  DepthSensor offset(c);
  offset.update(0.0, 0.0, 10.0);
  DOUBLES_EQUAL(10.0 + 1000.0 / (1025.0 * 9.80665), offset.reading().value, 1e-12);
}

// Flat bed at 30 m, vehicle at 10 m: 20 m straight down, 20/cos 30° = 23.094 m on a 30° beam;
// nose-up 0.1 rad tilts the beam to 30° + 5.73°: 20/cos(0.62360) = 24.638 m.
TEST(Sensors, EchoSounderSlantRangeAndNoReturn) {
  const Seabed flat({{0.0, 30.0}, {1000.0, 30.0}});
  EchoSounderConfig c;
  c.max_range_m = 50.0;
  EchoSounder down(c);
  down.update(0.0, 0.0, 100.0, 10.0, 0.0, flat);
  DOUBLES_EQUAL(20.0, down.reading().value, 1e-12);
  c.beam_angle_rad = 30.0 * 3.141592653589793 / 180.0;
  EchoSounder ahead(c);
  ahead.update(0.0, 0.0, 100.0, 10.0, 0.0, flat);
  DOUBLES_EQUAL(20.0 / std::cos(c.beam_angle_rad), ahead.reading().value, 1e-9);
  ahead.update(0.2, 0.2, 100.0, 10.0, 0.1, flat);
  DOUBLES_EQUAL(20.0 / std::cos(c.beam_angle_rad + 0.1), ahead.reading().value, 1e-9);
  c.max_range_m = 22.0;
  EchoSounder short_range(c);
  short_range.update(0.0, 0.0, 100.0, 10.0, 0.0, flat);
  CHECK_FALSE(short_range.reading().valid);
  CHECK(short_range.reading().fresh);
}
