// The mode manager: every request from every mode (table), each rejection reason, the precedence
// of one cycle's events, and the configured mission's leg changes on their exact cycle.
#include <cstdio>
#include <string>

#include "autopilot/mode_manager.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using autopilot::judge_request;
using autopilot::Mode;
using autopilot::ModeChange;
using autopilot::ModeCycleInput;
using autopilot::ModeManager;
using autopilot::ModeManagerConfig;
using autopilot::ModeRequest;
using autopilot::RejectReason;
using autopilot::RequestContext;
using autopilot::TransitionCause;
using safety::bit;
using safety::FaultId;

namespace {

// Nominal: 10 m down, depth and altitude valid, no fault, a mission whose first leg is DEPTH.
RequestContext nominal() {
  RequestContext c;
  c.depth_valid = true;
  c.depth_m = 10.0;
  c.altitude_valid = true;
  c.mission_configured = true;
  c.first_leg_mode = Mode::depth;
  c.surface_depth_m = 0.5;
  return c;
}

struct Row {
  Mode mode;
  ModeRequest request;
  Mode target;
  RejectReason reason;
};

using M = Mode;
using Q = ModeRequest;
using R = RejectReason;
constexpr R ok = R::none;

// Every (mode, request) pair under the nominal context.
constexpr Row kTable[] = {
    // BOOT: nothing is accepted before the designs and the first valid depth.
    {M::boot, Q::none, M::boot, ok},
    {M::boot, Q::disarm, M::boot, R::illegal_transition},
    {M::boot, Q::arm, M::boot, R::illegal_transition},
    {M::boot, Q::depth, M::boot, R::not_armed},
    {M::boot, Q::altitude, M::boot, R::not_armed},
    {M::boot, Q::pitch, M::boot, R::not_armed},
    {M::boot, Q::surface, M::boot, R::not_armed},
    {M::boot, Q::abort, M::boot, R::not_armed},
    {M::boot, Q::start_mission, M::boot, R::not_armed},
    // IDLE
    {M::idle, Q::none, M::idle, ok},
    {M::idle, Q::disarm, M::idle, ok},
    {M::idle, Q::arm, M::armed, ok},
    {M::idle, Q::depth, M::idle, R::not_armed},
    {M::idle, Q::altitude, M::idle, R::not_armed},
    {M::idle, Q::pitch, M::idle, R::not_armed},
    {M::idle, Q::surface, M::idle, R::not_armed},
    {M::idle, Q::abort, M::idle, R::not_armed},
    {M::idle, Q::start_mission, M::idle, R::not_armed},
    // ARMED
    {M::armed, Q::disarm, M::idle, ok},
    {M::armed, Q::arm, M::armed, ok},
    {M::armed, Q::depth, M::depth, ok},
    {M::armed, Q::altitude, M::altitude, ok},
    {M::armed, Q::pitch, M::pitch, ok},
    {M::armed, Q::surface, M::surface, ok},
    {M::armed, Q::abort, M::abort, ok},
    {M::armed, Q::start_mission, M::depth, ok},
    // DEPTH
    {M::depth, Q::disarm, M::idle, ok},
    {M::depth, Q::arm, M::depth, R::illegal_transition},
    {M::depth, Q::depth, M::depth, ok},
    {M::depth, Q::altitude, M::altitude, ok},
    {M::depth, Q::pitch, M::pitch, ok},
    {M::depth, Q::surface, M::surface, ok},
    {M::depth, Q::abort, M::abort, ok},
    {M::depth, Q::start_mission, M::depth, R::illegal_transition},
    // ALTITUDE
    {M::altitude, Q::disarm, M::idle, ok},
    {M::altitude, Q::arm, M::altitude, R::illegal_transition},
    {M::altitude, Q::depth, M::depth, ok},
    {M::altitude, Q::altitude, M::altitude, ok},
    {M::altitude, Q::pitch, M::pitch, ok},
    {M::altitude, Q::surface, M::surface, ok},
    {M::altitude, Q::abort, M::abort, ok},
    {M::altitude, Q::start_mission, M::altitude, R::illegal_transition},
    // PITCH
    {M::pitch, Q::disarm, M::idle, ok},
    {M::pitch, Q::arm, M::pitch, R::illegal_transition},
    {M::pitch, Q::depth, M::depth, ok},
    {M::pitch, Q::altitude, M::altitude, ok},
    {M::pitch, Q::pitch, M::pitch, ok},
    {M::pitch, Q::surface, M::surface, ok},
    {M::pitch, Q::abort, M::abort, ok},
    {M::pitch, Q::start_mission, M::pitch, R::illegal_transition},
    // SURFACE
    {M::surface, Q::disarm, M::idle, ok},
    {M::surface, Q::arm, M::surface, R::illegal_transition},
    {M::surface, Q::depth, M::depth, ok},
    {M::surface, Q::altitude, M::altitude, ok},
    {M::surface, Q::pitch, M::pitch, ok},
    {M::surface, Q::surface, M::surface, ok},
    {M::surface, Q::abort, M::abort, ok},
    {M::surface, Q::start_mission, M::surface, R::illegal_transition},
    // ABORT at 10 m: latched.
    {M::abort, Q::none, M::abort, ok},
    {M::abort, Q::disarm, M::abort, R::abort_latched},
    {M::abort, Q::arm, M::abort, R::abort_latched},
    {M::abort, Q::depth, M::abort, R::abort_latched},
    {M::abort, Q::altitude, M::abort, R::abort_latched},
    {M::abort, Q::pitch, M::abort, R::abort_latched},
    {M::abort, Q::surface, M::abort, R::abort_latched},
    {M::abort, Q::abort, M::abort, ok},
    {M::abort, Q::start_mission, M::abort, R::abort_latched},
};

void check_row(const Row& row, const RequestContext& ctx, const char* what) {
  const auto v = judge_request(row.mode, row.request, ctx);
  const std::string text = std::string(what) + ": " + autopilot::to_string(row.mode) + " + " +
                           autopilot::to_string(row.request) + " -> " + autopilot::to_string(v.target) + " / " +
                           autopilot::to_string(v.reason);
  CHECK_TEXT(v.target == row.target, text.c_str());
  CHECK_TEXT(v.reason == row.reason, text.c_str());
}

}  // namespace

