// Safety on the app side, on the memory bus: the nodes' heartbeats and EMCYs, the drivers'
// rejected-frame counts and the overruns reach Inputs; AUTOPILOT_HEALTH goes out every cycle;
// one EMCY per raised fault (at most two per cycle) and an error reset when all cleared; the log
// record carries the safety outputs; mode requests are scripted as a mission computer sends them.
#include <bit>
#include <chrono>
#include <cstdio>
#include <string>

#include "app/csv_log.hpp"
#include "app/event_log.hpp"
#include "divepilot/hal/can/message_set.hpp"
#include "flight_rig.hpp"
#include "cycle/fault_id.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using app::CycleRecord;
using safety::FaultId;
using test::FlightRig;

namespace {

autopilot::AutopilotConfig idle_start_config() {
  autopilot::AutopilotConfig c = test::flying_config();
  c.start.mode = autopilot::Mode::idle;
  return c;
}

std::string event_lines_of(const CycleRecord& r) {
  char buffer[2048] = {};
  std::FILE* f = fmemopen(buffer, sizeof buffer, "w");
  app::write_event_lines(f, r);
  std::fclose(f);
  return buffer;
}

}  // namespace

TEST_GROUP(FlightSafetyInputs) {
  hal::memory::LockstepClock clock;
  std::unique_ptr<FlightRig> rig;
  void setup() override {
    rig = std::make_unique<FlightRig>(clock);
    CHECK(rig->ok);
  }
};

// The scripted nodes send their heartbeats with SYNC 1 (t = 0) and SYNC 51 (t = 1 s).
TEST(FlightSafetyInputs, HeartbeatsReachEveryNodeSlotWithTheirStampAndState) {
  for (int k = 0; k < 3; ++k) (void)rig->step();
  const autopilot::Inputs& in = rig->cycle->last_inputs();
  for (std::size_t i = 0; i < autopilot::kNodeSlots; ++i) {
    DOUBLES_EQUAL_TEXT(0.0, in.nodes[i].heartbeat_stamp_s, 1e-12, std::to_string(i).c_str());
    UNSIGNED_LONGS_EQUAL(5, in.nodes[i].nmt_state);
    DOUBLES_EQUAL(-1.0, in.nodes[i].emcy_stamp_s, 0.0);  // no EMCY yet
  }
  rig->devices.answering = test::ScriptedDevices::kAllDevices & ~0x04U;  // the stern servo node falls silent: no PDO, no heartbeat
  for (int k = 3; k < 52; ++k) (void)rig->step();
  const autopilot::Inputs& later = rig->cycle->last_inputs();
  DOUBLES_EQUAL(1.0, later.nodes[static_cast<std::size_t>(autopilot::NodeSlot::pressure)].heartbeat_stamp_s, 1e-12);
  DOUBLES_EQUAL(1.0, later.nodes[static_cast<std::size_t>(autopilot::NodeSlot::mission)].heartbeat_stamp_s, 1e-12);
  DOUBLES_EQUAL(0.0, later.nodes[static_cast<std::size_t>(autopilot::NodeSlot::servo)].heartbeat_stamp_s, 1e-12);
}

