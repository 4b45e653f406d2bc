// FlightCycle on the memory bus: every reading reaches Inputs, every output reaches its frame
// (decoded by the device-side receivers), deadlines, overruns, heartbeat, log ring, shutdown.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <string>

#include "app/fault_summary.hpp"
#include "app/flight_loop.hpp"
#include "cycle/fault_id.hpp"
#include "divepilot/hal/can/error_frame.hpp"
#include "flight_rig.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace std::chrono_literals;
using app::CycleRecord;
using hal::Nanoseconds;
using test::FlightRig;

namespace {

// A clock the test makes late: sleep_until wakes `wake_delay` after the deadline, and the test can
// push time forward in the middle of a cycle (a slow step).
class LateClock final : public hal::Clock {
 public:
  [[nodiscard]] Nanoseconds now() const noexcept override { return t_; }
  void sleep_until(Nanoseconds deadline) noexcept override {
    if (deadline > t_) t_ = deadline;
    t_ += wake_delay;
  }
  void advance(Nanoseconds d) noexcept { t_ += d; }
  Nanoseconds wake_delay{0};

 private:
  Nanoseconds t_{0};
};

}  // namespace

TEST_GROUP(FlightCycleMapping) {
  hal::memory::LockstepClock clock;
  std::unique_ptr<FlightRig> rig;
  void setup() override {
    rig = std::make_unique<FlightRig>(clock);
    CHECK(rig->ok);
  }
};

TEST(FlightCycleMapping, EveryDriverReadingReachesInputsWithItsStamp) {
  rig->devices.send_setpoint = true;
  rig->devices.send_mode = true;
  rig->devices.mode.mode = hal::ModeRequestCode::kPitch;
  rig->devices.mode.pitch_rad = 0.125;
  for (int k = 0; k < 3; ++k) (void)rig->step();
  const autopilot::Inputs& in = rig->cycle->last_inputs();
  const test::ScriptedDevices& d = rig->devices;
  DOUBLES_EQUAL(0.04, in.time_s, 1e-12);
  UNSIGNED_LONGS_EQUAL(2, in.cycle);
  DOUBLES_EQUAL(d.pressure.pressure_pa, in.pressure.pressure_pa, 0.5);  // 1 Pa resolution
  DOUBLES_EQUAL(d.pressure.temperature_degc, in.pressure.temperature_degc, 0.005);
  DOUBLES_EQUAL(d.attitude.pitch_rad, in.attitude.pitch_rad, 5e-5);
  DOUBLES_EQUAL(d.attitude.pitch_rate_rad_s, in.attitude.pitch_rate_rad_s, 5e-5);
  DOUBLES_EQUAL(d.servo.angle_rad, in.servo.angle_rad, 5e-5);
  DOUBLES_EQUAL(d.thruster.speed_rpm, in.thruster.speed_rpm, 0.5);
  DOUBLES_EQUAL(d.echo_down.range_m, in.echo_down.range_m, 0.005);
  DOUBLES_EQUAL(d.echo_down.quality_percent, in.echo_down.quality_percent, 0.5);
  DOUBLES_EQUAL(d.echo_ahead.range_m, in.echo_ahead.range_m, 0.005);
  DOUBLES_EQUAL(d.echo_ahead.quality_percent, in.echo_ahead.quality_percent, 0.5);
  DOUBLES_EQUAL(d.setpoint.depth_m, in.setpoint.depth_m, 0.005);
  DOUBLES_EQUAL(d.setpoint.altitude_m, in.setpoint.altitude_m, 0.005);
  DOUBLES_EQUAL(d.setpoint.speed_m_s, in.setpoint.speed_m_s, 0.01);
  CHECK(in.mode_request.request == autopilot::ModeRequest::pitch);
  DOUBLES_EQUAL(0.125, in.mode_request.pitch_rad, 5e-5);
  // Stamps: the receive time of this cycle's frames, in seconds since the first slot.
  int i = 0;
  for (double s : {in.pressure.stamp_s, in.attitude.stamp_s, in.servo.stamp_s, in.thruster.stamp_s,
                   in.echo_down.stamp_s, in.echo_ahead.stamp_s, in.setpoint.stamp_s, in.mode_request.stamp_s}) {
    DOUBLES_EQUAL_TEXT(0.04, s, 1e-12, std::to_string(i++).c_str());
  }
  CHECK_FALSE(in.bus.bus_off);
  CHECK_FALSE(in.bus.error_passive);
  UNSIGNED_LONGS_EQUAL(0, in.bus.missing_frames);
  // The mode request took effect in the core: the status says PITCH.
  CHECK(rig->cycle->last_outputs().mode == autopilot::Mode::pitch);
}