TEST_GROUP(JudgeRequest){};

TEST(JudgeRequest, EveryRequestFromEveryModeUnderNominalConditions) {
  for (const Row& row : kTable) check_row(row, nominal(), "nominal");
  // 9 requests x 8 modes, less the three `none` rows left out for ARMED..SURFACE (none never acts).
  LONGS_EQUAL(9 * 8 - 5, sizeof kTable / sizeof kTable[0]);
}

TEST(JudgeRequest, ACodeOutsideTheEnumIsAnUnknownRequest) {
  for (std::uint8_t m = 0; m < autopilot::kModeCount; ++m) {
    const auto v = judge_request(static_cast<Mode>(m), static_cast<ModeRequest>(9), nominal());
    CHECK(v.reason == R::unknown_request);
    CHECK(v.target == static_cast<Mode>(m));
  }
  CHECK(judge_request(M::armed, static_cast<ModeRequest>(255), nominal()).reason == R::unknown_request);
}

TEST(JudgeRequest, DisarmInAbortOnlyWithAValidDepthAboveTheSurfaceDepth) {
  RequestContext c = nominal();
  c.depth_m = 0.49;
  check_row({M::abort, Q::disarm, M::idle, ok}, c, "at the surface");
  c.depth_m = 0.5;  // not shallower than surface_depth_m
  check_row({M::abort, Q::disarm, M::abort, R::abort_latched}, c, "at the surface depth");
  c.depth_m = 0.1;
  c.depth_valid = false;  // a dead pressure sensor cannot say it is at the surface
  check_row({M::abort, Q::disarm, M::abort, R::abort_latched}, c, "depth invalid");
}

TEST(JudgeRequest, ArmingNeedsADepthAndWorkingActuators) {
  RequestContext c = nominal();
  c.depth_valid = false;
  check_row({M::idle, Q::arm, M::idle, R::fault_active}, c, "no depth");
  for (FaultId f : {FaultId::servo_stale, FaultId::servo_jammed, FaultId::servo_slow, FaultId::servo_node_silent,
                    FaultId::thruster_stale, FaultId::thruster_lost, FaultId::thruster_node_silent}) {
    c = nominal();
    c.faults = bit(f);
    check_row({M::idle, Q::arm, M::idle, R::fault_active}, c, safety::to_string(f));
  }
  c = nominal();
  c.faults = c.blocking = bit(FaultId::bus_off);
  check_row({M::idle, Q::arm, M::idle, R::fault_active}, c, "blocking");
  c = nominal();
  c.faults = bit(FaultId::attitude_stale) | bit(FaultId::mission_silent);  // degrade / not blocking
  check_row({M::idle, Q::arm, M::armed, ok}, c, "non-blocking faults");
}

