// The whole core on Cristi1990's linear plant (autopilot_bench.hpp).
#include <cmath>

#include "autopilot/autopilot.hpp"
#include "autopilot_bench.hpp"
#include "cycle/fault_id.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using autopilot::Autopilot;
using autopilot::AutopilotConfig;
using autopilot::Inputs;
using autopilot::Mode;
using autopilot::Outputs;

using test::kFoot;
using test::kPeriod;
using test::LinearPlant;
using test::cristi1990_config;
using test::sense;

TEST_GROUP(Autopilot){};

TEST(Autopilot, DepthFromPressureIsHydrostatic) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  p.x(2) = 12.5;
  const Outputs out = ap.step(sense(p, c, 0.0, 0));
  DOUBLES_EQUAL(12.5, out.depth_m, 1e-9);
}

// Cristi1990 Fig. 3 through the whole core: a 100 ft command from the surface settles with < 5 %
// overshoot (the law alone is verified against the paper in tests/unit/control).
TEST(Autopilot, Cristi1990HundredFootDiveSettlesThroughTheCore) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  c.start.depth_setpoint_m = 100.0 * kFoot;
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  double peak = 0.0;
  Outputs out;
  for (std::uint32_t k = 0; k < 300 * 50; ++k) {
    out = ap.step(sense(p, c, k * kPeriod, k, true, &out));
    p.step(out.plane_cmd_rad, kPeriod);
    peak = std::fmax(peak, p.x(2));
    CHECK(std::fabs(out.plane_cmd_rad) <= 0.4 + 1e-12);
  }
  DOUBLES_EQUAL(100.0 * kFoot, p.x(2), 0.02 * 100.0 * kFoot);
  CHECK(peak < 1.05 * 100.0 * kFoot);
  LONGS_EQUAL(0, out.faults);
  DOUBLES_EQUAL(500.0, out.thruster_cmd_rpm, 0.0);
}

// Gyro lost at 20 s: the stale fault is raised within the staleness limit and the law carries
// on with the depth-only observer; the dive still settles.
TEST(Autopilot, GyroLossFallsBackToTheObserverAndStillSettles) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  c.start.depth_setpoint_m = 100.0 * kFoot;
  c.observer_poles = {-0.6, -0.65, -0.7};
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  Inputs in;
  Outputs out;
  int first_fault_cycle = -1;
  double last_attitude_stamp = -1.0;
  for (std::uint32_t k = 0; k < 400 * 50; ++k) {
    const double t = k * kPeriod;
    const bool gyro = t < 20.0;
    in = sense(p, c, t, k, true, &out);
    if (!gyro) in.attitude.stamp_s = last_attitude_stamp;  // the driver keeps the last good frame
    else last_attitude_stamp = t;
    out = ap.step(in);
    if ((out.faults & safety::bit(safety::FaultId::attitude_stale)) != 0 && first_fault_cycle < 0) first_fault_cycle = static_cast<int>(k);
    p.step(out.plane_cmd_rad, kPeriod);
  }
  // Last frame at cycle 999 (t = 19.98 s); stale once now - stamp > 0.1 s, i.e. from cycle 1005,
  // raised on the second stale cycle (the monitor's default raise count of 2): cycle 1006.
  LONGS_EQUAL(1006, first_fault_cycle);
  CHECK(out.degraded);
  CHECK(out.mode == Mode::depth);
  DOUBLES_EQUAL(100.0 * kFoot, p.x(2), 0.02 * 100.0 * kFoot);
}

// observer.model = "4state" on Cristi1990's plant: the 4-state model is the 3-state one with a
// heave velocity that decays (w' = -w) and enters the depth rate (z' = w - U0 theta), as the true
// kinematics have it; the plant's w is 0. With the gyro lost at 20 s the full-order observer's
// estimates fly the law, and the dive still settles.
TEST(Autopilot, FourStateObserverFliesTheGyroLossToo) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  c.start.depth_setpoint_m = 100.0 * kFoot;
  c.observer_model = autopilot::ObserverModel::four_state;
  model::HeavePitchModel& m = c.heave_pitch_model;
  m.a << -1.0, 0.0, 0.0, 0.0,                    //
      0.0, -c.model.a1, -c.model.a2, 0.0,        //
      0.0, 1.0, 0.0, 0.0,                        //
      1.0, 0.0, -c.model.u0, 0.0;
  m.b << 0.0, c.model.b, 0.0, 0.0;
  m.speed_m_s = c.model.u0;
  m.min_speed_m_s = 0.5 * c.model.u0;
  m.max_speed_m_s = 2.0 * c.model.u0;
  c.observer_poles_4 = {-0.6, -0.65, -0.7, -0.75};
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  Inputs in;
  Outputs out;
  double last_attitude_stamp = -1.0;
  double worst_pitch_error = 0.0;
  for (std::uint32_t k = 0; k < 400 * 50; ++k) {
    const double t = k * kPeriod;
    in = sense(p, c, t, k, true, &out);
    if (t >= 20.0) in.attitude.stamp_s = last_attitude_stamp;
    else last_attitude_stamp = t;
    out = ap.step(in);
    if (t > 30.0) worst_pitch_error = std::fmax(worst_pitch_error, std::abs(out.est_pitch_rad - p.x(1)));
    p.step(out.plane_cmd_rad, kPeriod);
  }
  CHECK(out.degraded);
  CHECK(out.mode == Mode::depth);
  DOUBLES_EQUAL(100.0 * kFoot, p.x(2), 0.02 * 100.0 * kFoot);
  CHECK(worst_pitch_error < 0.01);  // rad, the estimate the law flew on after the loss

  // Flown outside the model's stated speed range, it is refused at init.
  c.model.u0 = 3.0 * m.speed_m_s;
  CHECK_FALSE(ap.init(c).ok());
}