TEST(FlightCycleMapping, NeverReceivedDevicesHaveStampMinusOne) {
  rig->devices.answering = 0x01;  // pressure only
  const CycleRecord r = rig->step();
  const autopilot::Inputs& in = rig->cycle->last_inputs();
  DOUBLES_EQUAL(0.0, in.pressure.stamp_s, 1e-12);
  for (double s : {in.attitude.stamp_s, in.servo.stamp_s, in.thruster.stamp_s, in.echo_down.stamp_s,
                   in.echo_ahead.stamp_s, in.speed_log.stamp_s, in.setpoint.stamp_s, in.mode_request.stamp_s}) {
    DOUBLES_EQUAL(-1.0, s, 0.0);
  }
  // Every device but the pressure sensor; not the speed log, which this vehicle has not fitted.
  UNSIGNED_LONGS_EQUAL(0x3E, in.bus.missing_frames);
  UNSIGNED_LONGS_EQUAL(0x3E, r.missing_mask);
  UNSIGNED_LONGS_EQUAL(5, r.missed_frames);
  // The core sees the gyro as stale: within the staleness limit (0.1 s = 5 cycles) plus its
  // latch, well inside 10 cycles.
  bool stale = false;
  for (int k = 0; k < 10 && !stale; ++k) stale = (rig->step().faults & safety::bit(safety::FaultId::attitude_stale)) != 0U;
  CHECK(stale);
}

TEST(FlightCycleMapping, OutputsReachTheirFramesAsTheDevicesDecodeThem) {
  CycleRecord r{};
  for (int k = 0; k < 20; ++k) r = rig->step();
  const test::ScriptedDevices& d = rig->devices;
  CHECK(std::fabs(r.plane_cmd_rad) > 1e-3);  // 8 m below the set point: the law is working
  DOUBLES_EQUAL(r.plane_cmd_rad, d.servo_commands.latest().angle_rad, 5e-5);
  DOUBLES_EQUAL(500.0, r.rpm_cmd, 0.0);
  DOUBLES_EQUAL(r.rpm_cmd, d.thruster_commands.latest().speed_rpm, 0.5);
  const hal::AutopilotStatus& s = d.status.latest();
  CHECK(s.mode == hal::AutopilotMode::kDepth);
  UNSIGNED_LONGS_EQUAL(app::fault_summary(r.faults), s.faults);  // the 12-group summary
  UNSIGNED_LONGS_EQUAL(r.faults, d.health.latest().faults);     // every fault
  CHECK(d.health.latest().degraded == r.degraded);
  UNSIGNED_LONGS_EQUAL(19, s.cycle_counter);
  DOUBLES_EQUAL(r.depth_m, s.depth_m, 0.005);
  DOUBLES_EQUAL(12.0, s.depth_m, 0.01);
  DOUBLES_EQUAL(r.pitch_rad, s.pitch_rad, 5e-5);
  // One of each per cycle, every one accepted (counter and CRC) by the device side.
  UNSIGNED_LONGS_EQUAL(20, d.servo_frames);
  UNSIGNED_LONGS_EQUAL(20, d.servo_commands.statistics().valid);
  UNSIGNED_LONGS_EQUAL(20, d.thruster_commands.statistics().valid);
  UNSIGNED_LONGS_EQUAL(20, d.status.statistics().valid);
  UNSIGNED_LONGS_EQUAL(20, d.health.statistics().valid);
  UNSIGNED_LONGS_EQUAL(20, d.health_after_status);  // AUTOPILOT_HEALTH right after AUTOPILOT_STATUS
  UNSIGNED_LONGS_EQUAL(0, d.servo_commands.statistics().rejected() + d.thruster_commands.statistics().rejected() +
                              d.status.statistics().rejected() + d.health.statistics().rejected());
  UNSIGNED_LONGS_EQUAL(20, d.syncs);
  UNSIGNED_LONGS_EQUAL(0, rig->cycle->statistics().send_failures + rig->cycle->statistics().encode_failures);
}