TEST(JudgeRequest, ABlockingFaultRefusesEveryMissionModeButNotSurfaceAbortOrDisarm) {
  RequestContext c = nominal();
  c.faults = c.blocking = bit(FaultId::depth_stale);
  for (Q q : {Q::depth, Q::altitude, Q::pitch, Q::start_mission}) {
    check_row({M::armed, q, M::armed, R::fault_active}, c, "blocking");
  }
  check_row({M::armed, Q::surface, M::surface, ok}, c, "blocking");
  check_row({M::armed, Q::abort, M::abort, ok}, c, "blocking");
  check_row({M::armed, Q::disarm, M::idle, ok}, c, "blocking");
  check_row({M::depth, Q::depth, M::depth, ok}, c, "present mode");  // no change is no rejection
}

TEST(JudgeRequest, AltitudeNeedsAValidAltitude) {
  RequestContext c = nominal();
  c.altitude_valid = false;
  check_row({M::armed, Q::altitude, M::armed, R::no_altitude}, c, "no altitude");
  check_row({M::depth, Q::altitude, M::depth, R::no_altitude}, c, "no altitude");
  check_row({M::altitude, Q::altitude, M::altitude, ok}, c, "present mode");
  c.first_leg_mode = Mode::altitude;
  check_row({M::armed, Q::start_mission, M::armed, R::no_altitude}, c, "altitude first leg");
}

TEST(JudgeRequest, StartMissionNeedsAMissionAndIsANoOpWhileFlyingIt) {
  RequestContext c = nominal();
  c.mission_configured = false;
  check_row({M::armed, Q::start_mission, M::armed, R::no_mission}, c, "no mission");
  c = nominal();
  c.first_leg_mode = Mode::pitch;
  check_row({M::armed, Q::start_mission, M::pitch, ok}, c, "pitch first leg");
  c.mission_active = true;
  check_row({M::pitch, Q::start_mission, M::pitch, ok}, c, "flying it");
}

// ---------------------------------------------------------------------------------------------

namespace {

constexpr double kT = 0.02;

struct Driver {
  ModeManager mm;
  guidance::Mission mission;
  ModeManagerConfig config;
  ModeCycleInput in;
  int k{0};
  double stamp{-1.0};

  void init() { mm.init(config, mission); }
  ModeChange step() {
    in.time_s = k * kT;
    const ModeChange c = mm.step(in);
    ++k;
    return c;
  }
  // A new request frame this cycle.
  ModeChange request(ModeRequest r) {
    in.request = r;
    in.request_stamp_s = k * kT;
    return step();
  }
};

guidance::MissionLeg leg_for(guidance::LegKind kind, double target, double duration_s) {
  guidance::MissionLeg l;
  l.kind = kind;
  l.target = target;
  l.end = guidance::LegEnd::duration;
  l.duration_s = duration_s;
  return l;
}

}  // namespace

TEST_GROUP(ModeManager) {
  Driver d;
  void setup() override {
    d.in.context = nominal();
  }
};

TEST(ModeManager, BootWaitsForReadinessThenEntersTheStartMode) {
  d.config.start_mode = Mode::armed;
  d.init();
  ModeChange c = d.request(ModeRequest::arm);  // cycle 0, not ready
  CHECK(c.mode == Mode::boot);
  CHECK(c.rejected == R::illegal_transition);
  CHECK(c.rejected_request == ModeRequest::arm);
  c = d.step();
  CHECK(!c.changed());
  CHECK(c.rejected == R::none);  // the same frame is not judged twice
  d.in.ready = true;
  c = d.step();  // cycle 2
  CHECK(c.previous == Mode::boot);
  CHECK(c.mode == Mode::armed);
  CHECK(c.cause == TransitionCause::boot_complete);
  CHECK(c.cause_fault == FaultId::count);
}

TEST(ModeManager, IdleArmedDepthSurfaceIdleOnRequestsThenSurfaced) {
  d.config.surfaced_hold_s = 1.0;
  d.init();
  d.in.ready = true;
  CHECK(d.step().mode == Mode::idle);  // default start mode
  ModeChange c = d.request(ModeRequest::depth);
  CHECK(c.rejected == R::not_armed);
  c = d.request(ModeRequest::arm);
  CHECK(c.mode == Mode::armed && c.cause == TransitionCause::request);
  c = d.request(ModeRequest::depth);
  CHECK(c.previous == Mode::armed && c.mode == Mode::depth && c.cause == TransitionCause::request);
  c = d.request(ModeRequest::surface);  // cycle 4
  CHECK(c.mode == Mode::surface);
  d.in.context.depth_m = 0.3;  // at the surface from cycle 5 (t = 0.1 s)
  for (int k = 5; k < 55; ++k) CHECK(d.step().mode == Mode::surface);
  c = d.step();  // cycle 55: t = 1.1 s, 1 s after the first cycle at the surface
  CHECK(c.previous == Mode::surface && c.mode == Mode::idle && c.cause == TransitionCause::surfaced);
}

