// The depth-rate limit that follows the vehicle's speed (guidance.speed_per_rpm_m_s): on REMUS 100's
// linear model at 1500 rpm the reference of a 30 m step dives at U sin(max_pitch) =
// 1.5463 sin(20 deg) = 0.5289 m/s, never faster; without the key at the fixed 0.3 m/s.
#include <cmath>
#include <cstdint>

#include "autopilot/autopilot.hpp"
#include "autopilot_bench.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;

namespace {

// The peak rate of the depth reference over a 30 m step (10 -> 40 m), flown by the plain SMC.
double peak_reference_rate(double speed_per_rpm) {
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
  autopilot::Autopilot ap;
  CHECK(ap.init(c).ok());
  test::LinearPlant p{c.model};
  p.x(2) = 10.0;
  autopilot::Outputs out{};
  double peak = 0.0, previous = 10.0;
  for (int k = 0; k < 6000; ++k) {  // 120 s
    out = ap.step(test::sense(p, c, k * test::kPeriod, static_cast<std::uint32_t>(k), true, k > 0 ? &out : nullptr));
    p.step(out.plane_cmd_rad, test::kPeriod);
    if (k > 0) peak = std::fmax(peak, (out.depth_reference_m - previous) / test::kPeriod);
    previous = out.depth_reference_m;
  }
  return peak;
}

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