TEST(FlightSafetyInputs, PreOperationalStateAndEmergencyCodeReachTheirSlot) {
  rig->devices.node_heartbeats = false;
  rig->devices.heartbeat_state = hal::drivers::NmtState::kPreOperational;
  rig->devices.extra_heartbeats = 1U << static_cast<unsigned>(autopilot::NodeSlot::thruster);
  rig->devices.emcy_pending = true;
  rig->devices.emcy_slot = static_cast<std::size_t>(autopilot::NodeSlot::echo_ahead);
  rig->devices.emcy_code = 0x5000;
  (void)rig->step();
  (void)rig->step();
  const autopilot::Inputs& in = rig->cycle->last_inputs();
  const autopilot::NodeInput& thruster = in.nodes[static_cast<std::size_t>(autopilot::NodeSlot::thruster)];
  UNSIGNED_LONGS_EQUAL(127, thruster.nmt_state);
  DOUBLES_EQUAL(0.0, thruster.heartbeat_stamp_s, 1e-12);
  const autopilot::NodeInput& ahead = in.nodes[static_cast<std::size_t>(autopilot::NodeSlot::echo_ahead)];
  UNSIGNED_LONGS_EQUAL(0x5000, ahead.emcy_code);
  DOUBLES_EQUAL(0.0, ahead.emcy_stamp_s, 1e-12);
  DOUBLES_EQUAL(-1.0, in.nodes[static_cast<std::size_t>(autopilot::NodeSlot::pressure)].heartbeat_stamp_s, 0.0);
  // Neither counts as an answer: every device still answered with its own frame.
  UNSIGNED_LONGS_EQUAL(0, in.bus.missing_frames);
}

// Each driver's rejected frames, cumulative: one device-invalid pressure frame, two attitude
// frames, one bad-CRC set point.
TEST(FlightSafetyInputs, RejectedFramesAreCountedPerDriver) {
  (void)rig->step();
  rig->devices.pressure.device_status = hal::can::kStatusInvalid;
  rig->devices.attitude.device_status = hal::can::kStatusInvalid;
  (void)rig->step();
  rig->devices.pressure.device_status = 0;
  (void)rig->step();
  rig->devices.attitude.device_status = 0;
  hal::CanFrame f{};
  CHECK(rig->devices.setpoint_tx.encode(rig->devices.setpoint, f).ok());
  f.data[6] ^= 0x5A;  // corrupt the CRC byte
  (void)rig->device_port.send(f);
  (void)rig->step();
  const autopilot::FrameErrorCounts& e = rig->cycle->last_inputs().frame_errors;
  UNSIGNED_LONGS_EQUAL(1, e.pressure);
  UNSIGNED_LONGS_EQUAL(2, e.attitude);
  UNSIGNED_LONGS_EQUAL(0, e.servo);
  UNSIGNED_LONGS_EQUAL(0, e.thruster);
  UNSIGNED_LONGS_EQUAL(1, e.mission);
}

TEST(FlightSafetyInputs, RecordCarriesTheSafetyOutputs) {
  CycleRecord r{};
  for (int k = 0; k < 3; ++k) r = rig->step();
  const autopilot::Outputs& o = rig->cycle->last_outputs();
  CHECK(r.degraded == o.degraded);
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(o.previous_mode), r.previous_mode);
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(o.cause), r.cause);
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(o.rejected), r.rejected);
  UNSIGNED_LONGS_EQUAL(o.mission_leg, r.mission_leg);
  UNSIGNED_LONGS_EQUAL(o.faults_raised, r.faults_raised);
  UNSIGNED_LONGS_EQUAL(o.faults_cleared, r.faults_cleared);
  DOUBLES_EQUAL(100.0, r.max_depth_limit_m, 0.0);  // the default envelope of AutopilotConfig
  DOUBLES_EQUAL(o.depth_rate_m_s, r.depth_rate_m_s, 0.0);
}

TEST_GROUP(FlightEmergencies) {
  hal::memory::LockstepClock clock;
  std::unique_ptr<FlightRig> rig;
  void setup() override {
    rig = std::make_unique<FlightRig>(clock);
    CHECK(rig->ok);
  }
};