TEST(FlightCycleMapping, MissingFrameSetsItsBitAndTheLastValueHolds) {
  (void)rig->step();  // everyone answers at t = 0
  rig->devices.answering = test::ScriptedDevices::kAllDevices & ~0x02U;  // the gyro falls silent
  rig->devices.attitude.pitch_rad = 0.3;   // never seen
  const CycleRecord& r = rig->step();
  const autopilot::Inputs& in = rig->cycle->last_inputs();
  UNSIGNED_LONGS_EQUAL(0x02, r.missing_mask);
  UNSIGNED_LONGS_EQUAL(1, r.missed_frames);
  DOUBLES_EQUAL(-0.05, in.attitude.pitch_rad, 5e-5);  // held
  DOUBLES_EQUAL(0.0, in.attitude.stamp_s, 1e-12);     // and its age shows
  DOUBLES_EQUAL(0.02, in.pressure.stamp_s, 1e-12);
  UNSIGNED_LONGS_EQUAL(1, rig->cycle->statistics().missed_frames);
  UNSIGNED_LONGS_EQUAL(1, rig->cycle->statistics().incomplete_cycles);
}

TEST(FlightCycleMapping, ALateAnswerIsDecodedButDoesNotAnswerTheNextSync) {
  rig->devices.answering = test::ScriptedDevices::kAllDevices & ~0x02U;
  (void)rig->step();
  // The gyro's answer to SYNC 0 comes after the deadline, between the cycles.
  test::ScriptedDevices::put(rig->device_port, rig->devices.attitude_tx, rig->devices.attitude);
  const CycleRecord& r = rig->step();
  UNSIGNED_LONGS_EQUAL(0x02, r.missing_mask);
  DOUBLES_EQUAL(0.0, rig->cycle->last_inputs().attitude.stamp_s, 1e-12);  // but the value is in
  DOUBLES_EQUAL(-0.05, rig->cycle->last_inputs().attitude.pitch_rad, 5e-5);
}

TEST(FlightCycleMapping, LinkDownIsBusOffForTheCoreAndSendsAreCounted) {
  (void)rig->step();
  rig->bus.set_link_up(false);
  const std::uint64_t emcy_before = rig->cycle->statistics().emergencies;
  CycleRecord r = rig->step();
  CHECK(rig->cycle->last_inputs().bus.bus_off);
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(hal::BusState::kLinkDown), r.bus_state);
  // SYNC, plane, thruster, status, health and any EMCY of this cycle: all refused.
  const std::uint64_t emcy = rig->cycle->statistics().emergencies - emcy_before;
  UNSIGNED_LONGS_EQUAL(5 + emcy, rig->cycle->statistics().send_failures);
  for (int k = 0; k < 10 && (r.faults & safety::bit(safety::FaultId::bus_off)) == 0U; ++k) r = rig->step();
  CHECK((r.faults & safety::bit(safety::FaultId::bus_off)) != 0U);
}

TEST(FlightCycleMapping, ErrorPassiveAndBusOffReachTheCore) {
  namespace ef = hal::can::error_frame;
  std::array<std::uint8_t, 8> d{};
  d[1] = ef::kCtrlTxPassive;
  rig->ap_port.inject_error_frame(ef::kController, d);
  CycleRecord r = rig->step();
  CHECK(rig->cycle->last_inputs().bus.error_passive);
  CHECK_FALSE(rig->cycle->last_inputs().bus.bus_off);
  for (int k = 0; k < 10 && (r.faults & safety::bit(safety::FaultId::bus_error_passive)) == 0U; ++k) r = rig->step();
  CHECK((r.faults & safety::bit(safety::FaultId::bus_error_passive)) != 0U);
  d[1] = 0;
  rig->ap_port.inject_error_frame(ef::kBusOff, d);
  r = rig->step();
  CHECK(rig->cycle->last_inputs().bus.bus_off);
  for (int k = 0; k < 10 && (r.faults & safety::bit(safety::FaultId::bus_off)) == 0U; ++k) r = rig->step();
  CHECK((r.faults & safety::bit(safety::FaultId::bus_off)) != 0U);
  UNSIGNED_LONGS_EQUAL(static_cast<unsigned>(hal::BusState::kBusOff), r.bus_state);
}

TEST(FlightCycleMapping, HeartbeatAtOneHertz) {
  UNSIGNED_LONGS_EQUAL(50, rig->cycle->heartbeat_interval());
  for (int k = 0; k < 101; ++k) (void)rig->step();
  UNSIGNED_LONGS_EQUAL(3, rig->devices.heartbeats);  // cycles 0, 50, 100
  UNSIGNED_LONGS_EQUAL(5, rig->devices.last_heartbeat_state);  // operational
  UNSIGNED_LONGS_EQUAL(101, rig->devices.health_frames);
  UNSIGNED_LONGS_EQUAL(0, rig->devices.other_frames);
}

