// The depth-rate limit that follows the vehicle's speed (guidance.speed_per_rpm_m_s): on REMUS 100's
// linear model at 1500 rpm the reference of a 30 m step dives at U sin(max_pitch) =
// 1.5463 sin(20 deg) = 0.5289 m/s, never faster; without the key at the fixed 0.3 m/s. With a
// speed log fitted, U is the log's while it is valid, the rpm estimate when it is not.
#include <cmath>
#include <cstdint>
#include <optional>

#include "autopilot/autopilot.hpp"
#include "autopilot_bench.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;

namespace {

// The peak rate of the depth reference over a 30 m step (10 -> 40 m), flown by the plain SMC.
// log_m_s: a fitted speed log reporting this speed every cycle; nullopt with fitted_log: a
// fitted log that never answers.
struct Flight {
  double peak_rate{0.0};
  double peak_rate_after_40s{0.0};
  autopilot::SpeedSource last_source{autopilot::SpeedSource::none};
  bool speed_invalid{false};
};

Flight fly_step(double speed_per_rpm, bool fitted_log, std::optional<double> log_m_s, double log_until_s = 1e9,
                double gyro_until_s = 1e9, double degraded_max_pitch_deg = 0.0) {
  autopilot::AutopilotConfig c = test::cristi1990_config();
  c.model = model::DivePlaneModel{0.36975, 0.70353, -1.75094, 1.5463};  // REMUS 100 at 1500 rpm, metres
  c.params<control::SmcLaw>().poles = {0.0, -0.2, -0.22};
  c.params<control::SmcLaw>().gains = control::SlidingModeGains{0.5, 0.3, 0.2618};
  c.start.cruise_rpm = 1500.0;
  c.thruster.rpm_max = 1525.0;
  c.start.depth_setpoint_m = 40.0;
  c.guidance.enabled = true;
  c.guidance.lambda_rad_s = 1.0;
  c.guidance.max_depth_rate_m_s = 0.3;
  c.guidance.speed_per_rpm_m_s = speed_per_rpm;
  c.guidance.degraded_max_pitch_rad = degraded_max_pitch_deg * M_PI / 180.0;
  c.health.speed_log_fitted = fitted_log;
  autopilot::Autopilot ap;
  CHECK(ap.init(c).ok());
  test::LinearPlant p{c.model};
  p.x(2) = 10.0;
  autopilot::Outputs out{};
  double peak = 0.0, previous = 10.0;
  Flight f;
  for (int k = 0; k < 6000; ++k) {  // 120 s
    const double t = k * test::kPeriod;
    autopilot::Inputs in = test::sense(p, c, t, static_cast<std::uint32_t>(k), t < gyro_until_s, k > 0 ? &out : nullptr);
    // 1 mm/s of dither: a log that repeats itself exactly for 10 s is stuck.
    if (log_m_s && in.time_s < log_until_s) in.speed_log = {*log_m_s + ((k & 1) != 0 ? 0.001 : 0.0), in.time_s};
    out = ap.step(in);
    f.speed_invalid = f.speed_invalid || safety::has(out.faults, safety::FaultId::speed_invalid);
    p.step(out.plane_cmd_rad, test::kPeriod);
    const double rate = (out.depth_reference_m - previous) / test::kPeriod;
    if (k > 0) peak = std::fmax(peak, rate);
    if (k * test::kPeriod >= 40.0) f.peak_rate_after_40s = std::fmax(f.peak_rate_after_40s, rate);
    previous = out.depth_reference_m;
  }
  f.peak_rate = peak;
  f.last_source = out.speed_source;
  return f;
}

double peak_reference_rate(double speed_per_rpm) { return fly_step(speed_per_rpm, false, std::nullopt).peak_rate; }

}  // namespace

TEST_GROUP(SpeedGuidance){};

TEST(SpeedGuidance, TheReferenceDivesAtWhatThePitchLimitAllowsAtTheVehiclesSpeed) {
  const double expected = 1500.0 * (1.5463 / 1500.0) * std::sin(20.0 * M_PI / 180.0);  // 0.5289 m/s
  const double peak = peak_reference_rate(1.5463 / 1500.0);
  CHECK_TEXT(peak <= expected * (1.0 + 1e-9), std::to_string(peak).c_str());
  DOUBLES_EQUAL(expected, peak, 1e-3);
}

TEST(SpeedGuidance, WithoutASpeedTheFixedLimitHolds) {
  DOUBLES_EQUAL(0.3, peak_reference_rate(0.0), 1e-3);
}

