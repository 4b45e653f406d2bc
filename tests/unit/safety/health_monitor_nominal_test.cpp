// No false alarm: 30 minutes (90 000 cycles at 50 Hz) of the default SIL scenario's nominal
// noisy signals with the default config must raise no fault at all. The vehicle dives and climbs
// between 5 m and 45 m at 0.3 m/s with 60 s holds; sensors as in sil/scenarios/default.toml:
// depth 2 cm noise quantised to 1 cm at 10 Hz (held for five frames), pitch 0.002 rad, gyro
// 0.002 rad/s with 0.001 rad/s bias, plane feedback following the model quantised to 1 mrad,
// thruster at the expected rpm +-1, echo sounders 5 cm at 5 Hz, heartbeats every second,
// mission frames at 10 Hz. Seeded, so a failure is reproducible.
#include <cmath>
#include <cstdint>
#include <random>

#include "health_monitor_bench.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::safety;
using namespace divepilot::safety::test;

namespace {

double quantise(double v, double q) { return std::round(v / q) * q; }

// Depth profile (m) and its rate: 5 -> 45 -> 5 m at 0.3 m/s with 60 s holds; 386.7 s a period.
struct Profile {
  static constexpr double kRate = 0.3;
  static constexpr double kTravel = 40.0 / kRate;
  static constexpr double kHold = 60.0;
  static constexpr double kPeriodS = 2.0 * (kTravel + kHold);
  double depth(double t) const {
    const double p = std::fmod(t, kPeriodS);
    if (p < kHold) return 5.0;
    if (p < kHold + kTravel) return 5.0 + kRate * (p - kHold);
    if (p < 2.0 * kHold + kTravel) return 45.0;
    return 45.0 - kRate * (p - 2.0 * kHold - kTravel);
  }
};

}  // namespace

TEST_GROUP(HealthMonitorNominal){};

TEST(HealthMonitorNominal, ThirtyMinutesOfTheDefaultScenarioRaiseNothing) {
  Bench b;
  b.dither = false;  // the noise does it
  b.obs.altitude_needed = true;  // and the echo sounders must hold their lock throughout
  b.start();

  std::mt19937_64 rng(20260701);
  std::normal_distribution<double> depth_noise(0.0, 0.02);
  std::normal_distribution<double> pitch_noise(0.0, 0.002);
  std::normal_distribution<double> gyro_noise(0.0, 0.002);
  std::normal_distribution<double> echo_noise(0.0, 0.05);
  std::uniform_int_distribution<int> rpm_noise(-1, 1);
  const Profile profile;
  constexpr double kSeabed = 80.0;

  double pitch_truth = 0.0;
  double depth_sample = 0.0;
  double echo_sample = 0.0;
  int invalid_depth = 0;
  int invalid_attitude = 0;
  double worst_rate_error = 0.0;  // 5 s (5 time constants) or more after a change of the rate
  double last_dz = 0.0;
  double rate_steady_since = 0.0;
  for (int k = 0; k < 90000; ++k) {
    const double t = t_of(k);
    const double z = profile.depth(t);
    const double dz = (profile.depth(t + kPeriod) - z) / kPeriod;
    if (k % 5 == 0) depth_sample = quantise(z + depth_noise(rng), 0.01);
    if (k % 10 == 0) echo_sample = kSeabed - z + echo_noise(rng);
    // Nose down 0.15 rad per 0.3 m/s of descent, reached with a 2 s lag.
    const double pitch_target = -0.5 * dz;
    const double pitch_rate = (pitch_target - pitch_truth) / 2.0;
    pitch_truth += pitch_rate * kPeriod;
    const double plane_model = 0.05 * std::sin(0.3 * t) + 0.2 * (pitch_target - pitch_truth);

    b.depth_m = depth_sample;
    b.pitch_rad = pitch_truth + pitch_noise(rng);
    b.q_rad_s = pitch_rate + 0.001 + gyro_noise(rng);
    b.obs.plane_expected_rad = plane_model;
    b.plane_rad = quantise(plane_model, 0.001);
    b.obs.thruster_expected_rpm = 1500.0;
    b.rpm = 1500.0 + rpm_noise(rng);
    b.range_down_m = echo_sample;
    b.range_ahead_m = echo_sample / std::cos(0.5236);  // 30 deg beam
    const HealthReport& r = b.step();
    if (!r.depth_valid) ++invalid_depth;
    if (!r.attitude_valid) ++invalid_attitude;
    if (std::fabs(dz - last_dz) > 1e-6) rate_steady_since = t;
    last_dz = dz;
    if (t - rate_steady_since > 5.0) {
      worst_rate_error = std::fmax(worst_rate_error, std::fabs(r.depth_rate_m_s - dz));
    }
  }
  LONGS_EQUAL(0, b.ever_raised);
  LONGS_EQUAL(0, b.report().active);
  LONGS_EQUAL(0, invalid_depth);
  LONGS_EQUAL(0, invalid_attitude);
  for (std::size_t i = 0; i < kFaultCount; ++i) {
    LONGS_EQUAL(0, b.hm.latch(static_cast<FaultId>(i)).times_raised());
  }
  // Away from the corners the rate error is the depth noise through the filter: the 2 cm, 10 Hz
  // noise differenced and low-passed with tau = 1 s. This bounds the max-depth prediction's
  // noise: about 0.03 m/s sd, so 0.1 m/s at worst over 30 min (seen: 0.098), 0.5 m over the 5 s
  // horizon.
  CHECK(worst_rate_error < 0.15);
}