TEST(ModeManager, SurfaceStaysWhenIdleAtTheSurfaceIsOff) {
  d.config.start_mode = Mode::depth;
  d.config.idle_when_surfaced = false;
  d.config.surfaced_hold_s = 0.0;
  d.init();
  d.in.ready = true;
  (void)d.step();
  CHECK(d.request(ModeRequest::surface).mode == Mode::surface);
  d.in.context.depth_m = 0.0;
  for (int k = 0; k < 500; ++k) CHECK(d.step().mode == Mode::surface);
}

TEST(ModeManager, AFailsafeAbortComesFirstAndTheRequestIsJudgedNextCycle) {
  d.config.start_mode = Mode::depth;
  d.init();
  d.in.ready = true;
  (void)d.step();
  d.in.failsafe.abort = true;
  d.in.failsafe.abort_fault = FaultId::depth_stale;
  ModeChange c = d.request(ModeRequest::pitch);  // cycle 1: the abort wins
  CHECK(c.previous == Mode::depth && c.mode == Mode::abort);
  CHECK(c.cause == TransitionCause::fault);
  CHECK(c.cause_fault == FaultId::depth_stale);
  CHECK(c.rejected == R::none);
  d.in.request_stamp_s = 0.02;  // the same frame, still on the bus
  c = d.step();                // cycle 2: now judged against ABORT
  CHECK(!c.changed());
  CHECK(c.rejected == R::abort_latched && c.rejected_request == ModeRequest::pitch);
  c = d.step();
  CHECK(c.rejected == R::none);  // once
}

TEST(ModeManager, ARequestForThePresentModeIsNeitherAChangeNorARejection) {
  d.config.start_mode = Mode::depth;
  d.init();
  d.in.ready = true;
  (void)d.step();
  const ModeChange c = d.request(ModeRequest::depth);
  CHECK(!c.changed());
  CHECK(c.cause == TransitionCause::none);
  CHECK(c.rejected == R::none);
}

TEST(ModeManager, FailsafeSurfaceCarriesItsCause) {
  d.config.start_mode = Mode::pitch;
  d.init();
  d.in.ready = true;
  (void)d.step();
  d.in.failsafe.surface = true;
  d.in.failsafe.surface_cause = TransitionCause::mission_silent;
  d.in.failsafe.surface_fault = FaultId::mission_silent;
  const ModeChange c = d.step();
  CHECK(c.previous == Mode::pitch && c.mode == Mode::surface);
  CHECK(c.cause == TransitionCause::mission_silent && c.cause_fault == FaultId::mission_silent);
  CHECK(!d.step().changed());  // SURFACE is not left for SURFACE
}

// Legs of 1 s DEPTH then 0.5 s PITCH, started by a request at cycle 1 (t = 0.02 s): the PITCH leg
// begins on cycle 1 + 50 = 51 and the mission ends on cycle 51 + 25 = 76.
TEST(ModeManager, DurationLegsChangeOnTheirExactCycle) {
  d.config.start_mode = Mode::armed;
  d.mission.legs[0] = leg_for(guidance::LegKind::depth, 10.0, 1.0);
  d.mission.legs[1] = leg_for(guidance::LegKind::pitch, 0.1, 0.5);
  d.mission.count = 2;
  d.init();
  d.in.ready = true;
  CHECK(d.step().mode == Mode::armed);
  ModeChange c = d.request(ModeRequest::start_mission);
  CHECK(c.mode == Mode::depth && c.cause == TransitionCause::request && c.leg_started);
  LONGS_EQUAL(1, d.mm.mission().leg_number());
  for (int k = 2; k < 51; ++k) {
    c = d.step();
    CHECK(!c.changed() && !c.leg_started);
  }
  c = d.step();  // cycle 51
  CHECK(c.previous == Mode::depth && c.mode == Mode::pitch && c.cause == TransitionCause::mission_leg);
  CHECK(c.leg_started);
  LONGS_EQUAL(2, d.mm.mission().leg_number());
  for (int k = 52; k < 76; ++k) CHECK(!d.step().changed());
  c = d.step();  // cycle 76
  CHECK(c.mode == Mode::surface && c.cause == TransitionCause::mission_end);
  LONGS_EQUAL(0, d.mm.mission().leg_number());
}