TEST(SpeedGuidance, TheFixedLimitIsTheFloorOfASlowVehicle) {
  // 1500 rpm x 1e-4 m/s per rpm = 0.15 m/s: U sin(20 deg) = 0.05 m/s is below the 0.3 m/s floor.
  DOUBLES_EQUAL(0.3, peak_reference_rate(1e-4), 1e-3);
}

TEST(SpeedGuidance, AFittedSpeedLogSetsTheRateByTheMeasuredSpeed) {
  // The log says 2.0 m/s (a vehicle faster than its rpm suggests): 2.0 sin(20 deg) = 0.6840 m/s.
  const Flight f = fly_step(1.5463 / 1500.0, true, 2.0);
  DOUBLES_EQUAL(2.0 * std::sin(20.0 * M_PI / 180.0), f.peak_rate, 2e-3);  // not the rpm 0.5289
  CHECK(f.last_source == autopilot::SpeedSource::log);
  CHECK_FALSE(f.speed_invalid);
}

TEST(SpeedGuidance, ALostSpeedLogFallsBackToTheRpmEstimate) {
  // Fitted but silent: speed_invalid, and the rate is the rpm estimate's 0.5289 m/s.
  const Flight f = fly_step(1.5463 / 1500.0, true, std::nullopt);
  CHECK(f.speed_invalid);
  CHECK(f.last_source == autopilot::SpeedSource::rpm);
  DOUBLES_EQUAL(1.5463 * std::sin(20.0 * M_PI / 180.0), f.peak_rate, 1e-3);
}

TEST(SpeedGuidance, ALogThatIsNotFittedIsIgnored) {
  const Flight f = fly_step(1.5463 / 1500.0, false, 2.0);
  CHECK(f.last_source == autopilot::SpeedSource::rpm);
  DOUBLES_EQUAL(1.5463 * std::sin(20.0 * M_PI / 180.0), f.peak_rate, 1e-3);
}

TEST(SpeedGuidance, NeitherLogNorRpmEstimateIsNoSpeed) {
  const Flight f = fly_step(0.0, true, std::nullopt);
  CHECK(f.last_source == autopilot::SpeedSource::none);
  DOUBLES_EQUAL(0.3, f.peak_rate, 1e-3);
}

TEST(SpeedGuidance, ALogLostInFlightWithoutAnRpmEstimateGivesTheConfiguredLimitBack) {
  // 2.0 m/s for the first 20 s (13.7 m of the 30 m at 0.684 m/s), then silent: from then on the
  // fixed 0.3 m/s, not the last measured limit (the remaining 16 m take another 54 s).
  const Flight f = fly_step(0.0, true, 2.0, 20.0);
  DOUBLES_EQUAL(2.0 * std::sin(20.0 * M_PI / 180.0), f.peak_rate, 2e-3);
  DOUBLES_EQUAL(0.3, f.peak_rate_after_40s, 1e-3);
  CHECK(f.speed_invalid);
  CHECK(f.last_source == autopilot::SpeedSource::none);
}

TEST(SpeedGuidance, OnTheDepthOnlyObserverTheDiveIsAsSteepAsTheDegradedPitchLimit) {
  // Gyro lost at 2 s (failsafe.attitude_lost = "degrade", the policy's default): from then on the
  // reference dives at U sin(10 deg) = 1.5463 x 0.17365 = 0.2685 m/s, the floor scaled alike
  // (0.3 sin 10 / sin 20 = 0.152 m/s) below it.
  const Flight f = fly_step(1.5463 / 1500.0, false, std::nullopt, 1e9, 2.0, 10.0);
  DOUBLES_EQUAL(1.5463 * std::sin(10.0 * M_PI / 180.0), f.peak_rate_after_40s, 1e-3);
  // The key absent: the same flight dives at the full limit.
  const Flight full = fly_step(1.5463 / 1500.0, false, std::nullopt, 1e9, 2.0, 0.0);
  DOUBLES_EQUAL(1.5463 * std::sin(20.0 * M_PI / 180.0), full.peak_rate_after_40s, 1e-3);
  // With the gyro the degraded limit does not apply.
  DOUBLES_EQUAL(1.5463 * std::sin(20.0 * M_PI / 180.0),
                fly_step(1.5463 / 1500.0, false, std::nullopt, 1e9, 1e9, 10.0).peak_rate_after_40s, 1e-3);
}

TEST(SpeedGuidance, WithoutASpeedOnTheObserverTheFloorIsScaledByThePitchLimits) {
  const Flight f = fly_step(0.0, false, std::nullopt, 1e9, 2.0, 10.0);
  DOUBLES_EQUAL(0.3 * std::sin(10.0 * M_PI / 180.0) / std::sin(20.0 * M_PI / 180.0), f.peak_rate_after_40s, 1e-3);
}
