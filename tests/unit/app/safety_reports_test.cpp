// The app's safety reporting on its own, from synthetic Outputs: the 12-group summary of
// AUTOPILOT_STATUS, the held transition/rejection of AUTOPILOT_HEALTH, the EMCY schedule (code,
// register, id, count; at most two per cycle; error reset), and the event lines.
#include <cstdio>
#include <string>

#include "app/emcy_scheduler.hpp"
#include "app/event_log.hpp"
#include "app/fault_summary.hpp"
#include "app/health_report.hpp"
#include "cycle/fault_id.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using hal::can::StatusFaultGroup;
using safety::bit;
using safety::FaultId;

namespace {

unsigned group_bit(StatusFaultGroup g) { return 1U << static_cast<unsigned>(g); }

std::string lines_of(const app::CycleRecord& r) {
  char buffer[4096] = {};
  std::FILE* f = fmemopen(buffer, sizeof buffer, "w");
  app::write_event_lines(f, r);
  std::fclose(f);
  return buffer;
}

}  // namespace

TEST_GROUP(FaultSummary){};

TEST(FaultSummary, EveryFaultFallsInItsGroup) {
  struct Case {
    FaultId fault;
    StatusFaultGroup group;
  };
  const Case cases[] = {
      {FaultId::depth_stale, StatusFaultGroup::kDepth},         {FaultId::depth_frame_errors, StatusFaultGroup::kDepth},
      {FaultId::depth_out_of_range, StatusFaultGroup::kDepth},  {FaultId::depth_jump, StatusFaultGroup::kDepth},
      {FaultId::depth_stuck, StatusFaultGroup::kDepth},         {FaultId::attitude_stale, StatusFaultGroup::kAttitude},
      {FaultId::attitude_frame_errors, StatusFaultGroup::kAttitude}, {FaultId::attitude_jump, StatusFaultGroup::kAttitude},
      {FaultId::attitude_stuck, StatusFaultGroup::kAttitude},   {FaultId::servo_stale, StatusFaultGroup::kServo},
      {FaultId::servo_jammed, StatusFaultGroup::kServo},        {FaultId::servo_slow, StatusFaultGroup::kServo},
      {FaultId::thruster_stale, StatusFaultGroup::kThruster},   {FaultId::thruster_lost, StatusFaultGroup::kThruster},
      {FaultId::altitude_invalid, StatusFaultGroup::kAltitude}, {FaultId::mission_silent, StatusFaultGroup::kMission},
      {FaultId::pressure_node_silent, StatusFaultGroup::kNetwork}, {FaultId::attitude_node_silent, StatusFaultGroup::kNetwork},
      {FaultId::servo_node_silent, StatusFaultGroup::kNetwork}, {FaultId::thruster_node_silent, StatusFaultGroup::kNetwork},
      {FaultId::echo_node_silent, StatusFaultGroup::kNetwork},  {FaultId::mission_node_silent, StatusFaultGroup::kNetwork},
      {FaultId::node_not_operational, StatusFaultGroup::kNetwork}, {FaultId::device_emergency, StatusFaultGroup::kEmergency},
      {FaultId::bus_off, StatusFaultGroup::kBus},               {FaultId::bus_error_passive, StatusFaultGroup::kBus},
      {FaultId::overruns, StatusFaultGroup::kTiming},           {FaultId::max_depth, StatusFaultGroup::kEnvelope},
      {FaultId::min_altitude, StatusFaultGroup::kEnvelope},     {FaultId::setpoint_clipped, StatusFaultGroup::kEnvelope},
      {FaultId::command_not_finite, StatusFaultGroup::kCommand}, {FaultId::speed_invalid, StatusFaultGroup::kThruster},
  };
  UNSIGNED_LONGS_EQUAL(safety::kFaultCount, sizeof cases / sizeof cases[0]);
  for (const Case& c : cases) {
    UNSIGNED_LONGS_EQUAL_TEXT(group_bit(c.group), app::fault_summary(bit(c.fault)), safety::to_string(c.fault));
  }
}

