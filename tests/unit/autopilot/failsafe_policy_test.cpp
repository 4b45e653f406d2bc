// The failsafe policy: each rule's default reaction, its alternatives, where it acts (flying
// modes only), the ABORT styles, the blocking set, and the mission-silent delay.
#include "safety/failsafe_policy.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using autopilot::Mode;
using autopilot::TransitionCause;
using safety::AbortPlane;
using safety::AbortThrust;
using safety::bit;
using safety::decide;
using safety::FailsafeConfig;
using safety::FailsafeRule;
using safety::FaultId;
using safety::PolicyInput;
using safety::Reaction;

namespace {
PolicyInput in(Mode m, safety::FaultSet active, safety::FaultSet raised = 0) {
  PolicyInput p;
  p.mode = m;
  p.active = active;
  p.raised = raised;
  return p;
}
const FailsafeConfig kDefaults{};
}  // namespace

TEST_GROUP(FailsafePolicy){};

TEST(FailsafePolicy, NoFaultNoAction) {
  const auto a = decide(in(Mode::depth, 0), kDefaults);
  CHECK(!a.abort && !a.surface && !a.degraded());
  CHECK(a.thrust == AbortThrust::rise && a.plane == AbortPlane::pitch_law);
  LONGS_EQUAL(0, a.blocking);
}

TEST(FailsafePolicy, GyroLostDegradesOntoTheObserver) {
  for (FaultId f : {FaultId::attitude_stale, FaultId::attitude_frame_errors, FaultId::attitude_jump,
                    FaultId::attitude_stuck, FaultId::attitude_node_silent}) {
    const auto a = decide(in(Mode::depth, bit(f), bit(f)), kDefaults);
    CHECK_TEXT(!a.abort, safety::to_string(f));
    CHECK(a.use_observer && !a.use_fallback_law && a.degraded());
    CHECK(a.plane == AbortPlane::pitch_law);  // an abort would fly on the observer's pitch
    LONGS_EQUAL(0, a.blocking);
  }
  FailsafeConfig c;
  c.set(FailsafeRule::attitude_lost, Reaction::abort);
  const auto a = decide(in(Mode::depth, bit(FaultId::attitude_stale)), c);
  CHECK(a.abort && a.abort_fault == FaultId::attitude_stale && !a.use_observer);
}

TEST(FailsafePolicy, GyroAndDepthBothLostFixTheAbortPlane) {
  const auto a = decide(in(Mode::depth, bit(FaultId::attitude_stale) | bit(FaultId::depth_stale)), kDefaults);
  CHECK(a.abort && a.plane == AbortPlane::fixed);
}

// abort.plane_without_gyro = "fixed": the gyro alone lost fixes the plane, the depth alone does not.
TEST(FailsafePolicy, AConfigurationThatDistrustsItsObserverFixesThePlaneWithoutTheGyro) {
  FailsafeConfig c;
  c.set(FailsafeRule::attitude_lost, Reaction::abort);
  c.fixed_plane_without_gyro = true;
  const auto gyro = decide(in(Mode::depth, bit(FaultId::attitude_stale)), c);
  CHECK(gyro.abort && gyro.plane == AbortPlane::fixed);
  const auto depth = decide(in(Mode::depth, bit(FaultId::depth_stale)), c);
  CHECK(depth.abort && depth.plane == AbortPlane::pitch_law);
}

TEST(FailsafePolicy, DepthLostOrImplausibleAborts) {
  for (FaultId f : {FaultId::depth_stale, FaultId::depth_frame_errors, FaultId::depth_out_of_range,
                    FaultId::depth_jump, FaultId::depth_stuck, FaultId::pressure_node_silent}) {
    const auto a = decide(in(Mode::depth, bit(f), bit(f)), kDefaults);
    CHECK_TEXT(a.abort, safety::to_string(f));
    CHECK(a.abort_fault == f);
    CHECK(a.thrust == AbortThrust::rise && a.plane == AbortPlane::pitch_law);  // gyro still flies it
    LONGS_EQUAL(bit(f), a.blocking);
  }
}