TEST(FlightCycleMapping, ShutdownSendsNeutralPlaneZeroThrustAndIdleStatus) {
  for (int k = 0; k < 5; ++k) (void)rig->step();
  CHECK(std::fabs(rig->devices.servo_commands.latest().angle_rad) > 1e-3);
  DOUBLES_EQUAL(500.0, rig->devices.thruster_commands.latest().speed_rpm, 0.5);
  rig->cycle->send_stop();
  rig->devices.service(rig->device_port);
  const test::ScriptedDevices& d = rig->devices;
  DOUBLES_EQUAL(0.0, d.servo_commands.latest().angle_rad, 0.0);
  DOUBLES_EQUAL(0.0, d.thruster_commands.latest().speed_rpm, 0.0);
  CHECK(d.status.latest().mode == hal::AutopilotMode::kIdle);
  UNSIGNED_LONGS_EQUAL(6, d.servo_commands.statistics().valid);  // counter and CRC still right
  UNSIGNED_LONGS_EQUAL(6, d.thruster_commands.statistics().valid);
  UNSIGNED_LONGS_EQUAL(6, d.status.statistics().valid);
  UNSIGNED_LONGS_EQUAL(4, d.last_heartbeat_state);  // NMT stopped
  UNSIGNED_LONGS_EQUAL(5, rig->cycle->statistics().cycles);  // not a cycle
}

TEST(FlightCycleMapping, OneRecordPerCycleAndDropsCountedWhenTheRingIsFull) {
  const std::size_t n = app::kLogRingCapacity + 4;
  for (std::size_t k = 0; k < n; ++k) (void)rig->step();
  UNSIGNED_LONGS_EQUAL(4, rig->cycle->statistics().log_drops);
  UNSIGNED_LONGS_EQUAL(app::kLogRingCapacity, rig->ring->size());
  CycleRecord first{};
  CHECK(rig->ring->pop(first));
  UNSIGNED_LONGS_EQUAL(0, first.cycle);
  DOUBLES_EQUAL(0.0, first.time_s, 0.0);
  UNSIGNED_LONGS_EQUAL(3, rig->cycle->last_record().log_drops);  // drops before the last record
}

TEST(FlightCycleMapping, RunFlightStopsAtTheCycleLimitAndStopsTheVehicle) {
  const app::StopReason why = app::run_flight(*rig->cycle, {7, 0.0, nullptr});
  CHECK(why == app::StopReason::kCycleLimit);
  UNSIGNED_LONGS_EQUAL(7, rig->cycle->statistics().cycles);
  rig->devices.service(rig->device_port);
  CHECK(rig->devices.status.latest().mode == hal::AutopilotMode::kIdle);
}

TEST(FlightCycleMapping, RunFlightStopsAtTheDurationInFlightTime) {
  const app::StopReason why = app::run_flight(*rig->cycle, {0, 0.1, nullptr});
  CHECK(why == app::StopReason::kDuration);
  UNSIGNED_LONGS_EQUAL(5, rig->cycle->statistics().cycles);  // slots 0, 20, 40, 60, 80 ms
}

namespace {
bool always() noexcept { return true; }
}  // namespace

TEST(FlightCycleMapping, RunFlightHonoursAStopRequestBeforeTheFirstCycle) {
  CHECK(app::run_flight(*rig->cycle, {0, 0.0, &always}) == app::StopReason::kRequested);
  UNSIGNED_LONGS_EQUAL(0, rig->cycle->statistics().cycles);
}

TEST_GROUP(FlightCycleOverrun){};

