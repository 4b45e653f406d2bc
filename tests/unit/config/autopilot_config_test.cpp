#include <cmath>
#include <string>

#include "app/config/autopilot_config.hpp"
#include "autopilot/law_table.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::app::config;
namespace control = divepilot::control;

TEST_GROUP(AutopilotConfig){};

TEST(AutopilotConfig, ExampleFileGivesCristi1990SectionVIValues) {
  AutopilotConfig c;
  const auto r = load_autopilot_config(DIVEPILOT_EXAMPLE_CONFIG, c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  DOUBLES_EQUAL(0.7, c.model.a1, 0.0);
  DOUBLES_EQUAL(-0.035, c.model.b, 0.0);
  DOUBLES_EQUAL(6.0, c.model.u0, 0.0);
  DOUBLES_EQUAL(-0.27, c.params<control::SmcLaw>().poles[2].real(), 0.0);
  DOUBLES_EQUAL(0.4, c.params<control::SmcLaw>().gains.plane_limit_rad, 0.0);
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
  DOUBLES_EQUAL(0.2, c.params<control::SmcLaw>().poles[1].imag(), 0.0);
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
  DOUBLES_EQUAL(0.4, c.params<control::SmcLaw>().gains.plane_limit_rad, 0.0);  // unchanged on failure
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
  LONGS_EQUAL(25, c.params<control::SelfTuningSmcLaw>().decimation);
  DOUBLES_EQUAL(1e-8, c.params<control::SelfTuningSmcLaw>().residual_ms_max, 1e-20);  // (1e-4 rad/s)^2
  DOUBLES_EQUAL(-1e-4, c.params<control::SelfTuningSmcLaw>().continuous_upper.b, 0.0);
  DOUBLES_EQUAL(2.0, c.params<control::SelfTuningSmcLaw>().rls.upper(0), 0.0);
  // The law's design starts RLS from the ZOH equivalent of the model at T_id = 0.5 s:
  // a1 = e^(s1 T) + e^(s2 T), s1,2 the roots of s^2 + 0.7 s + 0.03.
  divepilot::autopilot::ControlLaw law;
  const auto& self_tuning = divepilot::autopilot::law_entry(divepilot::autopilot::law_id<control::SelfTuningSmcLaw>);
  CHECK(self_tuning.make(c, law).ok());
  const double s1 = 0.5 * (-0.7 + std::sqrt(0.37)), s2 = 0.5 * (-0.7 - std::sqrt(0.37));
  DOUBLES_EQUAL(std::exp(s1 * 0.5) + std::exp(s2 * 0.5),
                law.get<control::SelfTuningSmcLaw>()->rls().estimate()(0), 1e-12);
  DOUBLES_EQUAL(-0.5, c.params<control::AdaptiveSmcLaw>().poles[0].real(), 0.0);
  DOUBLES_EQUAL(-20.3, c.params<control::AdaptiveSmcLaw>().gains.k_lower(0), 0.0);
  DOUBLES_EQUAL(0.5, c.params<control::AdaptiveSmcLaw>().gains.mu, 0.0);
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
  STRCMP_CONTAINS("inline:3: key 'smc.phi_typo' = 0.3: unknown key; accepted the keys of [smc]: integral_pole_per_s, kn_rad, phi, plane_filter_s, plane_limit_rad, poles_per_s, reference_feedforward, state_source", r.message.c_str());
}

TEST(AutopilotConfig, ValueErrorsCarryTheLineOfTheKey) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config("[cycle]\nperiod_s = 0.02\n[smc]\n\nkn_rad = -1\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:5: key 'smc.kn_rad' = -1: out of range; accepted 0 .. 100 rad", r.message.c_str());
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
  CHECK(c.law == divepilot::autopilot::law_id<control::SelfTuningSmcLaw>);
  DOUBLES_EQUAL(1000.0, c.water.density_kg_m3, 0.0);
  DOUBLES_EQUAL(100000.0, c.water.surface_pressure_pa, 0.0);
  DOUBLES_EQUAL(40.0, c.envelope.max_depth_m, 0.0);
  DOUBLES_EQUAL(0.2, c.health.sensor_stale_s, 0.0);  // timeouts.sensor_stale_s: the former name
  CHECK(c.start.mode == divepilot::autopilot::Mode::depth);
  DOUBLES_EQUAL(5.0, c.start.depth_setpoint_m, 0.0);
  DOUBLES_EQUAL(1500.0, c.start.cruise_rpm, 0.0);
}

TEST(AutopilotConfig, UnknownLawNamesTheAcceptedOnes) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config("[autopilot]\nlaw = \"pid\"\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("key 'autopilot.law' = \"pid\": not a law of this build; accepted", r.message.c_str());
  STRCMP_CONTAINS("\"smc\", \"adaptive_smc\", \"self_tuning_smc\", \"pid_cascade\"", r.message.c_str());
  const auto f = parse_autopilot_config("[failsafe]\nfallback_law = 3\n", "inline", c);
  CHECK(!f.ok);
  STRCMP_CONTAINS("inline:2: key 'failsafe.fallback_law' = 3: not a string; accepted \"smc\", \"adaptive_smc\"", f.message.c_str());
}

// REMUS 100's 4-state model at 1.54 m/s (divepilot-design --vehicle sil/vehicles/remus100.toml
// --speed 1.54 --emit-config, 5 decimals).
const std::string kHeavePitchTable =
    "[vehicle.heave_pitch_model]\n"
    "a = [[-1.13918, 0.60431, 0.01324, 0.0], [4.76480, -0.50376, -0.70556, 0.0], [0.0, 1.0, 0.0, 0.0],"
    " [0.99853, 0.0, -1.54227, 0.0]]\n"
    "b = [-0.29730, -1.68206, 0.0, 0.0]\nspeed_m_s = 1.54\nmin_speed_m_s = 1.31\nmax_speed_m_s = 1.77\n";