TEST(Autopilot, IdleCommandsNeutralPlaneAndNoThrust) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  c.start.mode = Mode::idle;
  c.start.depth_setpoint_m = 20.0;
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  const Outputs out = ap.step(sense(p, c, 0.0, 0));
  DOUBLES_EQUAL(0.0, out.plane_cmd_rad, 0.0);
  DOUBLES_EQUAL(0.0, out.thruster_cmd_rpm, 0.0);
  CHECK(out.mode == Mode::idle);
}

TEST(Autopilot, DepthSetpointBeyondTheEnvelopeIsClippedAndFlagged) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  c.envelope.max_depth_m = 50.0;  // set points clipped to 50 - setpoint_margin_m (2 m) = 48 m
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  Inputs in = sense(p, c, 0.0, 0);
  in.setpoint = {80.0, 0.0, 1.5, 0.0};
  Outputs out = ap.step(in);
  DOUBLES_EQUAL(48.0, out.depth_setpoint_m, 0.0);
  // The monitor learns of the clipping from the core's observations of the cycle before: the
  // fault is in the status one cycle after the set point was clipped.
  CHECK((out.faults & safety::bit(safety::FaultId::setpoint_clipped)) == 0);
  in = sense(p, c, kPeriod, 1, true, &out);
  in.setpoint = {80.0, 0.0, 1.5, kPeriod};
  out = ap.step(in);
  DOUBLES_EQUAL(48.0, out.depth_setpoint_m, 0.0);
  CHECK((out.faults & safety::bit(safety::FaultId::setpoint_clipped)) != 0);
  CHECK((out.faults_raised & safety::bit(safety::FaultId::setpoint_clipped)) != 0);
}

TEST(Autopilot, ModeRequestIsTakenOncePerFrame) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  c.start.mode = Mode::idle;
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  // Cycle 0 leaves BOOT for IDLE; DEPTH needs arming first.
  Inputs in = sense(p, c, 0.0, 0);
  in.mode_request = {autopilot::ModeRequest::depth, 0.0, 0.0};
  Outputs out = ap.step(in);
  CHECK(out.mode == Mode::idle);
  CHECK(out.previous_mode == Mode::boot && out.cause == autopilot::TransitionCause::boot_complete);
  in = sense(p, c, 0.02, 1, true, &out);
  in.mode_request = {autopilot::ModeRequest::depth, 0.0, 0.0};  // judged now, behind the boot change
  out = ap.step(in);
  CHECK(out.mode == Mode::idle);
  CHECK(out.rejected == autopilot::RejectReason::not_armed);
  CHECK(out.rejected_request == autopilot::ModeRequest::depth);
  in = sense(p, c, 0.04, 2, true, &out);
  in.mode_request = {autopilot::ModeRequest::depth, 0.0, 0.0};  // the same frame again: ignored
  out = ap.step(in);
  CHECK(out.rejected == autopilot::RejectReason::none);
  in = sense(p, c, 0.06, 3, true, &out);
  in.mode_request = {autopilot::ModeRequest::arm, 0.0, 0.06};
  out = ap.step(in);
  CHECK(out.mode == Mode::armed && out.cause == autopilot::TransitionCause::request);
  DOUBLES_EQUAL(0.0, out.thruster_cmd_rpm, 0.0);
  in = sense(p, c, 0.08, 4, true, &out);
  in.mode_request = {autopilot::ModeRequest::depth, 0.0, 0.08};
  out = ap.step(in);
  CHECK(out.previous_mode == Mode::armed && out.mode == Mode::depth);
  in = sense(p, c, 0.10, 5, true, &out);
  in.mode_request = {autopilot::ModeRequest::start_mission, 0.0, 0.10};  // only from ARMED
  out = ap.step(in);
  CHECK(out.mode == Mode::depth);
  CHECK(out.rejected == autopilot::RejectReason::illegal_transition);
}

// With the command generator on, the law tracks a reference whose rate never exceeds the limit
// (guidance/command_generator.hpp), starting from the depth the vehicle is at, and still settles.
TEST(Autopilot, GuidanceShapesTheStepWithinTheDepthRateLimit) {
  Autopilot ap;
  AutopilotConfig c = cristi1990_config();
  c.start.depth_setpoint_m = 100.0 * kFoot;
  c.guidance = autopilot::GuidanceConfig{true, 0.3, 0.2};
  CHECK(ap.init(c).ok());
  LinearPlant p{c.model};
  p.x(2) = 3.0;
  double previous_ref = 3.0;
  double peak_ref_rate = 0.0;
  Outputs out;
  for (std::uint32_t k = 0; k < 600 * 50; ++k) {
    out = ap.step(sense(p, c, k * kPeriod, k, true, &out));
    if (k == 0) DOUBLES_EQUAL(3.0, out.depth_reference_m, 0.01);  // starts where the vehicle is
    peak_ref_rate = std::fmax(peak_ref_rate, std::fabs(out.depth_reference_m - previous_ref) / kPeriod);
    previous_ref = out.depth_reference_m;
    p.step(out.plane_cmd_rad, kPeriod);
  }
  CHECK(peak_ref_rate <= 0.2 * (1.0 + 1e-6));
  DOUBLES_EQUAL(100.0 * kFoot, out.depth_reference_m, 1e-6);
  DOUBLES_EQUAL(100.0 * kFoot, p.x(2), 0.02 * 100.0 * kFoot);
  DOUBLES_EQUAL(100.0 * kFoot, out.depth_setpoint_m, 0.0);  // the log keeps the set point itself
}