TEST(FlightCycleOverrun, LateStartsLateFinishesAndSkippedSlotsAreCounted) {
  LateClock clock;
  app::FlightTiming timing;  // real-time rules: 20 ms period, 10 ms window, 2 ms tolerance
  FlightRig rig{clock, timing};
  CHECK(rig.ok);
  rig.cycle->start_at(Nanoseconds{0});
  bool overrun[5]{};

  overrun[0] = rig.step().overrun;  // on time
  clock.wake_delay = 5ms;           // cycle 1 wakes 5 ms late
  overrun[1] = rig.step().overrun;
  DOUBLES_EQUAL(5000.0, rig.cycle->last_record().late_us, 1e-6);
  clock.wake_delay = 0ms;
  rig.cycle->begin();  // cycle 2: the step takes 25 ms, past its slot end at 60 ms
  rig.devices.service(rig.device_port);
  clock.advance(25ms);
  overrun[2] = rig.cycle->finish().overrun;
  rig.devices.service(rig.device_port);
  overrun[3] = rig.step().overrun;  // cycle 3 (slot 60 ms) can only start at 65 ms
  clock.advance(60ms);              // now 125 ms: slots 80 and 100 ms are lost
  const CycleRecord& r4 = rig.step();
  overrun[4] = r4.overrun;
  DOUBLES_EQUAL(0.12, r4.time_s, 1e-12);  // re-aligned to the current slot, 5 ms late
  DOUBLES_EQUAL(5000.0, r4.late_us, 1e-6);
  // The core sees the overruns of the cycles before this one (1, 2 and 3), not this cycle's own.
  UNSIGNED_LONGS_EQUAL(3, rig.cycle->last_inputs().bus.overruns);

  const app::FlightStatistics& s = rig.cycle->statistics();
  UNSIGNED_LONGS_EQUAL(5, s.cycles);
  UNSIGNED_LONGS_EQUAL(3, s.late_starts);
  UNSIGNED_LONGS_EQUAL(1, s.late_finishes);
  UNSIGNED_LONGS_EQUAL(2, s.skipped_slots);
  UNSIGNED_LONGS_EQUAL(4, s.overruns);
  CHECK_FALSE(overrun[0]);
  CHECK(overrun[1] && overrun[2] && overrun[3] && overrun[4]);
  UNSIGNED_LONGS_EQUAL(0, s.missed_frames);  // lateness did not lose any answer
}

// Real-time rules on a clock that stands still: a silent device costs one wait until the deadline
// (slot + collect_window), then the cycle goes on with the bit set (no timing assert: unit tests
// do not measure time).
TEST(FlightCycleOverrun, RealTimeCollectionEndsAtTheDeadlineWithTheMissingBit) {
  hal::memory::LockstepClock clock;
  app::FlightTiming timing;
  timing.collect_window = 5ms;
  FlightRig rig{clock, timing};
  rig.cycle->start_at(Nanoseconds{0});
  rig.devices.answering = test::ScriptedDevices::kAllDevices & ~0x10U;  // the down echo sounder silent
  const CycleRecord& r = rig.step();
  UNSIGNED_LONGS_EQUAL(0x10, r.missing_mask);
  UNSIGNED_LONGS_EQUAL(1, r.missed_frames);
  CHECK_FALSE(r.overrun);
  UNSIGNED_LONGS_EQUAL(1, rig.cycle->statistics().incomplete_cycles);
}

// The speed log is waited for only when it is fitted (safety.speed_log.fitted): a vehicle without
// one must not hold every cycle to its deadline nor log a missed frame in every one.
TEST(FlightCycleOverrun, AnUnfittedSpeedLogIsNotWaitedForAFittedOneIs) {
  for (const bool fitted : {false, true}) {
    hal::memory::LockstepClock clock;
    app::FlightTiming timing;
    timing.collect_window = 5ms;
    autopilot::AutopilotConfig c = test::flying_config();
    c.health.speed_log_fitted = fitted;
    FlightRig rig{clock, timing, c};
    rig.cycle->start_at(Nanoseconds{0});
    rig.devices.answering = test::ScriptedDevices::kAllDevices & ~0x40U;  // no speed log on the bus
    const CycleRecord& r = rig.step();
    UNSIGNED_LONGS_EQUAL_TEXT(fitted ? 0x40U : 0U, r.missing_mask, fitted ? "fitted" : "not fitted");
    UNSIGNED_LONGS_EQUAL(fitted ? 1U : 0U, rig.cycle->statistics().incomplete_cycles);
  }
}

TEST(FlightCycleOverrun, AWakeWithinTheToleranceIsNotAnOverrun) {
  LateClock clock;
  FlightRig rig{clock, app::FlightTiming{}};
  rig.cycle->start_at(Nanoseconds{0});
  clock.wake_delay = 1500us;
  for (int k = 0; k < 3; ++k) CHECK_FALSE(rig.step().overrun);
  UNSIGNED_LONGS_EQUAL(0, rig.cycle->statistics().overruns);
}