// A law flying on the 4-state estimate without [vehicle.heave_pitch_model] is refused at load,
// naming the key that asks for it (the law or the fallback) and where the table comes from; with
// the table, observer.model = "auto" runs the 4-state observer, and "3state" is refused.
TEST(AutopilotConfig, ALawOnTheFourStateEstimateNeedsItsModel) {
  for (const char* key : {"[autopilot]\nlaw", "[failsafe]\nfallback_law"}) {
    AutopilotConfig c;
    const auto r = parse_autopilot_config(std::string(key) + " = \"inverse_servo\"\n", "inline", c);
    CHECK_FALSE(r.ok);
    const std::string k = std::string(key).substr(std::string(key).find('\n') + 1);
    STRCMP_CONTAINS((std::string(k == "law" ? "autopilot.law" : "failsafe.fallback_law") +
                     "' = \"inverse_servo\": \"inverse_servo\" flies on the 4-state estimate")
                        .c_str(),
                    r.message.c_str());
    STRCMP_CONTAINS("--emit-config", r.message.c_str());
    CHECK_TEXT(r.message.find('\n') == std::string::npos, r.message.c_str());
  }
  AutopilotConfig c;
  auto r = parse_autopilot_config("[autopilot]\nlaw = \"ismc\"\n" + kHeavePitchTable, "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  CHECK(divepilot::autopilot::runs_four_state_observer(c));
  c = AutopilotConfig{};
  r = parse_autopilot_config("[autopilot]\nlaw = \"smc\"\n" + kHeavePitchTable, "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  CHECK_FALSE(divepilot::autopilot::runs_four_state_observer(c));  // auto: the SMC needs no w
  c = AutopilotConfig{};
  r = parse_autopilot_config("[autopilot]\nlaw = \"ismc\"\n[observer]\nmodel = \"3state\"\n" + kHeavePitchTable,
                             "inline", c);
  CHECK_FALSE(r.ok);
  STRCMP_CONTAINS("observer.model", r.message.c_str());
}

// The two tables of the redefined-output laws: their keys reach the parameters, and each kind of
// bad value is one line naming the key and what it accepts.
TEST(AutopilotConfig, TheRedefinedOutputLawsTablesAreReadWithTheirRanges) {
  AutopilotConfig c;
  auto r = parse_autopilot_config(
      "[inverse_servo]\npoles_per_s = [-1, -2, -3, -4]\nservo_omega_rad_s = 0.657\nservo_weight = 0.003\n"
      "servo_effort = 2\npitch_poles_per_s = [-0.5, -0.6, -0.7]\noffset_feedforward = 0.5\nplane_filter_s = 0.1\n"
      "[ismc]\npoles_per_s = [-1, -2, -3]\nk1_per_s = 0.8\nk2_m_s3 = 0.05\nepsilon_m_s2 = 0.1\n",
      "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  const auto& inv = c.params<control::InverseServoLaw>();
  DOUBLES_EQUAL(-4.0, inv.depth.poles[3], 0.0);
  DOUBLES_EQUAL(0.657, inv.depth.servo_omega_rad_s, 0.0);
  DOUBLES_EQUAL(0.003, inv.depth.servo_weight, 0.0);
  DOUBLES_EQUAL(2.0, inv.depth.servo_effort, 0.0);
  DOUBLES_EQUAL(-0.7, inv.pitch.poles[2], 0.0);
  DOUBLES_EQUAL(0.5, inv.offset_feedforward, 0.0);
  DOUBLES_EQUAL(0.1, inv.plane_filter_s, 0.0);
  CHECK_FALSE(inv.depth.servo_auto);
  AutopilotConfig a;
  r = parse_autopilot_config("[inverse_servo]\nservo_omega_rad_s = \"auto\"\nservo_auto_min_rad_s = 0.4\n"
                             "servo_auto_max_rad_s = 1.2\nservo_auto_min_amplitude_rad = 0.02\n",
                             "inline", a);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  const auto& au = a.params<control::InverseServoLaw>().depth;
  CHECK(au.servo_auto);
  DOUBLES_EQUAL(0.4, au.wave.min_rad_s, 0.0);
  DOUBLES_EQUAL(1.2, au.wave.max_rad_s, 0.0);
  DOUBLES_EQUAL(0.02, au.wave.min_amplitude, 0.0);
  const auto& sm = c.params<control::IntegralSmcLaw>();
  DOUBLES_EQUAL(-3.0, sm.depth.poles[2], 0.0);
  DOUBLES_EQUAL(0.8, sm.depth.k1_per_s, 0.0);
  DOUBLES_EQUAL(0.05, sm.depth.k2_m_s3, 0.0);
  DOUBLES_EQUAL(0.1, sm.depth.epsilon_m_s2, 0.0);
  const char* bad[][2] = {
      {"[inverse_servo]\npoles_per_s = [-1, -2, -3]\n", "inverse_servo.poles_per_s"},
      {"[inverse_servo]\npoles_per_s = [-1, -2, -3, 0.5]\n", "inverse_servo.poles_per_s"},
      {"[inverse_servo]\npoles_per_s = \"fast\"\n", "inverse_servo.poles_per_s"},
      {"[inverse_servo]\nservo_omega_rad_s = -1.0\n", "inverse_servo.servo_omega_rad_s"},
      {"[inverse_servo]\nservo_omega_rad_s = nan\n", "inverse_servo.servo_omega_rad_s"},
      {"[inverse_servo]\nservo_weight = inf\n", "inverse_servo.servo_weight"},
      {"[inverse_servo]\noffset_feedforward = 2\n", "inverse_servo.offset_feedforward"},
      {"[inverse_servo]\npitch_poles_per_s = [-1, -2]\n", "inverse_servo.pitch_poles_per_s"},
      {"[ismc]\nk1_per_s = 0\n", "ismc.k1_per_s"},
      {"[ismc]\nepsilon_m_s2 = true\n", "ismc.epsilon_m_s2"},
      {"[ismc]\nk2_m_s3 = -0.1\n", "ismc.k2_m_s3"},
      {"[ismc]\nplane_filter_s = -0.1\n", "ismc.plane_filter_s"},
      {"[inverse_servo]\nservo_omega_rad_s = \"automatic\"\n", "inverse_servo.servo_omega_rad_s"},
      {"[inverse_servo]\nservo_omega_rad_s = \"\"\n", "inverse_servo.servo_omega_rad_s"},
      {"[inverse_servo]\nservo_omega_rad_s = [0.6]\n", "inverse_servo.servo_omega_rad_s"},
      {"[inverse_servo]\nservo_auto_min_rad_s = 1.0\nservo_auto_max_rad_s = 0.5\n", "inverse_servo.servo_auto_max_rad_s"},
      {"[inverse_servo]\nservo_auto_min_amplitude_rad = 0\n", "inverse_servo.servo_auto_min_amplitude_rad"},
      {"[inverse_servo]\nplane_filter_s = \"0.1\"\n", "inverse_servo.plane_filter_s"},
  };
  for (const auto& b : bad) {
    AutopilotConfig d;
    r = parse_autopilot_config(b[0], "inline", d);
    CHECK_FALSE_TEXT(r.ok, b[0]);
    STRCMP_CONTAINS((std::string("key '") + b[1] + "'").c_str(), r.message.c_str());
    STRCMP_CONTAINS("accepted", r.message.c_str());
    CHECK_TEXT(r.message.find('\n') == std::string::npos, r.message.c_str());
  }
}

// Every law of the table is accepted by name, for the law flown and for the fallback role.
TEST(AutopilotConfig, EveryLawOfTheTableIsAcceptedByName) {
  for (const auto& e : divepilot::autopilot::kLaws) {
    AutopilotConfig c;
    const std::string name(e.name);
    // The laws flying on the 4-state estimate need its model (kHeavePitchTable, above).
    const std::string model = e.needs_heave_pitch_state ? kHeavePitchTable : "";
    const auto r = parse_autopilot_config("[autopilot]\nlaw = \"" + name + "\"\n[failsafe]\nfallback_law = \"" +
                                              name + "\"\n" + model,
                                          "inline", c);
    CHECK_TRUE_TEXT(r.ok, r.message.c_str());
    CHECK(c.law == e.id);
    CHECK(c.fallback_law == e.id);
  }
  AutopilotConfig d;
  CHECK(d.fallback_law == divepilot::autopilot::law_id<control::SmcLaw>);  // the default role: the plain SMC
}

TEST(AutopilotConfig, PidCascadeGainsAndThePitchSetPointLimit) {
  AutopilotConfig c;
  auto r = parse_autopilot_config(
      "[pid_cascade]\ndepth_kp_rad_per_m = 0.25\ndepth_ki_rad_per_m_s = 0.02\ndepth_kd_rad_s_per_m = 0.1\n"
      "pitch_kp = 0.9\npitch_ki_per_s = 0.1\npitch_kd_s = 1.2\n[guidance]\nmax_pitch_deg = 15.0\n",
      "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  DOUBLES_EQUAL(0.25, c.params<control::PidCascadeLaw>().depth.kp, 0.0);
  DOUBLES_EQUAL(0.02, c.params<control::PidCascadeLaw>().depth.ki, 0.0);
  DOUBLES_EQUAL(0.1, c.params<control::PidCascadeLaw>().depth.kd, 0.0);
  DOUBLES_EQUAL(0.9, c.params<control::PidCascadeLaw>().pitch.kp, 0.0);
  DOUBLES_EQUAL(0.1, c.params<control::PidCascadeLaw>().pitch.ki, 0.0);
  DOUBLES_EQUAL(1.2, c.params<control::PidCascadeLaw>().pitch.kd, 0.0);
  DOUBLES_EQUAL(15.0 * M_PI / 180.0, c.guidance.max_pitch_rad, 1e-15);
  AutopilotConfig d;
  DOUBLES_EQUAL(20.0 * M_PI / 180.0, d.guidance.max_pitch_rad, 1e-15);  // the default
  // Negative gains (the sign comes from the model), and a limit beyond the envelope's.
  r = parse_autopilot_config("[pid_cascade]\npitch_kp = -0.9\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:2: key 'pid_cascade.pitch_kp' = -0.9: out of range; accepted 0 .. 100 rad/rad",
                  r.message.c_str());
  r = parse_autopilot_config("[envelope]\nmax_pitch_deg = 15.0\n[guidance]\nmax_pitch_deg = 25.0\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:4: key 'guidance.max_pitch_deg' = 25: above envelope.max_pitch_deg; accepted <= envelope.max_pitch_deg", r.message.c_str());
  r = parse_autopilot_config("[pid_cascade]\ndepth_kp_rad_per_m = \"fast\"\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:2: key 'pid_cascade.depth_kp_rad_per_m' = \"fast\": not a number; accepted 0 .. 100 rad/m", r.message.c_str());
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
  STRCMP_CONTAINS("key 'guidance.enabled' = 1: not a boolean; accepted true, false", r.message.c_str());
}

// ---- safety, failsafe, abort, surface, envelope and mission keys ----

namespace {
using divepilot::safety::FailsafeRule;
using divepilot::safety::FaultId;
using divepilot::safety::Reaction;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
std::size_t idx(FaultId f) { return static_cast<std::size_t>(f); }
}  // namespace

TEST(AutopilotConfig, ExampleFileCarriesTheSafetyDefaults) {
  AutopilotConfig c;
  const auto r = load_autopilot_config(DIVEPILOT_EXAMPLE_CONFIG, c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  const AutopilotConfig d;  // the example states the defaults
  for (std::size_t i = 0; i < divepilot::safety::kFailsafeRuleCount; ++i) {
    CHECK_TEXT(c.failsafe.reaction[i] == d.failsafe.reaction[i], divepilot::safety::kFailsafeRules[i].key);
  }
  DOUBLES_EQUAL(60.0, c.failsafe.mission_silent_continue_s, 0.0);
  DOUBLES_EQUAL(0.1, c.health.sensor_stale_s, 0.0);
  DOUBLES_EQUAL(5.0, c.health.max_depth_horizon_s, 0.0);
  DOUBLES_EQUAL(0.5, c.health.servo_jam_s, 0.0);
  DOUBLES_EQUAL(15.0 * kDeg, c.abort.rise_pitch_rad, 1e-15);
  CHECK(!c.abort.rpm.has_value());
  DOUBLES_EQUAL(10.0 * kDeg, c.abort.fallback_plane_rad, 1e-15);
  DOUBLES_EQUAL(30.0 * kDeg, c.envelope.max_pitch_rad, 1e-15);
  DOUBLES_EQUAL(3.0, c.envelope.min_altitude_m, 0.0);
  DOUBLES_EQUAL(0.5, c.surface.depth_m, 0.0);
  CHECK(c.surface.then_idle);
  CHECK(c.start.mode == divepilot::autopilot::Mode::idle && !c.start.fly_mission);
  CHECK(c.mission.empty());
}

TEST(AutopilotConfig, TheEchoSoundersMayHaveTheirOwnStalenessLimit) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config("[safety]\nsensor_stale_s = 0.2\necho_stale_s = 0.5\n", "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  DOUBLES_EQUAL(0.2, c.health.sensor_stale_s, 0.0);
  DOUBLES_EQUAL(0.5, c.health.echo_stale_s, 0.0);
}

// sensors.echo_ahead.beam_angle_deg: the tilt of the sounder ahead's beam (30 deg by default and
// in the example), in [0, 80) deg; each bad value is the one-line message with the key, the value
// and what is accepted.
TEST(AutopilotConfig, TheBeamAheadsAngleIsReadInDegreesAndRangeChecked) {
  AutopilotConfig c;
  DOUBLES_EQUAL(30.0 * kDeg, c.health.echo_ahead_beam_angle_rad, 1e-15);
  auto r = load_autopilot_config(DIVEPILOT_EXAMPLE_CONFIG, c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  DOUBLES_EQUAL(30.0 * kDeg, c.health.echo_ahead_beam_angle_rad, 1e-15);
  for (const char* good : {"0", "20.0", "79.9"}) {
    AutopilotConfig d;
    r = parse_autopilot_config(std::string("[sensors.echo_ahead]\nbeam_angle_deg = ") + good + "\n", "inline", d);
    CHECK_TRUE_TEXT(r.ok, r.message.c_str());
    DOUBLES_EQUAL(std::stod(good) * kDeg, d.health.echo_ahead_beam_angle_rad, 1e-15);
  }
  struct Bad {
    const char* line;
    const char* message;
  };
  constexpr const char* kAccepted = "; accepted 0 .. 80 deg, 80 excluded (forward of body-down)";
  const Bad bad[] = {
      {"beam_angle_deg = nan", "inline:2: key 'sensors.echo_ahead.beam_angle_deg' = nan: not a finite number"},
      {"beam_angle_deg = inf", "inline:2: key 'sensors.echo_ahead.beam_angle_deg' = inf: not a finite number"},
      {"beam_angle_deg = -inf", "inline:2: key 'sensors.echo_ahead.beam_angle_deg' = -inf: not a finite number"},
      {"beam_angle_deg = -1", "inline:2: key 'sensors.echo_ahead.beam_angle_deg' = -1: out of range"},
      {"beam_angle_deg = -0.001", "inline:2: key 'sensors.echo_ahead.beam_angle_deg' = -0.001: out of range"},
      {"beam_angle_deg = 80", "inline:2: key 'sensors.echo_ahead.beam_angle_deg' = 80: out of range"},
      {"beam_angle_deg = 80.0", "inline:2: key 'sensors.echo_ahead.beam_angle_deg' = 80: out of range"},
      {"beam_angle_deg = 90.5", "inline:2: key 'sensors.echo_ahead.beam_angle_deg' = 90.5: out of range"},
      {"beam_angle_deg = \"30\"", "inline:2: key 'sensors.echo_ahead.beam_angle_deg' = \"30\": not a number"},
      {"beam_angle_deg = \"\"", "inline:2: key 'sensors.echo_ahead.beam_angle_deg' = \"\": not a number"},
      {"beam_angle_deg = true", "inline:2: key 'sensors.echo_ahead.beam_angle_deg' = true: not a number"},
      {"beam_angle_deg = [30]", "inline:2: key 'sensors.echo_ahead.beam_angle_deg' = [30]: not a number"},
  };
  for (const Bad& b : bad) {
    AutopilotConfig d;
    r = parse_autopilot_config(std::string("[sensors.echo_ahead]\n") + b.line + "\n", "inline", d);
    CHECK_FALSE_TEXT(r.ok, b.line);
    STRCMP_EQUAL((std::string(b.message) + kAccepted).c_str(), r.message.c_str());  // the whole, one line
    DOUBLES_EQUAL(30.0 * kDeg, d.health.echo_ahead_beam_angle_rad, 1e-15);  // unchanged on failure
  }
  // No value at all is not TOML: the parser's one line, with the line it stopped on (it names no
  // key: "inline:2: TOML syntax error: Error while parsing key-value pair: expected value, ...").
  AutopilotConfig empty;
  r = parse_autopilot_config("[sensors.echo_ahead]\nbeam_angle_deg =\n", "inline", empty);
  CHECK_FALSE(r.ok);
  STRCMP_CONTAINS("inline:2: TOML syntax error: ", r.message.c_str());
  CHECK_TEXT(r.message.find('\n') == std::string::npos, r.message.c_str());
  AutopilotConfig e;
  r = parse_autopilot_config("[sensors.echo_ahead]\nbeam_angle_rad = 0.5\n", "inline", e);
  CHECK_FALSE(r.ok);
  STRCMP_CONTAINS("key 'sensors.echo_ahead.beam_angle_rad' = 0.5: unknown key", r.message.c_str());
}

TEST(AutopilotConfig, SafetyKeysReachTheHealthConfig) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config(
      "[cycle]\nperiod_s = 0.01\n"
      "[safety]\nsensor_stale_s = 0.25\nmission_silent_s = 7\nmax_depth_horizon_s = 8\n"
      "[safety.depth]\nstuck_s = 0\nmax_rate_m_s = 2.5\n"
      "[safety.servo]\njam_s = 0.8\n"
      "[safety.overruns]\nwindow_cycles = 100\nin_window = 10\n"
      "[safety.latch]\ndepth_stale = [3, 40]\n",
      "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  DOUBLES_EQUAL(0.25, c.health.sensor_stale_s, 0.0);
  DOUBLES_EQUAL(0.25, c.health.echo_stale_s, 0.0);  // follows sensor_stale_s when not given
  DOUBLES_EQUAL(7.0, c.health.mission_silent_s, 0.0);
  DOUBLES_EQUAL(8.0, c.health.max_depth_horizon_s, 0.0);
  DOUBLES_EQUAL(0.0, c.health.depth_stuck_s, 0.0);
  DOUBLES_EQUAL(2.5, c.health.depth_max_rate_m_s, 0.0);
  DOUBLES_EQUAL(0.8, c.health.servo_jam_s, 0.0);
  LONGS_EQUAL(100, c.health.overrun_window_cycles);
  LONGS_EQUAL(10, c.health.overruns_in_window);
  LONGS_EQUAL(3, c.health.latch[idx(FaultId::depth_stale)].raise_cycles);
  LONGS_EQUAL(40, c.health.latch[idx(FaultId::depth_stale)].clear_cycles);
  // The other latches are the defaults for 100 Hz: 1 s of good frames clears a frame-error fault.
  DOUBLES_EQUAL(0.01, c.health.period_s, 0.0);
  LONGS_EQUAL(100, c.health.latch[idx(FaultId::depth_frame_errors)].clear_cycles);
  LONGS_EQUAL(80, c.health.latch[idx(FaultId::servo_jammed)].raise_cycles);  // 0.8 s
}

TEST(AutopilotConfig, SensorStaleUnderBothNamesIsAnError) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config("[timeouts]\nsensor_stale_s = 0.2\n[safety]\nsensor_stale_s = 0.1\n",
                                        "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:2: key 'timeouts.sensor_stale_s' = 0.2: given together with safety.sensor_stale_s", r.message.c_str());
}

TEST(AutopilotConfig, BadLatchAndOverrunSettingsNameTheirKeys) {
  AutopilotConfig c;
  auto r = parse_autopilot_config("[safety.latch]\nservo_jammed = [0, 5]\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:2: key 'safety.latch.servo_jammed' = [0, 5]: element 0 = 0 is out of range", r.message.c_str());
  STRCMP_CONTAINS("[raise_cycles, clear_cycles]", r.message.c_str());
  r = parse_autopilot_config("[safety.latch]\nno_such_fault = [1, 5]\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:2: key 'safety.latch.no_such_fault' = [1, 5]: unknown key; accepted the keys of [safety.latch]: altitude_invalid, attitude_frame_errors, ", r.message.c_str());
  r = parse_autopilot_config("[safety.overruns]\nwindow_cycles = 10\nin_window = 11\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:3: key 'safety.overruns.in_window' = 11: more than safety.overruns.window_cycles; accepted <= safety.overruns.window_cycles", r.message.c_str());
}

TEST(AutopilotConfig, FailsafeReactionsAndTheirAcceptedValues) {
  AutopilotConfig c;
  auto r = parse_autopilot_config(
      "[failsafe]\nservo_slow = \"abort\"\nmission_silent = \"surface\"\nmission_silent_continue_s = 30\n"
      "attitude_lost = \"abort\"\n",
      "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  CHECK(c.failsafe.of(FailsafeRule::servo_slow) == Reaction::abort);
  CHECK(c.failsafe.of(FailsafeRule::mission_silent) == Reaction::surface);
  CHECK(c.failsafe.of(FailsafeRule::attitude_lost) == Reaction::abort);
  CHECK(c.failsafe.of(FailsafeRule::depth_lost) == Reaction::abort);  // untouched default
  DOUBLES_EQUAL(30.0, c.failsafe.mission_silent_continue_s, 0.0);
  r = parse_autopilot_config("[failsafe]\n\ndepth_lost = \"degrade\"\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:3: key 'failsafe.depth_lost' = \"degrade\": not a reaction this rule accepts; accepted \"log\", \"abort\"", r.message.c_str());
  r = parse_autopilot_config("[failsafe]\nmission_silent = \"wait\"\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("key 'failsafe.mission_silent' = \"wait\": not a reaction this rule accepts; accepted \"surface\", \"abort\", \"continue\"", r.message.c_str());
}

TEST(AutopilotConfig, AbortSurfaceAndEnvelopeKeys) {
  AutopilotConfig c;
  auto r = parse_autopilot_config(
      "[envelope]\nmax_pitch_deg = 20\nmin_altitude_m = 0\n"
      "[abort]\nrise_pitch_deg = 18\nrpm = 800\njammed_rpm = 200\nfallback_plane_deg = 12\n"
      "[surface]\ndepth_m = 1.0\nhold_s = 2\nthen_idle = false\n",
      "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  DOUBLES_EQUAL(20.0 * kDeg, c.envelope.max_pitch_rad, 1e-15);
  DOUBLES_EQUAL(0.0, c.envelope.min_altitude_m, 0.0);
  DOUBLES_EQUAL(18.0 * kDeg, c.abort.rise_pitch_rad, 1e-15);
  DOUBLES_EQUAL(800.0, c.abort.rpm.value_or(-1.0), 0.0);
  DOUBLES_EQUAL(200.0, c.abort.jammed_rpm, 0.0);
  DOUBLES_EQUAL(12.0 * kDeg, c.abort.fallback_plane_rad, 1e-15);
  DOUBLES_EQUAL(1.0, c.surface.depth_m, 0.0);
  DOUBLES_EQUAL(2.0, c.surface.hold_s, 0.0);
  CHECK(!c.surface.then_idle);
  r = parse_autopilot_config("[envelope]\nmax_pitch_deg = 10\n[abort]\nrise_pitch_deg = 15\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:4: key 'abort.rise_pitch_deg' = 15: above envelope.max_pitch_deg; accepted <= envelope.max_pitch_deg", r.message.c_str());
  r = parse_autopilot_config("[abort]\nfallback_plane_deg = 30\n", "inline", c);  // limit 0.4 rad = 22.9 deg
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:2: key 'abort.fallback_plane_deg' = 30: beyond smc.plane_limit_rad (22.91831181 deg); accepted 0.1 .. smc.plane_limit_rad in deg", r.message.c_str());
  r = parse_autopilot_config("[abort]\nrpm = 5000\n", "inline", c);  // default rpm_max 1500
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:2: key 'abort.rpm' = 5000: out of range; accepted 0 .. actuators.thruster.rpm_max (1500) rpm", r.message.c_str());
}

TEST(AutopilotConfig, MissionLegsAreReadInOrder) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config(
      "[start]\nmode = \"mission\"\ncruise_rpm = 1000\n"
      "[[mission.leg]]\ndepth_m = 10\ntolerance_m = 0.3\nhold_s = 8\ntimeout_s = 120\n"
      "[[mission.leg]]\npitch_deg = -5\nrpm = 600\nduration_s = 20\n"
      "[[mission.leg]]\naltitude_m = 4\nduration_s = 60\n",
      "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  CHECK(c.start.fly_mission);
  CHECK(c.start.mode == divepilot::autopilot::Mode::armed);
  LONGS_EQUAL(3, c.mission.count);
  const auto& l0 = c.mission.legs[0];
  CHECK(l0.kind == divepilot::guidance::LegKind::depth && l0.end == divepilot::guidance::LegEnd::until_settled);
  DOUBLES_EQUAL(10.0, l0.target, 0.0);
  DOUBLES_EQUAL(0.3, l0.tolerance, 0.0);
  DOUBLES_EQUAL(8.0, l0.hold_s, 0.0);
  DOUBLES_EQUAL(120.0, l0.timeout_s, 0.0);
  CHECK(l0.cruise);
  const auto& l1 = c.mission.legs[1];
  CHECK(l1.kind == divepilot::guidance::LegKind::pitch && l1.end == divepilot::guidance::LegEnd::duration);
  DOUBLES_EQUAL(-5.0 * kDeg, l1.target, 1e-15);
  CHECK(!l1.cruise);
  DOUBLES_EQUAL(600.0, l1.rpm, 0.0);
  DOUBLES_EQUAL(20.0, l1.duration_s, 0.0);
  CHECK(c.mission.legs[2].kind == divepilot::guidance::LegKind::altitude);
}

TEST(AutopilotConfig, BadMissionLegsNameTheLegAndTheKey) {
  AutopilotConfig c;
  auto r = parse_autopilot_config("[[mission.leg]]\ndepth_m = 5\nduration_s = 5\n[[mission.leg]]\ndepth_m = 5\nspeed = 1\n",
                                  "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:6: key 'mission.leg[1].speed' = 1: unknown key; accepted depth_m | altitude_m", r.message.c_str());
  r = parse_autopilot_config("[[mission.leg]]\ndepth_m = 5\npitch_deg = 3\nduration_s = 5\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:1: key 'mission.leg[0]': needs exactly one of depth_m, altitude_m, pitch_deg; accepted depth_m | altitude_m | pitch_deg, rpm", r.message.c_str());
  r = parse_autopilot_config("[[mission.leg]]\ndepth_m = 5\ntolerance_m = 0.5\nhold_s = 5\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:1: key 'mission.leg[0]': until settled needs tolerance_m and timeout_s; accepted", r.message.c_str());
  r = parse_autopilot_config("[[mission.leg]]\ndepth_m = 5\nduration_s = 5\ntimeout_s = 9\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:1: key 'mission.leg[0]': needs either duration_s or an until-settled end", r.message.c_str());
  r = parse_autopilot_config("[[mission.leg]]\n\ndepth_m = -3\nduration_s = 5\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:3: key 'mission.leg[0].depth_m' = -3: out of range; accepted 0 .. envelope.max_depth_m - setpoint_margin_m (98 m)", r.message.c_str());
  std::string many;
  for (int i = 0; i < 33; ++i) many += "[[mission.leg]]\ndepth_m = 5\nduration_s = 1\n";
  r = parse_autopilot_config(many, "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("inline:1: key 'mission.leg' = <array of 33>: has 33 legs; accepted at most 32", r.message.c_str());
  r = parse_autopilot_config("[start]\nmode = \"mission\"\n", "inline", c);
  CHECK(!r.ok);
  STRCMP_CONTAINS("key 'start.mode' = \"mission\": needs at least one [[mission.leg]]", r.message.c_str());
  CHECK(c.mission.empty());  // every failure left the config as it was
}

// `divepilot --check --json`: every key the loader reads, the file's value or the default, in the
// file's keys and units; --law applied; nothing on failure.
TEST(AutopilotConfig, ResolvedJsonHoldsTheFilesValuesAndTheDefaults) {
  AutopilotConfig c;
  const auto r = parse_autopilot_config(
      "[smc]\nplane_limit_rad = 0.3\npoles_per_s = [0.0, [-0.3, 0.2], [-0.3, -0.2]]\n"
      "[[mission.leg]]\ndepth_m = 10\nduration_s = 60\n[[mission.leg]]\npitch_deg = -5\nduration_s = 20\n"
      "[failsafe]\nmax_depth = \"surface\"\n",
      "inline", c, "pid_cascade");
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  const std::string& j = r.resolved_json;
  const auto has = [&j](const char* text) { return j.find(text) != std::string::npos; };
  CHECK_TEXT(has("\"plane_limit_rad\" : 0.29999999999999999"), j.c_str());  // the file's 0.3, 17 digits
  CHECK_TEXT(has("\"max_depth_m\" : 100.0"), j.c_str());                     // the default envelope
  CHECK_TEXT(has("\"law\" : \"pid_cascade\""), j.c_str());                   // --law over the file's smc
  CHECK_TEXT(has("\"fallback_law\" : \"smc\""), j.c_str());
  CHECK_TEXT(has("-0.29999999999999999,\n                0.20000000000000001"), j.c_str());  // [re, im]
  CHECK_TEXT(has("\"depth_m\" : 10.0"), j.c_str());                          // mission.leg[0]
  CHECK_TEXT(has("\"pitch_deg\" : -5.0"), j.c_str());                        // mission.leg[1]
  CHECK_TEXT(has("\"max_depth\" : \"surface\""), j.c_str());                  // a reaction given
  CHECK_TEXT(has("\"depth_lost\" : \"abort\""), j.c_str());                   // and a default one
  CHECK(c.law == divepilot::autopilot::law_id<control::PidCascadeLaw>);

  const auto bad = parse_autopilot_config("[smc]\nplane_limit_rad = 9.0\n", "inline", c);
  CHECK_FALSE(bad.ok);
  CHECK(bad.resolved_json.empty());
  const auto unknown_law = parse_autopilot_config("", "inline", c, "no_such_law");
  CHECK_FALSE(unknown_law.ok);
  CHECK_TEXT(unknown_law.message.find("--law = \"no_such_law\": not a law of this build; accepted \"smc\", ") == 0, unknown_law.message.c_str());
}

// observer.model = "4state" and [vehicle.heave_pitch_model] (what divepilot-design --emit-config
// writes: rows with a trailing comma, integer zeros).
TEST(AutopilotConfig, FourStateObserverModelIsReadWithItsChecks) {
  const std::string model =
      "[vehicle.heave_pitch_model]\na = [\n  [-1.14, 0.61, 0.013, 0],\n  [4.79, -0.51, -0.71, 0],\n"
      "  [0, 1, 0, 0],\n  [0.9986, 0, -1.55, 0],\n]\nb = [-0.30, -1.70, 0, 0]\n"
      "speed_m_s = 1.55\nmin_speed_m_s = 1.3\nmax_speed_m_s = 1.8\n";
  AutopilotConfig c;
  auto r = parse_autopilot_config("[observer]\nmodel = \"4state\"\npoles_4state_per_s = [-1, -1.2, -1.4, -1.6]\n" + model,
                                  "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  CHECK(c.observer_model == divepilot::autopilot::ObserverModel::four_state);
  DOUBLES_EQUAL(4.79, c.heave_pitch_model.a(1, 0), 0.0);
  DOUBLES_EQUAL(-1.55, c.heave_pitch_model.a(3, 2), 0.0);
  DOUBLES_EQUAL(-1.70, c.heave_pitch_model.b(1), 0.0);
  DOUBLES_EQUAL(-1.6, c.observer_poles_4[3].real(), 0.0);
  CHECK(r.resolved_json.find("\"model\" : \"4state\"") != std::string::npos);

  AutopilotConfig d;
  r = parse_autopilot_config("[observer]\nmodel = \"4state\"\n", "inline", d);
  CHECK_FALSE(r.ok);
  CHECK_TEXT(r.message.find("observer.model") != std::string::npos, r.message.c_str());
  r = parse_autopilot_config("[vehicle.heave_pitch_model]\na = [[1, 2], [3, 4]]\n", "inline", d);
  CHECK_FALSE(r.ok);
  CHECK_TEXT(r.message.find("key 'vehicle.heave_pitch_model.a' = [[1, 2], [3, 4]]: not 4 rows of 4") != std::string::npos, r.message.c_str());
  r = parse_autopilot_config("[observer]\nmodel = \"5state\"\n", "inline", d);
  CHECK_FALSE(r.ok);
  CHECK_TEXT(r.message.find("\"3state\", \"4state\"") != std::string::npos, r.message.c_str());
  r = parse_autopilot_config("[observer]\npoles_4state_per_s = [-1, -2, -3]\n", "inline", d);
  CHECK_FALSE(r.ok);
  CHECK_TEXT(r.message.find("not an array of 4") != std::string::npos, r.message.c_str());
  DOUBLES_EQUAL(-0.3, d.observer_offset_pole, 0.0);  // the plane offset's pole: default, read, checked
  r = parse_autopilot_config("[observer]\nplane_offset_pole_per_s = -0.5\n", "inline", d);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  DOUBLES_EQUAL(-0.5, d.observer_offset_pole, 0.0);
  for (const char* bad : {"0.0", "0.3", "-50", "nan", "-inf", "\"slow\""}) {
    AutopilotConfig e;
    r = parse_autopilot_config(std::string("[observer]\nplane_offset_pole_per_s = ") + bad + "\n", "inline", e);
    CHECK_FALSE_TEXT(r.ok, bad);
    STRCMP_CONTAINS("key 'observer.plane_offset_pole_per_s'", r.message.c_str());
    CHECK_TEXT(r.message.find('\n') == std::string::npos, r.message.c_str());
  }
}

// An unstable design is refused at load, with the key: a law's closed-loop poles may not have a
// positive real part (the SMC's pole at 0, its sliding direction, stays allowed), an observer's
// error must decay (every real part < 0). Before, [0, 0.2, 0.22] passed --check and flew with the
// pitch pinned at -pi.
TEST(AutopilotConfig, UnstablePolesAreRefusedAtLoadNamingTheKey) {
  const struct {
    const char* text;
    const char* key;
    const char* why;
  } bad[] = {
      {"[smc]\npoles_per_s = [0.0, 0.2, 0.22]\n", "smc.poles_per_s", "element 1 is unstable (real part > 0)"},
      {"[smc]\npoles_per_s = [0.0, [0.1, 0.2], [0.1, -0.2]]\n", "smc.poles_per_s", "element 1 is unstable"},
      {"[adaptive_smc]\npoles_per_s = [0.5, -0.25, -0.27]\n", "adaptive_smc.poles_per_s", "element 0 is unstable"},
      {"[observer]\npoles_per_s = [0.5, -2, -3]\n", "observer.poles_per_s", "element 0 is unstable"},
      {"[observer]\npoles_per_s = [-1, 0, -3]\n", "observer.poles_per_s", "element 1 does not decay (real part 0)"},
      {"[observer]\npoles_4state_per_s = [-1, -2, [0, 1], [0, -1]]\n", "observer.poles_4state_per_s",
       "element 2 does not decay"},
  };
  for (const auto& b : bad) {
    AutopilotConfig c;
    const auto r = parse_autopilot_config(b.text, "inline", c);
    CHECK_FALSE_TEXT(r.ok, b.text);
    STRCMP_CONTAINS((std::string("inline:2: key '") + b.key + "'").c_str(), r.message.c_str());
    STRCMP_CONTAINS(b.why, r.message.c_str());
    CHECK_TEXT(r.message.find('\n') == std::string::npos, r.message.c_str());
  }
  AutopilotConfig ok;  // the shipped SMC surface: one pole at 0, the observer strictly stable
  const auto r = parse_autopilot_config("[smc]\npoles_per_s = [0.0, -0.2, -0.22]\n[observer]\npoles_per_s = [-2, -2.2, -2.4]\n",
                                        "inline", ok);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
}

// observer.depth_only_gain picks the depth-only observer's gain ("poles", the default, "kalman"
// or "kalman_without_gyro"), and [observer.kalman] its noise figures, each range-checked with its key named.
TEST(AutopilotConfig, TheDepthOnlyKalmanGainIsChosenAndItsNoiseRangeChecked) {
  AutopilotConfig c;
  CHECK_FALSE(c.observer_kalman.enabled);
  auto r = parse_autopilot_config(
      "[observer]\ndepth_only_gain = \"kalman\"\n[observer.kalman]\ndepth_sd_m = 0.03\nheave_accel_m_s2 = 0.0\n"
      "pitch_accel_rad_s2 = 0.5\noffset_drift_rad = 0.002\n",
      "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  CHECK_TRUE(c.observer_kalman.enabled);
  DOUBLES_EQUAL(0.03, c.observer_kalman.depth_sd_m, 0.0);
  DOUBLES_EQUAL(0.0, c.observer_kalman.heave_accel_m_s2, 0.0);
  DOUBLES_EQUAL(0.5, c.observer_kalman.pitch_accel_rad_s2, 0.0);
  DOUBLES_EQUAL(0.002, c.observer_kalman.offset_drift_rad, 0.0);
  CHECK_TEXT(r.resolved_json.find("\"depth_only_gain\" : \"kalman\"") != std::string::npos, r.resolved_json.c_str());
  CHECK_FALSE(c.observer_kalman.gyro_lost_only);
  r = parse_autopilot_config("[observer]\ndepth_only_gain = \"kalman_without_gyro\"\n", "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  CHECK_TRUE(c.observer_kalman.enabled);
  CHECK_TRUE(c.observer_kalman.gyro_lost_only);
  r = parse_autopilot_config("[observer]\ndepth_only_gain = \"poles\"\n", "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  CHECK_FALSE(c.observer_kalman.enabled);
  CHECK_FALSE(c.observer_kalman.gyro_lost_only);

  for (const char* bad : {"\"lqe\"", "\"\"", "1", "true"}) {
    AutopilotConfig e;
    r = parse_autopilot_config(std::string("[observer]\ndepth_only_gain = ") + bad + "\n", "inline", e);
    CHECK_FALSE_TEXT(r.ok, bad);
    STRCMP_CONTAINS("key 'observer.depth_only_gain'", r.message.c_str());
    STRCMP_CONTAINS("\"poles\", \"kalman\", \"kalman_without_gyro\"", r.message.c_str());
    CHECK_TEXT(r.message.find('\n') == std::string::npos, r.message.c_str());
  }
  const struct {
    const char* key;
    const char* value;
  } bad_noise[] = {
      {"depth_sd_m", "0.0"},         {"depth_sd_m", "nan"},          {"depth_sd_m", "11"},
      {"depth_sd_m", "\"2 cm\""},    {"heave_accel_m_s2", "-0.1"},   {"heave_accel_m_s2", "inf"},
      {"pitch_accel_rad_s2", "-inf"}, {"pitch_accel_rad_s2", "101"}, {"offset_drift_rad", "0"},
      {"offset_drift_rad", "[0.01]"},
  };
  for (const auto& b : bad_noise) {
    AutopilotConfig e;
    const std::string text = std::string("[observer.kalman]\n") + b.key + " = " + b.value + "\n";
    r = parse_autopilot_config(text, "inline", e);
    CHECK_FALSE_TEXT(r.ok, text.c_str());
    STRCMP_CONTAINS((std::string("key 'observer.kalman.") + b.key + "'").c_str(), r.message.c_str());
    CHECK_TEXT(r.message.find('\n') == std::string::npos, r.message.c_str());
  }
}

// smc.reference_feedforward: 0 (Cristi1990's law, the default) .. 1; outside it, or not a
// number, the one line with the key and the range.
TEST(AutopilotConfig, TheSmcReferenceFeedforwardIsAFractionOfOne) {
  AutopilotConfig c;
  DOUBLES_EQUAL(0.0, c.params<control::SmcLaw>().gains.reference_feedforward, 0.0);
  auto r = parse_autopilot_config("[smc]\nreference_feedforward = 0.5\n", "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  DOUBLES_EQUAL(0.5, c.params<control::SmcLaw>().gains.reference_feedforward, 0.0);
  for (const char* bad : {"-0.1", "1.5", "nan", "inf", "\"full\""}) {
    AutopilotConfig e;
    r = parse_autopilot_config(std::string("[smc]\nreference_feedforward = ") + bad + "\n", "inline", e);
    CHECK_FALSE_TEXT(r.ok, bad);
    STRCMP_CONTAINS("key 'smc.reference_feedforward'", r.message.c_str());
    STRCMP_CONTAINS("0 .. 1", r.message.c_str());
    CHECK_TEXT(r.message.find('\n') == std::string::npos, r.message.c_str());
  }
}

// smc.integral_pole_per_s (-10 .. 0, 0 the published law) and smc.plane_filter_s (0 .. 10 s): each
// bad value is the one line with the key and its range; a pole the design refuses cannot get in.
TEST(AutopilotConfig, TheSmcIntegralPoleAndPlaneFilterAreRangeChecked) {
  AutopilotConfig c;
  DOUBLES_EQUAL(0.0, c.params<control::SmcLaw>().integral_pole_per_s, 0.0);
  DOUBLES_EQUAL(0.0, c.params<control::SmcLaw>().gains.plane_filter_s, 0.0);
  auto r = parse_autopilot_config("[smc]\nintegral_pole_per_s = -0.4\nplane_filter_s = 0.2\n", "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  DOUBLES_EQUAL(-0.4, c.params<control::SmcLaw>().integral_pole_per_s, 0.0);
  DOUBLES_EQUAL(0.2, c.params<control::SmcLaw>().gains.plane_filter_s, 0.0);
  struct Bad {
    const char* key;
    const char* value;
    const char* range;
  };
  for (const Bad& b : {Bad{"integral_pole_per_s", "0.1", "-10 .. 0 1/s"}, Bad{"integral_pole_per_s", "-11", "-10 .. 0 1/s"},
                       Bad{"integral_pole_per_s", "nan", "-10 .. 0 1/s"}, Bad{"integral_pole_per_s", "-inf", "-10 .. 0 1/s"},
                       Bad{"integral_pole_per_s", "\"fast\"", "-10 .. 0 1/s"}, Bad{"integral_pole_per_s", "[-0.4]", "-10 .. 0 1/s"},
                       Bad{"plane_filter_s", "-0.1", "0 .. 10 s"}, Bad{"plane_filter_s", "11", "0 .. 10 s"},
                       Bad{"plane_filter_s", "inf", "0 .. 10 s"}, Bad{"plane_filter_s", "true", "0 .. 10 s"}}) {
    AutopilotConfig e;
    r = parse_autopilot_config(std::string("[smc]\n") + b.key + " = " + b.value + "\n", "inline", e);
    CHECK_FALSE_TEXT(r.ok, b.value);
    STRCMP_CONTAINS((std::string("key 'smc.") + b.key + "'").c_str(), r.message.c_str());
    STRCMP_CONTAINS(b.range, r.message.c_str());
    CHECK_TEXT(r.message.find('\n') == std::string::npos, r.message.c_str());
  }
}

// [speed]: control "rpm" (the default, the cruise rpm) or "pi", whose feedforward needs
// guidance.speed_per_rpm_m_s > 0; the gains and the set-point weight range-checked.
TEST(AutopilotConfig, TheSpeedLoopIsChosenAndItsGainsRangeChecked) {
  AutopilotConfig c;
  CHECK_FALSE(c.speed.pi);
  auto r = parse_autopilot_config(
      "[guidance]\nspeed_per_rpm_m_s = 0.001\n[speed]\ncontrol = \"pi\"\nkp_rpm_s_per_m = 2448\nki_rpm_per_m = 379\n"
      "setpoint_weight = 0.5\n",
      "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  CHECK_TRUE(c.speed.pi);
  DOUBLES_EQUAL(2448.0, c.speed.kp_rpm_s_per_m, 0.0);
  DOUBLES_EQUAL(379.0, c.speed.ki_rpm_per_m, 0.0);
  DOUBLES_EQUAL(0.5, c.speed.setpoint_weight, 0.0);
  AutopilotConfig no_k;
  r = parse_autopilot_config("[speed]\ncontrol = \"pi\"\n", "inline", no_k);
  CHECK_FALSE(r.ok);
  STRCMP_CONTAINS("key 'speed.control'", r.message.c_str());
  STRCMP_CONTAINS("guidance.speed_per_rpm_m_s", r.message.c_str());
  struct Bad {
    const char* text;
    const char* key;
  };
  for (const Bad& b : {Bad{"control = \"fast\"", "speed.control"}, Bad{"control = 1", "speed.control"},
                       Bad{"kp_rpm_s_per_m = -1", "speed.kp_rpm_s_per_m"}, Bad{"kp_rpm_s_per_m = nan", "speed.kp_rpm_s_per_m"},
                       Bad{"ki_rpm_per_m = inf", "speed.ki_rpm_per_m"}, Bad{"ki_rpm_per_m = \"10\"", "speed.ki_rpm_per_m"},
                       Bad{"setpoint_weight = 1.5", "speed.setpoint_weight"}, Bad{"setpoint_weight = -0.1", "speed.setpoint_weight"},
                       Bad{"gain = 3", "speed.gain"}}) {
    AutopilotConfig e;
    r = parse_autopilot_config(std::string("[speed]\n") + b.text + "\n", "inline", e);
    CHECK_FALSE_TEXT(r.ok, b.text);
    STRCMP_CONTAINS((std::string("key '") + b.key + "'").c_str(), r.message.c_str());
    CHECK_TEXT(r.message.find('\n') == std::string::npos, r.message.c_str());
  }
}

// envelope.min_altitude_preview_s: 0 (the seabed under the vehicle only) .. 60 s, 5 s by default.
TEST(AutopilotConfig, TheMinAltitudePreviewIsRangeChecked) {
  AutopilotConfig c;
  DOUBLES_EQUAL(5.0, c.envelope.min_altitude_preview_s, 0.0);
  auto r = parse_autopilot_config("[envelope]\nmin_altitude_preview_s = 0\n", "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  DOUBLES_EQUAL(0.0, c.envelope.min_altitude_preview_s, 0.0);
  for (const char* bad : {"-1", "61", "nan", "inf", "\"5 s\"", "true"}) {
    AutopilotConfig e;
    r = parse_autopilot_config(std::string("[envelope]\nmin_altitude_preview_s = ") + bad + "\n", "inline", e);
    CHECK_FALSE_TEXT(r.ok, bad);
    STRCMP_CONTAINS("key 'envelope.min_altitude_preview_s'", r.message.c_str());
    STRCMP_CONTAINS("0 .. 60 s", r.message.c_str());
    CHECK_TEXT(r.message.find('\n') == std::string::npos, r.message.c_str());
  }
}

// Related keys cross-checked at load (issue 17): the cruise rpm within the thruster's limits (a
// negative one was clamped to 0 in flight), the depth limit within the pressure sensor's rating,
// and mission legs within the envelope (they were only clipped in flight). One line each, naming
// the key and the bound it broke.
TEST(AutopilotConfig, RelatedKeysAreCrossCheckedAtLoad) {
  struct Case {
    const char* text;
    const char* key;
    const char* accepted;
  };
  for (const Case& k : {Case{"[start]\ncruise_rpm = -1500\n", "start.cruise_rpm", "rpm_min .. rpm_max (0 .. 1500 rpm)"},
                        Case{"[actuators.thruster]\nrpm_max = 1200\n[start]\ncruise_rpm = 1500\n", "start.cruise_rpm",
                             "(0 .. 1200 rpm)"},
                        Case{"[envelope]\nmax_depth_m = 5000\n", "envelope.max_depth_m", "safety.depth.max_m (1000 m)"},
                        Case{"[envelope]\nmax_depth_m = 300\n[safety.depth]\nmax_m = 200\n", "envelope.max_depth_m",
                             "safety.depth.max_m (200 m)"},
                        Case{"[envelope]\nmax_depth_m = 100\n[[mission.leg]]\ndepth_m = 150\nduration_s = 10\n",
                             "mission.leg[0].depth_m", "setpoint_margin_m (98 m)"}}) {
    AutopilotConfig e;
    const auto r = parse_autopilot_config(k.text, "inline", e);
    CHECK_FALSE_TEXT(r.ok, k.text);
    STRCMP_CONTAINS((std::string("key '") + k.key + "'").c_str(), r.message.c_str());
    STRCMP_CONTAINS(k.accepted, r.message.c_str());
    CHECK_TEXT(r.message.find('\n') == std::string::npos, r.message.c_str());
  }
  // At the bounds themselves: accepted.
  AutopilotConfig c;
  const auto r = parse_autopilot_config(
      "[start]\ncruise_rpm = 1500\n[envelope]\nmax_depth_m = 1000\n[[mission.leg]]\ndepth_m = 998\nduration_s = 10\n",
      "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
}

// guidance.degraded_max_pitch_deg: 1 .. 89 deg and not above guidance.max_pitch_deg.
TEST(AutopilotConfig, TheDegradedDivePitchIsNoSteeperThanTheDivePitch) {
  AutopilotConfig c;
  DOUBLES_EQUAL(c.depth_loop_max_pitch_rad(), c.degraded_depth_loop_max_pitch_rad(), 0.0);  // absent: the same
  auto r = parse_autopilot_config("[guidance]\ndegraded_max_pitch_deg = 10\n", "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  DOUBLES_EQUAL(10.0 * M_PI / 180.0, c.degraded_depth_loop_max_pitch_rad(), 1e-15);
  for (const char* bad : {"0", "90", "nan", "inf", "\"gentle\"", "25"}) {
    AutopilotConfig e;
    r = parse_autopilot_config(std::string("[guidance]\nmax_pitch_deg = 20\ndegraded_max_pitch_deg = ") + bad + "\n",
                               "inline", e);
    CHECK_FALSE_TEXT(r.ok, bad);
    STRCMP_CONTAINS("key 'guidance.degraded_max_pitch_deg'", r.message.c_str());
    CHECK_TEXT(r.message.find('\n') == std::string::npos, r.message.c_str());
  }
}

// guidance.speed_per_rpm_m_s: m/s per rpm, 0 (off) .. 1; a negative, too large or non-number value
// is the one-line message with the key and the range.
TEST(AutopilotConfig, SpeedPerRpmDrivesTheDepthRateLimitAndIsRangeChecked) {
  AutopilotConfig c;
  DOUBLES_EQUAL(0.0, c.guidance.speed_per_rpm_m_s, 0.0);  // off by default: the fixed limit alone
  auto r = parse_autopilot_config("[guidance]\nspeed_per_rpm_m_s = 0.0010309\n", "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  DOUBLES_EQUAL(0.0010309, c.guidance.speed_per_rpm_m_s, 0.0);
  for (const char* bad : {"-0.001", "2.0", "nan", "inf", "\"fast\""}) {
    AutopilotConfig d;
    r = parse_autopilot_config(std::string("[guidance]\nspeed_per_rpm_m_s = ") + bad + "\n", "inline", d);
    CHECK_FALSE_TEXT(r.ok, bad);
    STRCMP_CONTAINS("inline:2: key 'guidance.speed_per_rpm_m_s'", r.message.c_str());
    STRCMP_CONTAINS("accepted 0 .. 1 m/s per rpm", r.message.c_str());
  }
}

// [safety.speed_log]: fitted (boolean, off by default) and the plausible range and stuck time;
// each bad value is the one-line message with the key and what is accepted.
TEST(AutopilotConfig, SpeedLogKeysAreReadAndRangeChecked) {
  AutopilotConfig c;
  CHECK_FALSE(c.health.speed_log_fitted);
  auto r = parse_autopilot_config("[safety.speed_log]\nfitted = true\nmin_m_s = -0.5\nmax_m_s = 3.0\nstuck_s = 0\n",
                                  "inline", c);
  CHECK_TRUE_TEXT(r.ok, r.message.c_str());
  CHECK(c.health.speed_log_fitted);
  DOUBLES_EQUAL(-0.5, c.health.speed_min_m_s, 0.0);
  DOUBLES_EQUAL(3.0, c.health.speed_max_m_s, 0.0);
  DOUBLES_EQUAL(0.0, c.health.speed_stuck_s, 0.0);
  struct Bad {
    const char* line;
    const char* message;
  };
  const Bad bad[] = {
      {"fitted = 1", "inline:2: key 'safety.speed_log.fitted' = 1: not a boolean; accepted true, false"},
      {"fitted = \"yes\"", "key 'safety.speed_log.fitted'"},
      {"min_m_s = 0.5", "key 'safety.speed_log.min_m_s' = 0.5: "},
      {"min_m_s = nan", "accepted -10 .. 0 m/s (astern)"},
      {"max_m_s = 0", "accepted 0.1 .. 10 m/s"},
      {"max_m_s = inf", "key 'safety.speed_log.max_m_s'"},
      {"max_m_s = \"fast\"", "key 'safety.speed_log.max_m_s'"},
      {"stuck_s = -1", "accepted 0 .. 3600 s (0: not checked)"},
      {"log = true", "key 'safety.speed_log.log'"},
  };
  for (const Bad& b : bad) {
    AutopilotConfig d;
    r = parse_autopilot_config(std::string("[safety.speed_log]\n") + b.line + "\n", "inline", d);
    CHECK_FALSE_TEXT(r.ok, b.line);
    STRCMP_CONTAINS(b.message, r.message.c_str());
    CHECK_TEXT(r.message.find('\n') == std::string::npos, r.message.c_str());  // one line
  }
}

// Every law of the registry reads its own table through the loader (its descriptor's read()):
// a key it does not know there is an error naming that table, and the example configuration
// documents every law's table.
TEST(AutopilotConfig, EveryLawsTableIsReadByTheLawAndDocumentedInTheExample) {
  const toml::table example = TomlReader::parse_file(DIVEPILOT_EXAMPLE_CONFIG);
  for (const auto& e : divepilot::autopilot::kLaws) {
    const std::string section(e.config_section);
    AutopilotConfig c;
    const auto r = parse_autopilot_config("[" + section + "]\nno_such_key = 1\n", "inline", c);
    CHECK_FALSE_TEXT(r.ok, section.c_str());
    STRCMP_CONTAINS(("inline:2: key '" + section + ".no_such_key' = 1: unknown key").c_str(), r.message.c_str());
    CHECK_TEXT(example.contains(section) && example.get(section)->is_table(), section.c_str());
  }
}