TEST(FailsafePolicy, JammedPlaneAbortsWithReducedThrust) {
  const auto a = decide(in(Mode::pitch, bit(FaultId::servo_jammed)), kDefaults);
  CHECK(a.abort && a.abort_fault == FaultId::servo_jammed);
  CHECK(a.thrust == AbortThrust::jammed);
}

TEST(FailsafePolicy, SlowPlaneDegradesToThePlainSmcOrAbortsByConfig) {
  auto a = decide(in(Mode::depth, bit(FaultId::servo_slow)), kDefaults);
  CHECK(!a.abort && a.use_fallback_law && !a.use_observer && a.degraded());
  FailsafeConfig c;
  c.set(FailsafeRule::servo_slow, Reaction::abort);
  a = decide(in(Mode::depth, bit(FaultId::servo_slow)), c);
  CHECK(a.abort && a.abort_fault == FaultId::servo_slow && !a.use_fallback_law);
  c.set(FailsafeRule::servo_slow, Reaction::log);
  a = decide(in(Mode::depth, bit(FaultId::servo_slow)), c);
  CHECK(!a.abort && !a.degraded());
}

TEST(FailsafePolicy, PlaneFeedbackLostDegrades) {
  const auto a = decide(in(Mode::depth, bit(FaultId::servo_stale)), kDefaults);
  CHECK(!a.abort && a.use_fallback_law);
}

TEST(FailsafePolicy, ThrusterLostAbortsByBuoyancy) {
  for (FaultId f : {FaultId::thruster_lost, FaultId::thruster_stale, FaultId::thruster_node_silent}) {
    const auto a = decide(in(Mode::depth, bit(f)), kDefaults);
    CHECK_TEXT(a.abort && a.abort_fault == f, safety::to_string(f));
    CHECK(a.thrust == AbortThrust::none);
  }
  // Thruster and plane both gone: no thrust (a jammed plane only reduces it).
  const auto a = decide(in(Mode::abort, bit(FaultId::thruster_lost) | bit(FaultId::servo_jammed)), kDefaults);
  CHECK(a.thrust == AbortThrust::none);
}

TEST(FailsafePolicy, MaxDepthAbortsAndBusOffAborts) {
  auto a = decide(in(Mode::depth, bit(FaultId::max_depth)), kDefaults);
  CHECK(a.abort && a.abort_fault == FaultId::max_depth);
  a = decide(in(Mode::surface, bit(FaultId::bus_off)), kDefaults);
  CHECK(a.abort && a.abort_fault == FaultId::bus_off);
}

TEST(FailsafePolicy, MinAltitudeClimbs) {
  auto a = decide(in(Mode::depth, bit(FaultId::min_altitude)), kDefaults);
  CHECK(!a.abort && a.min_altitude_climb && a.degraded());
  FailsafeConfig c;
  c.set(FailsafeRule::min_altitude, Reaction::abort);
  a = decide(in(Mode::depth, bit(FaultId::min_altitude)), c);
  CHECK(a.abort && a.abort_fault == FaultId::min_altitude);
}

TEST(FailsafePolicy, AltitudeLostSurfacesOnlyInAltitudeMode) {
  auto a = decide(in(Mode::altitude, bit(FaultId::altitude_invalid)), kDefaults);
  CHECK(a.surface && a.surface_cause == TransitionCause::fault && a.surface_fault == FaultId::altitude_invalid);
  a = decide(in(Mode::depth, bit(FaultId::altitude_invalid)), kDefaults);
  CHECK(!a.surface && !a.abort);
  LONGS_EQUAL(0, a.blocking);
}