// The gyro falls silent for 20 cycles (0.4 s, four times its 0.1 s staleness limit), then
// answers again for 60 (1.2 s, more than the 25-cycle clear hysteresis): attitude_stale is raised
// once (one EMCY: code 0x8100, id 5, count 1, register generic + communication) and, once nothing
// is active any more, the error reset follows (code 0, id 0xFF).
TEST(FlightEmergencies, OneEmcyPerRaisedFaultAndAnErrorResetWhenAllCleared) {
  for (int k = 0; k < 5; ++k) (void)rig->step();
  CHECK_EQUAL(0U, rig->cycle->last_outputs().faults);
  UNSIGNED_LONGS_EQUAL(0, rig->devices.emcy_frames);
  rig->devices.answering = test::ScriptedDevices::kAllDevices & ~0x02U;
  for (int k = 0; k < 20; ++k) (void)rig->step();
  CHECK(rig->devices.emcy_frames >= 1);
  const hal::AutopilotEmergency& first = rig->devices.emcy_log[0];
  UNSIGNED_LONGS_EQUAL(0x8100, first.error_code);
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(FaultId::attitude_stale), first.fault_id);
  UNSIGNED_LONGS_EQUAL(1, first.times_raised);
  UNSIGNED_LONGS_EQUAL(0x11, first.error_register);
  UNSIGNED_LONGS_EQUAL(1, rig->cycle->emergencies().times_raised(FaultId::attitude_stale));
  rig->devices.answering = test::ScriptedDevices::kAllDevices;
  for (int k = 0; k < 60; ++k) (void)rig->step();
  CHECK_EQUAL(0U, rig->cycle->last_outputs().faults);
  UNSIGNED_LONGS_EQUAL(1, rig->devices.emcy_resets);
  const hal::AutopilotEmergency& last = rig->devices.emcy_log[rig->devices.emcy_frames - 1];
  UNSIGNED_LONGS_EQUAL(0, last.error_code);
  UNSIGNED_LONGS_EQUAL(0, last.error_register);
  UNSIGNED_LONGS_EQUAL(0xFF, last.fault_id);
  // Every EMCY was a fault's or the one reset, and the health frame says all clear.
  UNSIGNED_LONGS_EQUAL(rig->cycle->emergencies().sent() + 1, rig->devices.emcy_frames);
  CHECK_EQUAL(0U, rig->devices.health.latest().faults);
}

// Every device silent at once raises at least four stale faults in the same cycle (depth,
// attitude, servo, thruster): never more than two EMCYs go out per cycle, lowest id first, and
// within a few cycles every raised fault has had its EMCY.
TEST(FlightEmergencies, ABurstOfFaultsIsSentAtMostTwoPerCycleAndNoneIsLost) {
  for (int k = 0; k < 5; ++k) (void)rig->step();
  rig->devices.answering = 0;
  std::uint32_t max_per_cycle = 0;
  for (int k = 0; k < 30; ++k) {
    const std::uint32_t before = rig->devices.emcy_frames;
    (void)rig->step();
    const std::uint32_t n = rig->devices.emcy_frames - before;
    if (n > max_per_cycle) max_per_cycle = n;
  }
  UNSIGNED_LONGS_EQUAL(2, max_per_cycle);
  CHECK(rig->devices.emcy_frames >= 4);
  CHECK_EQUAL(0U, rig->cycle->emergencies().pending());
  std::uint32_t raised = 0;
  for (std::uint16_t c : rig->cycle->emergencies().counts()) raised += c;
  UNSIGNED_LONGS_EQUAL(raised, rig->devices.emcy_frames);  // no reset: the faults stay active
  CHECK(rig->cycle->emergencies().deferred_cycles() >= 1);
  // Lowest id first: depth_stale (0) is the first EMCY of the burst.
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(FaultId::depth_stale), rig->devices.emcy_log[0].fault_id);
  for (std::uint32_t i = 1; i < rig->devices.emcy_frames && i < 4; ++i) {
    CHECK(rig->devices.emcy_log[i - 1].fault_id < rig->devices.emcy_log[i].fault_id);
  }
}

TEST_GROUP(FlightModeRequests){};