// Until settled, tolerance 0.5 m, hold 2 s: in band from cycle 100, out at cycle 120, back in
// from cycle 121, so settled 2 s (100 cycles) later, on cycle 221. The next leg is DEPTH too:
// a new leg without a mode change.
TEST(ModeManager, UntilSettledLegEndsAfterAnUnbrokenHold) {
  d.config.start_mission = true;
  guidance::MissionLeg l = leg_for(guidance::LegKind::depth, 10.0, 0.0);
  l.end = guidance::LegEnd::until_settled;
  l.tolerance = 0.5;
  l.hold_s = 2.0;
  l.timeout_s = 60.0;
  d.mission.legs[0] = l;
  d.mission.legs[1] = leg_for(guidance::LegKind::depth, 20.0, 100.0);
  d.mission.count = 2;
  d.init();
  d.in.ready = true;
  ModeChange c = d.step();  // cycle 0: boot straight into the mission
  CHECK(c.mode == Mode::depth && c.cause == TransitionCause::boot_complete && c.leg_started);
  LONGS_EQUAL(1, d.mm.mission().leg_number());
  int changed_at = -1;
  for (int k = 1; k < 400 && changed_at < 0; ++k) {
    d.in.leg_error = k < 100 ? 5.0 : k < 120 ? 0.3 : k == 120 ? -0.6 : 0.2;
    c = d.step();
    if (c.leg_started) changed_at = k;
    CHECK(!c.changed());
  }
  LONGS_EQUAL(221, changed_at);
  LONGS_EQUAL(2, d.mm.mission().leg_number());
}

// Never settles: the 3 s timeout ends the leg on cycle 1 + 150 = 151 (started at cycle 1).
TEST(ModeManager, UntilSettledLegTimesOut) {
  d.config.start_mode = Mode::armed;
  guidance::MissionLeg l = leg_for(guidance::LegKind::depth, 10.0, 0.0);
  l.end = guidance::LegEnd::until_settled;
  l.timeout_s = 3.0;
  d.mission.legs[0] = l;
  d.mission.count = 1;
  d.init();
  d.in.ready = true;
  (void)d.step();
  (void)d.request(ModeRequest::start_mission);
  d.in.leg_error = 5.0;
  int ended_at = -1;
  for (int k = 2; k < 400 && ended_at < 0; ++k) {
    const ModeChange c = d.step();
    if (c.changed()) {
      ended_at = k;
      CHECK(c.mode == Mode::surface && c.cause == TransitionCause::mission_end);
    }
  }
  LONGS_EQUAL(151, ended_at);
}

TEST(ModeManager, AnotherModeRequestLeavesTheMissionTheSameModeDoesNot) {
  d.config.start_mission = true;
  d.mission.legs[0] = leg_for(guidance::LegKind::depth, 10.0, 100.0);
  d.mission.count = 1;
  d.init();
  d.in.ready = true;
  (void)d.step();
  CHECK(!d.request(ModeRequest::depth).changed());
  LONGS_EQUAL(1, d.mm.mission().leg_number());
  const ModeChange c = d.request(ModeRequest::pitch);
  CHECK(c.mode == Mode::pitch && c.cause == TransitionCause::request);
  LONGS_EQUAL(0, d.mm.mission().leg_number());
}

TEST(ModeManager, StartMissionWithoutLegsIsRefusedAndStartModeMissionFallsBack) {
  d.config.start_mission = true;  // no legs: the plain start mode (idle)
  d.init();
  d.in.ready = true;
  CHECK(d.step().mode == Mode::idle);
  (void)d.request(ModeRequest::arm);
  const ModeChange c = d.request(ModeRequest::start_mission);
  CHECK(c.rejected == R::no_mission && c.mode == Mode::armed);
}

TEST(ModeManager, AbortStopsTheMissionAndOnlyDisarmAtTheSurfaceLeavesIt) {
  d.config.start_mission = true;
  d.mission.legs[0] = leg_for(guidance::LegKind::depth, 10.0, 100.0);
  d.mission.count = 1;
  d.init();
  d.in.ready = true;
  (void)d.step();
  CHECK(d.request(ModeRequest::abort).mode == Mode::abort);
  LONGS_EQUAL(0, d.mm.mission().leg_number());
  CHECK(d.request(ModeRequest::disarm).rejected == R::abort_latched);  // 10 m
  d.in.context.depth_m = 0.2;
  const ModeChange c = d.request(ModeRequest::disarm);
  CHECK(c.previous == Mode::abort && c.mode == Mode::idle && c.cause == TransitionCause::request);
}