TEST(FailsafePolicy, MissionSilentContinuesThenSurfacesAfterTheConfiguredDelay) {
  PolicyInput p = in(Mode::depth, bit(FaultId::mission_silent));
  p.mission_silent_for_s = 59.98;
  CHECK(!decide(p, kDefaults).surface);  // 60 s by default
  p.mission_silent_for_s = 60.0;
  auto a = decide(p, kDefaults);
  CHECK(a.surface && a.surface_cause == TransitionCause::mission_silent && a.surface_fault == FaultId::mission_silent);
  p.mission_from_config = true;  // a configured mission does not need the mission computer
  CHECK(!decide(p, kDefaults).surface);
  FailsafeConfig c;
  c.set(FailsafeRule::mission_silent, Reaction::surface);
  p = in(Mode::pitch, bit(FaultId::mission_silent));
  CHECK(decide(p, c).surface);
  c.set(FailsafeRule::mission_silent, Reaction::abort);
  a = decide(p, c);
  CHECK(a.abort && a.abort_fault == FaultId::mission_silent);
  LONGS_EQUAL(0, a.blocking);  // the mission computer being silent does not block its own requests
}

TEST(FailsafePolicy, OverrunsDegradeToThePlainSmc) {
  const auto a = decide(in(Mode::depth, bit(FaultId::overruns)), kDefaults);
  CHECK(!a.abort && a.use_fallback_law);
}

TEST(FailsafePolicy, LoggedOnlyFaultsDoNothing) {
  for (FaultId f : {FaultId::bus_error_passive, FaultId::node_not_operational, FaultId::device_emergency,
                    FaultId::setpoint_clipped, FaultId::command_not_finite, FaultId::mission_node_silent,
                    FaultId::speed_invalid}) {
    const auto a = decide(in(Mode::depth, bit(f), bit(f)), kDefaults);
    CHECK_TEXT(!a.abort && !a.surface && !a.degraded(), safety::to_string(f));
  }
}

TEST(FailsafePolicy, OnlyFlyingModesAreLeftForAbortButTheFaultStillBlocks) {
  for (Mode m : {Mode::boot, Mode::idle, Mode::armed, Mode::abort}) {
    const auto a = decide(in(m, bit(FaultId::depth_stale)), kDefaults);
    CHECK_TEXT(!a.abort, autopilot::to_string(m));
    LONGS_EQUAL(bit(FaultId::depth_stale), a.blocking);
  }
  for (Mode m : {Mode::depth, Mode::altitude, Mode::pitch, Mode::surface}) {
    CHECK_TEXT(decide(in(m, bit(FaultId::depth_stale)), kDefaults).abort, autopilot::to_string(m));
  }
  // SURFACE is not left for SURFACE, nor ABORT for SURFACE.
  PolicyInput p = in(Mode::surface, bit(FaultId::mission_silent));
  p.mission_silent_for_s = 100.0;
  CHECK(!decide(p, kDefaults).surface);
  p.mode = Mode::abort;
  CHECK(!decide(p, kDefaults).surface);
}

TEST(FailsafePolicy, TheCauseIsTheFaultRaisedThisCycleElseTheLowestNumbered) {
  const safety::FaultSet both = bit(FaultId::depth_stale) | bit(FaultId::max_depth);
  CHECK(decide(in(Mode::depth, both, bit(FaultId::max_depth)), kDefaults).abort_fault == FaultId::max_depth);
  CHECK(decide(in(Mode::depth, both, 0), kDefaults).abort_fault == FaultId::depth_stale);
  CHECK(safety::naming_fault(0, 0) == FaultId::count);
}

TEST(FailsafePolicy, EveryRuleAcceptsItsDefault) {
  for (std::size_t i = 0; i < safety::kFailsafeRuleCount; ++i) {
    CHECK_TEXT((safety::kFailsafeRules[i].accepted & safety::reaction_bit(kDefaults.reaction[i])) != 0,
               safety::kFailsafeRules[i].key);
    CHECK(safety::kFailsafeRules[i].faults != 0U);
  }
}