TEST(FaultSummary, GroupsAreOredAndTheSummaryFitsTwelveBits) {
  UNSIGNED_LONGS_EQUAL(0, app::fault_summary(0));
  // depth_stale + depth_jump -> bit 0 once; servo_jammed -> bit 2; max_depth -> bit 9.
  UNSIGNED_LONGS_EQUAL(0x205, app::fault_summary(bit(FaultId::depth_stale) | bit(FaultId::depth_jump) |
                                                 bit(FaultId::servo_jammed) | bit(FaultId::max_depth)));
  UNSIGNED_LONGS_EQUAL(0xFFF, app::fault_summary(0xFFFF'FFFFU));  // all 32 faults: all 12 groups
  UNSIGNED_LONGS_EQUAL(0x008, app::fault_summary(0x8000'0000U));  // bit 31, speed_invalid: thruster
}

TEST_GROUP(HealthLatch){};

TEST(HealthLatch, HoldsTheLastTransitionAndRejectionUntilARequestIsTaken) {
  app::HealthLatch latch;
  autopilot::Outputs o;
  o.mode = o.previous_mode = autopilot::Mode::depth;
  o.faults = bit(FaultId::setpoint_clipped);
  o.degraded = true;
  o.mission_leg = 2;
  latch.update(o);
  hal::AutopilotHealth h = latch.report();
  UNSIGNED_LONGS_EQUAL(bit(FaultId::setpoint_clipped), h.faults);
  CHECK(h.degraded);
  UNSIGNED_LONGS_EQUAL(2, h.mission_leg);
  UNSIGNED_LONGS_EQUAL(0, h.cause);
  UNSIGNED_LONGS_EQUAL(127, h.cause_fault);

  // DEPTH -> ABORT on depth_stale.
  o.mode = autopilot::Mode::abort;
  o.cause = autopilot::TransitionCause::fault;
  o.cause_fault = FaultId::depth_stale;
  latch.update(o);
  // A later cycle: nothing changes in Outputs, the frame still says why.
  o.previous_mode = autopilot::Mode::abort;
  o.cause = autopilot::TransitionCause::none;
  o.cause_fault = FaultId::count;
  o.rejected = autopilot::RejectReason::abort_latched;
  o.rejected_request = autopilot::ModeRequest::depth;
  latch.update(o);
  o.rejected = autopilot::RejectReason::none;
  o.rejected_request = autopilot::ModeRequest::none;
  latch.update(o);
  h = latch.report();
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(autopilot::TransitionCause::fault), h.cause);
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(FaultId::depth_stale), h.cause_fault);
  CHECK(h.previous_mode == hal::AutopilotMode::kDepth);
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(autopilot::RejectReason::abort_latched), h.rejected);
  CHECK(h.rejected_request == hal::ModeRequestCode::kDepth);

  // At the surface a disarm is taken: ABORT -> IDLE on request clears the held rejection.
  o.mode = autopilot::Mode::idle;
  o.previous_mode = autopilot::Mode::abort;
  o.cause = autopilot::TransitionCause::request;
  latch.update(o);
  h = latch.report();
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(autopilot::TransitionCause::request), h.cause);
  UNSIGNED_LONGS_EQUAL(127, h.cause_fault);
  CHECK(h.previous_mode == hal::AutopilotMode::kAbort);
  UNSIGNED_LONGS_EQUAL(0, h.rejected);
  CHECK(h.rejected_request == hal::ModeRequestCode::kNone);
}

TEST_GROUP(EmcyScheduler){};

