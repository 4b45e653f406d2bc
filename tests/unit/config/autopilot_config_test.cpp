#include <cmath>
#include <string>

#include "app/config/autopilot_config.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::app::config;

TEST_GROUP(AutopilotConfig){};

TEST(AutopilotConfig, ExampleFileGivesSeedSectionVIValues) {
  AutopilotConfig c;
  const auto r = load_autopilot_config(DIVEPILOT_EXAMPLE_CONFIG, c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  DOUBLES_EQUAL(0.7, c.model.a1, 0.0);
  DOUBLES_EQUAL(-0.035, c.model.b, 0.0);
  DOUBLES_EQUAL(6.0, c.model.u0, 0.0);
  DOUBLES_EQUAL(-0.27, c.smc_poles[2].real(), 0.0);
  DOUBLES_EQUAL(0.4, c.smc.plane_limit_rad, 0.0);
  CHECK(c.measured.depth && !c.measured.pitch_rate && !c.measured.pitch);
  CHECK(c.state_source == StateSource::measured);
}

TEST(AutopilotConfig, ComplexPolesAndObservedSource) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config(
      "[smc]\npoles_per_s = [0.0, [-0.3, 0.2], [-0.3, -0.2]]\nstate_source = \"observed\"\n"
      "[observer]\nmeasured = [\"theta\", \"z\"]\n",
      "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  DOUBLES_EQUAL(0.2, c.smc_poles[1].imag(), 0.0);
  CHECK(c.state_source == StateSource::observed);
  CHECK(c.measured.pitch && c.measured.depth && !c.measured.pitch_rate);
}

TEST(AutopilotConfig, OutOfRangeValueNamesKeyValueAndRange) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config("[smc]\nplane_limit_rad = 3.0\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("smc.plane_limit_rad", r.message.c_str());
  STRCMP_CONTAINS("3", r.message.c_str());
  STRCMP_CONTAINS("0 .. 1.6 rad", r.message.c_str());
  DOUBLES_EQUAL(0.4, c.smc.plane_limit_rad, 0.0);  // unchanged on failure
}

TEST(AutopilotConfig, ZeroPlaneEffectivenessIsRejected) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config("[vehicle.linear_model]\nb_per_s2_rad = 0\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("vehicle.linear_model.b_per_s2_rad", r.message.c_str());
}

TEST(AutopilotConfig, SyntaxErrorIsReportedWithLine) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config("[smc]\nkn_rad = = 4\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:2", r.message.c_str());
}

TEST(AutopilotConfig, IdentificationAndAdaptiveSections) {
  AutopilotConfig c;
  const auto r = load_autopilot_config(DIVEPILOT_EXAMPLE_CONFIG, c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  LONGS_EQUAL(25, c.identification.decimation);
  DOUBLES_EQUAL(1e-8, c.identification.residual_ms_max, 1e-20);  // (1e-4 rad/s)^2
  DOUBLES_EQUAL(-1e-4, c.identification.continuous_upper.b, 0.0);
  DOUBLES_EQUAL(2.0, c.identification.rls.upper(0), 0.0);
  // The RLS start is the ZOH equivalent of the model at T_id = 0.5 s: a1 = e^(s1 T) + e^(s2 T).
  const double s1 = 0.5 * (-0.7 + std::sqrt(0.37)), s2 = 0.5 * (-0.7 - std::sqrt(0.37));
  DOUBLES_EQUAL(std::exp(s1 * 0.5) + std::exp(s2 * 0.5), c.identification.initial.a1, 1e-12);
  DOUBLES_EQUAL(-0.5, c.adaptive_poles[0].real(), 0.0);
  DOUBLES_EQUAL(-20.3, c.adaptive.k_lower(0), 0.0);
  DOUBLES_EQUAL(0.5, c.adaptive.mu, 0.0);
}

TEST(AutopilotConfig, AdaptiveBoundsMustBeOrdered) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config("[adaptive_smc]\nk_lower = [0, 0, 0]\nk_upper = [1, -1, 1]\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("adaptive_smc.k_upper", r.message.c_str());
}

TEST(AutopilotConfig, UnknownKeyIsAnErrorNamingItsLine) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config("[smc]\nkn_rad = 4\nphi_typo = 0.3\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:3: smc.phi_typo: unknown key", r.message.c_str());
}

TEST(AutopilotConfig, ValueErrorsCarryTheLineOfTheKey) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config("[cycle]\nperiod_s = 0.02\n[smc]\n\nkn_rad = -1\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:5: smc.kn_rad", r.message.c_str());
}

TEST(AutopilotConfig, TheAppTableIsLeftToTheFlightBinary) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config("[app]\ncan_interface = \"vcan0\"\nanything = 1\n", "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
}

TEST(AutopilotConfig, LawWaterEnvelopeTimeoutsAndStart) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config(
      "[autopilot]\nlaw = \"self_tuning_smc\"\n"
      "[water]\ndensity_kg_m3 = 1000.0\nsurface_pressure_pa = 100000\n"
      "[envelope]\nmax_depth_m = 40.0\n"
      "[timeouts]\nsensor_stale_s = 0.2\n"
      "[start]\nmode = \"depth\"\ndepth_setpoint_m = 5.0\ncruise_rpm = 1500\n",
      "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  CHECK(c.law == Law::self_tuning_smc);
  DOUBLES_EQUAL(1000.0, c.water.density_kg_m3, 0.0);
  DOUBLES_EQUAL(100000.0, c.water.surface_pressure_pa, 0.0);
  DOUBLES_EQUAL(40.0, c.envelope.max_depth_m, 0.0);
  DOUBLES_EQUAL(0.2, c.timeouts.sensor_stale_s, 0.0);
  CHECK(c.start.mode == divepilot::autopilot::Mode::depth);
  DOUBLES_EQUAL(5.0, c.start.depth_setpoint_m, 0.0);
  DOUBLES_EQUAL(1500.0, c.start.cruise_rpm, 0.0);
}

TEST(AutopilotConfig, UnknownLawNamesTheAcceptedOnes) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config("[autopilot]\nlaw = \"pid\"\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("autopilot.law: value \"pid\"", r.message.c_str());
  STRCMP_CONTAINS("\"smc\", \"adaptive_smc\", \"self_tuning_smc\"", r.message.c_str());
}

TEST(AutopilotConfig, GuidanceSection) {
  AutopilotConfig c;
  auto r = parse_autopilot_config("[guidance]\nenabled = true\nlambda_rad_s = 0.4\nmax_depth_rate_m_s = 0.25\n",
                                  "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  CHECK(c.guidance.enabled);
  DOUBLES_EQUAL(0.4, c.guidance.lambda_rad_s, 0.0);
  DOUBLES_EQUAL(0.25, c.guidance.max_depth_rate_m_s, 0.0);
  r = parse_autopilot_config("[guidance]\nenabled = 1\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("guidance.enabled: not a boolean", r.message.c_str());
}