// Through the mode manager: BOOT -> IDLE, arm -> ARMED, depth -> DEPTH.
TEST(FlightModeRequests, ArmThenDepthFliesDepth) {
  hal::memory::LockstepClock clock;
  FlightRig rig{clock, test::lockstep_timing(), idle_start_config()};
  CHECK(rig.ok);
  CHECK(rig.leave_boot() == autopilot::Mode::idle);
  (void)rig.request(hal::ModeRequestCode::kArm);
  CHECK(rig.mode() == autopilot::Mode::armed);
  const CycleRecord r = rig.request(hal::ModeRequestCode::kDepth);
  CHECK(rig.mode() == autopilot::Mode::depth);
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(autopilot::Mode::armed), r.previous_mode);
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(autopilot::TransitionCause::request), r.cause);
  // The health frame holds the last change: ARMED -> DEPTH on request.
  (void)rig.step();
  const hal::AutopilotHealth& h = rig.devices.health.latest();
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(autopilot::TransitionCause::request), h.cause);
  CHECK(h.previous_mode == hal::AutopilotMode::kArmed);
  UNSIGNED_LONGS_EQUAL(hal::can::kNoCauseFault, h.cause_fault);
  char expected[96];
  std::snprintf(expected, sizeof expected, "divepilot: t=%.2f s mode ARMED -> DEPTH (request)\n", r.time_s);
  STRCMP_EQUAL(expected, event_lines_of(r).c_str());
}

TEST(FlightModeRequests, FlyModeReachesDepthFromAnyStartMode) {
  hal::memory::LockstepClock clock;
  FlightRig rig{clock, test::lockstep_timing(), idle_start_config()};
  CHECK(rig.fly_mode(hal::ModeRequestCode::kDepth, autopilot::Mode::depth));
  hal::memory::LockstepClock clock2;
  FlightRig flying{clock2};  // starts in DEPTH
  CHECK(flying.fly_mode(hal::ModeRequestCode::kDepth, autopilot::Mode::depth));
}

// A depth request from IDLE is refused with not_armed, the vehicle stays disarmed, and the
// refusal is in the record, in AUTOPILOT_HEALTH (held) and in the event lines.
TEST(FlightModeRequests, DepthFromIdleIsRejectedNotArmedAndReported) {
  hal::memory::LockstepClock clock;
  FlightRig rig{clock, test::lockstep_timing(), idle_start_config()};
  CHECK(rig.ok);
  CHECK(rig.leave_boot() == autopilot::Mode::idle);
  const CycleRecord r = rig.request(hal::ModeRequestCode::kDepth);
  CHECK(rig.mode() == autopilot::Mode::idle);
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(autopilot::RejectReason::not_armed), r.rejected);
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(autopilot::ModeRequest::depth), r.rejected_request);
  for (int k = 0; k < 5; ++k) (void)rig.step();  // held on the bus
  const hal::AutopilotHealth& h = rig.devices.health.latest();
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(autopilot::RejectReason::not_armed), h.rejected);
  CHECK(h.rejected_request == hal::ModeRequestCode::kDepth);
  const std::string lines = event_lines_of(r);
  CHECK_TEXT(lines.find("request depth rejected: not_armed (mode IDLE)") != std::string::npos, lines.c_str());
  // Once armed, the same request is taken, and the held rejection is cleared.
  (void)rig.request(hal::ModeRequestCode::kArm);
  (void)rig.request(hal::ModeRequestCode::kDepth);
  (void)rig.step();
  CHECK(rig.mode() == autopilot::Mode::depth);
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(autopilot::RejectReason::none), rig.devices.health.latest().rejected);
}

// In DEPTH an arm request is an illegal transition; the vehicle keeps
// flying DEPTH.
TEST(FlightModeRequests, ArmWhileFlyingIsAnIllegalTransition) {
  hal::memory::LockstepClock clock;
  FlightRig rig{clock};
  CHECK(rig.fly_mode(hal::ModeRequestCode::kDepth, autopilot::Mode::depth));
  const CycleRecord r = rig.request(hal::ModeRequestCode::kArm);
  CHECK(rig.mode() == autopilot::Mode::depth);
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(autopilot::RejectReason::illegal_transition), r.rejected);
}