TEST(EmcyScheduler, ErrorRegisterFollowsCia301) {
  UNSIGNED_LONGS_EQUAL(0x00, app::error_register(0));
  UNSIGNED_LONGS_EQUAL(0x11, app::error_register(bit(FaultId::depth_stale)));         // 0x8100
  UNSIGNED_LONGS_EQUAL(0x11, app::error_register(bit(FaultId::depth_frame_errors)));  // 0x8200
  UNSIGNED_LONGS_EQUAL(0x01, app::error_register(bit(FaultId::servo_jammed)));        // 0x5000
  UNSIGNED_LONGS_EQUAL(0x01, app::error_register(bit(FaultId::overruns)));            // 0x6100
  UNSIGNED_LONGS_EQUAL(0x81, app::error_register(bit(FaultId::max_depth)));           // 0xFF01
  UNSIGNED_LONGS_EQUAL(0x91, app::error_register(bit(FaultId::bus_off) | bit(FaultId::max_depth)));
}

TEST(EmcyScheduler, ThreeFaultsInOneCycleGoOutTwoThenOneThenTheReset) {
  app::EmcyScheduler s;
  app::EmcyScheduler::Frames f{};
  autopilot::Outputs o;
  o.faults = o.faults_raised = bit(FaultId::depth_stale) | bit(FaultId::servo_jammed) | bit(FaultId::max_depth);
  UNSIGNED_LONGS_EQUAL(2, s.schedule(o, f));
  UNSIGNED_LONGS_EQUAL(0x8100, f[0].error_code);
  UNSIGNED_LONGS_EQUAL(0, f[0].fault_id);
  UNSIGNED_LONGS_EQUAL(1, f[0].times_raised);
  UNSIGNED_LONGS_EQUAL(0x91, f[0].error_register);  // what is active: comm (depth_stale) + envelope
  UNSIGNED_LONGS_EQUAL(0x5000, f[1].error_code);
  UNSIGNED_LONGS_EQUAL(10, f[1].fault_id);
  UNSIGNED_LONGS_EQUAL(bit(FaultId::max_depth), s.pending());
  // Next cycle all three cleared: max_depth's EMCY still goes out (register of itself), then the reset.
  o.faults = o.faults_raised = 0;
  o.faults_cleared = bit(FaultId::depth_stale) | bit(FaultId::servo_jammed) | bit(FaultId::max_depth);
  UNSIGNED_LONGS_EQUAL(2, s.schedule(o, f));
  UNSIGNED_LONGS_EQUAL(0xFF01, f[0].error_code);
  UNSIGNED_LONGS_EQUAL(27, f[0].fault_id);
  UNSIGNED_LONGS_EQUAL(0x81, f[0].error_register);
  UNSIGNED_LONGS_EQUAL(0, f[1].error_code);
  UNSIGNED_LONGS_EQUAL(0, f[1].error_register);
  UNSIGNED_LONGS_EQUAL(0xFF, f[1].fault_id);
  UNSIGNED_LONGS_EQUAL(1, s.deferred_cycles());
  UNSIGNED_LONGS_EQUAL(3, s.sent());
  UNSIGNED_LONGS_EQUAL(1, s.resets());
  // Quiet afterwards: no second reset.
  o.faults_cleared = 0;
  UNSIGNED_LONGS_EQUAL(0, s.schedule(o, f));
}

TEST(EmcyScheduler, CountsGrowPerRaiseAndTheByteSaturates) {
  app::EmcyScheduler s;
  app::EmcyScheduler::Frames f{};
  autopilot::Outputs up;
  up.faults = up.faults_raised = bit(FaultId::overruns);
  autopilot::Outputs down;
  down.faults_cleared = bit(FaultId::overruns);
  std::size_t n = 0;
  unsigned first = 0;
  unsigned last = 0;
  for (int k = 0; k < 300; ++k) {
    n = s.schedule(up, f);
    if (k == 0) first = f[0].times_raised;
    last = f[0].times_raised;
    (void)s.schedule(down, f);
  }
  UNSIGNED_LONGS_EQUAL(1, n);
  UNSIGNED_LONGS_EQUAL(1, first);
  UNSIGNED_LONGS_EQUAL(300, s.times_raised(FaultId::overruns));
  UNSIGNED_LONGS_EQUAL(255, last);  // the vendor byte saturates; the counter does not
  UNSIGNED_LONGS_EQUAL(300, s.resets());  // each clear of the only fault: one reset
}

TEST(EmcyScheduler, AFaultRaisedAgainWhileWaitingIsSentOnceWithTheNewerCount) {
  app::EmcyScheduler s;
  app::EmcyScheduler::Frames f{};
  autopilot::Outputs o;
  o.faults = o.faults_raised = bit(FaultId::depth_stale) | bit(FaultId::attitude_stale) | bit(FaultId::bus_off);
  UNSIGNED_LONGS_EQUAL(2, s.schedule(o, f));  // bus_off (24) waits
  // bus_off cleared and raised again before its turn came.
  autopilot::Outputs again;
  again.faults = bit(FaultId::depth_stale) | bit(FaultId::attitude_stale) | bit(FaultId::bus_off);
  again.faults_raised = bit(FaultId::bus_off);
  UNSIGNED_LONGS_EQUAL(1, s.schedule(again, f));
  UNSIGNED_LONGS_EQUAL(24, f[0].fault_id);
  UNSIGNED_LONGS_EQUAL(2, f[0].times_raised);
  UNSIGNED_LONGS_EQUAL(1, s.coalesced());
}

TEST_GROUP(EventLines){};

TEST(EventLines, RaisedThenTransitionThenClearedThenRejected) {
  app::CycleRecord r;
  r.time_s = 12.3449;
  r.previous_mode = static_cast<std::uint8_t>(autopilot::Mode::depth);
  r.mode = static_cast<std::uint8_t>(autopilot::Mode::abort);
  r.cause = static_cast<std::uint8_t>(autopilot::TransitionCause::fault);
  r.cause_fault = static_cast<std::uint8_t>(FaultId::depth_stale);
  r.faults_raised = bit(FaultId::depth_stale) | bit(FaultId::servo_slow);
  r.faults_cleared = bit(FaultId::setpoint_clipped);
  r.times_raised[static_cast<std::size_t>(FaultId::depth_stale)] = 1;
  r.times_raised[static_cast<std::size_t>(FaultId::servo_slow)] = 3;
  r.times_raised[static_cast<std::size_t>(FaultId::setpoint_clipped)] = 2;
  r.rejected = static_cast<std::uint8_t>(autopilot::RejectReason::abort_latched);
  r.rejected_request = static_cast<std::uint8_t>(autopilot::ModeRequest::depth);
  STRCMP_EQUAL(
      "divepilot: t=12.34 s fault raised: depth_stale (count 1)\n"
      "divepilot: t=12.34 s fault raised: servo_slow (count 3)\n"
      "divepilot: t=12.34 s mode DEPTH -> ABORT (fault depth_stale)\n"
      "divepilot: t=12.34 s fault cleared: setpoint_clipped (count 2)\n"
      "divepilot: t=12.34 s request depth rejected: abort_latched (mode ABORT)\n",
      lines_of(r).c_str());
}

TEST(EventLines, NothingOnAQuietCycleAndTheCauseNameOtherwise) {
  app::CycleRecord r;
  r.mode = r.previous_mode = static_cast<std::uint8_t>(autopilot::Mode::depth);
  STRCMP_EQUAL("", lines_of(r).c_str());
  r.time_s = 600.0;
  r.previous_mode = static_cast<std::uint8_t>(autopilot::Mode::depth);
  r.mode = static_cast<std::uint8_t>(autopilot::Mode::surface);
  r.cause = static_cast<std::uint8_t>(autopilot::TransitionCause::mission_end);
  STRCMP_EQUAL("divepilot: t=600.00 s mode DEPTH -> SURFACE (mission_end)\n", lines_of(r).c_str());
}
