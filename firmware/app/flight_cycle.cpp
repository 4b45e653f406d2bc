#include "app/flight_cycle.hpp"

#include <bit>
#include <chrono>

#include "app/input_mapping.hpp"
#include "app/output_frames.hpp"
#include "divepilot/hal/can/nodes.hpp"
#include "divepilot/hal/drivers/sync_producer.hpp"

namespace divepilot::app {
namespace {

using hal::Nanoseconds;
namespace drivers = hal::drivers;

// Frames that queued up between two cycles are decoded, at most this many per cycle, so a babbling
// node cannot keep the cycle from sending SYNC (the rest are read in the collection).
constexpr int kMaxDrainedFrames = 64;

double microseconds(Nanoseconds d) noexcept { return std::chrono::duration<double, std::micro>(d).count(); }

}  // namespace

FlightCycle::FlightCycle(hal::CanPort& port, hal::Clock& clock, autopilot::Autopilot& autopilot,
                         const FlightTiming& timing, LogRing* log) noexcept
    : port_{port}, clock_{clock}, autopilot_{autopilot}, timing_{timing}, log_{log} {
  const auto per_second = timing_.period.count() > 0 ? (std::chrono::seconds{1} + timing_.period / 2) / timing_.period : 1;
  heartbeat_every_ = per_second > 0 ? static_cast<std::uint32_t>(per_second) : 1U;
}

void FlightCycle::start_at(Nanoseconds first_slot) noexcept {
  // Which devices a cycle waits for follows the configuration, fixed once the autopilot is designed.
  using Device = hal::drivers::AutopilotDevices::Device;
  dev_.expect(autopilot_.config().health.speed_log_fitted
                  ? hal::drivers::AutopilotDevices::kAllDevices
                  : hal::drivers::AutopilotDevices::kAllDevices & ~hal::drivers::AutopilotDevices::bit(Device::kSpeedLog));
  started_ = true;
  epoch_ = first_slot;
  slot_ = first_slot;
}

double FlightCycle::next_slot_s() const noexcept { return started_ ? flight_seconds(slot_, epoch_) : 0.0; }

void FlightCycle::send(const hal::CanFrame& f) noexcept {
  if (port_.send(f) != hal::SendStatus::kSent) ++stats_.send_failures;
}

void FlightCycle::begin() noexcept {
  if (!started_) start_at(clock_.now());
  clock_.sleep_until(slot_);
  const Nanoseconds now = clock_.now();
  Nanoseconds late = now - slot_;
  if (timing_.period > Nanoseconds{0} && late >= timing_.period) {
    // Whole slots were lost: run in the current slot rather than in a burst of catch-up cycles,
    // which would fly stale commands back to back. The lost slots are counted.
    const auto lost = late / timing_.period;
    slot_ += lost * timing_.period;
    stats_.skipped_slots += static_cast<std::uint64_t>(lost);
    late = now - slot_;
  }
  late_ = late;
  late_start_ = late > timing_.overrun_tolerance;
  drain_between_cycles();
  send(dev_.sync.next());
  dev_.begin_cycle();
}

void FlightCycle::drain_between_cycles() noexcept {
  // A late answer to the previous SYNC is still a valid reading (its stamp tells its age), but it
  // must not count as an answer to the SYNC about to be sent.
  hal::CanFrame f{};
  const Nanoseconds now = clock_.now();
  for (int i = 0; i < kMaxDrainedFrames && port_.receive(f, now) == hal::ReceiveStatus::kFrame; ++i) {
    (void)dev_.handle(f);
  }
}

void FlightCycle::collect() noexcept {
  const Nanoseconds deadline = timing_.lockstep ? clock_.now() + timing_.lockstep_wait : slot_ + timing_.collect_window;
  hal::CanFrame f{};
  // In lockstep the simulator's marker says a device that has not answered will not (a dropout
  // or a silent node); without it such a cycle would wait out lockstep_wait.
  const std::uint8_t sync = dev_.sync.last();
  while (!dev_.cycle_complete() && !(timing_.lockstep && dev_.marker_closes(sync)) &&
         port_.receive(f, deadline) == hal::ReceiveStatus::kFrame) {
    (void)dev_.handle(f);
  }
  // Set points and mode requests are not per-cycle answers, so they do not end the collection;
  // whatever of them is already queued is taken now rather than one cycle late.
  const Nanoseconds now = clock_.now();
  for (int i = 0; i < kMaxDrainedFrames && port_.receive(f, now) == hal::ReceiveStatus::kFrame; ++i) {
    (void)dev_.handle(f);
  }
}

void FlightCycle::send_outputs(const autopilot::Outputs& out) noexcept {
  hal::CanFrame f{};
  if (dev_.stern_servo.encode(plane_command(out), f).ok()) {
    send(f);
  } else {
    ++stats_.encode_failures;
  }
  if (dev_.thruster.encode(thruster_command(out), f).ok()) {
    send(f);
  } else {
    ++stats_.encode_failures;
  }
  if (dev_.mission.encode(status_report(out, cycle_), f).ok()) {
    send(f);
  } else {
    ++stats_.encode_failures;
  }
  if (dev_.health.encode(health_.report(), f).ok()) {
    send(f);
  } else {
    ++stats_.encode_failures;
  }
}

void FlightCycle::send_emergencies() noexcept {
  EmcyScheduler::Frames due{};
  const std::size_t n = emcy_.schedule(outputs_, due);
  hal::CanFrame f{};
  for (std::size_t i = 0; i < n; ++i) {
    if (dev_.emergency.encode(due[i], f).ok()) {
      send(f);
      ++stats_.emergencies;
    } else {
      ++stats_.encode_failures;
    }
  }
}

const CycleRecord& FlightCycle::finish() noexcept {
  collect();
  const std::uint32_t missing = dev_.missing_this_cycle();
  bus_state_ = port_.state();
  const auto overruns_before = static_cast<std::uint32_t>(stats_.overruns > 0xFFFF'FFFFU ? 0xFFFF'FFFFU : stats_.overruns);
  const CycleContext ctx{cycle_, slot_, epoch_, bus_state_, missing, overruns_before};
  inputs_ = map_inputs(dev_, ctx);

  // The mission computer has alive counters: after a silence longer than the staleness limit its
  // next frame starts a new sequence instead of being rejected as a counter skip.
  if (inputs_.setpoint.stamp_s >= 0.0 &&
      inputs_.time_s - inputs_.setpoint.stamp_s > autopilot_.config().timeouts.setpoint_stale_s) {
    dev_.mission.resynchronise();
  }

  outputs_ = autopilot_.step(inputs_);
  health_.update(outputs_);
  send_outputs(outputs_);
  send_emergencies();
  if (cycle_ % heartbeat_every_ == 0U) {
    send(drivers::heartbeat_frame(hal::can::Node::kAutopilot, drivers::NmtState::kOperational));
    ++stats_.heartbeats;
  }

  const Nanoseconds end = clock_.now();
  const bool late_finish = end > slot_ + timing_.period;
  const bool overrun = late_start_ || late_finish;
  ++stats_.cycles;
  if (late_start_) ++stats_.late_starts;
  if (late_finish) ++stats_.late_finishes;
  if (overrun) ++stats_.overruns;
  const auto missed = static_cast<std::uint8_t>(std::popcount(missing));
  stats_.missed_frames += missed;
  if (missing != 0U) ++stats_.incomplete_cycles;

  fill_record(overrun);
  record_.missed_frames = missed;
  record_.busy_us = microseconds(end - (slot_ + late_));
  if (log_ != nullptr && !log_->push(record_)) ++stats_.log_drops;

  ++cycle_;
  slot_ += timing_.period;
  return record_;
}

void FlightCycle::fill_record(bool overrun) noexcept {
  const autopilot::Inputs& in = inputs_;
  const autopilot::Outputs& out = outputs_;
  CycleRecord& r = record_;
  r.time_s = in.time_s;
  r.cycle = in.cycle;
  r.mode = static_cast<std::uint8_t>(out.mode);
  r.faults = out.faults;
  r.degraded = out.degraded;
  r.previous_mode = static_cast<std::uint8_t>(out.previous_mode);
  r.cause = static_cast<std::uint8_t>(out.cause);
  r.cause_fault = static_cast<std::uint8_t>(out.cause_fault);
  r.rejected = static_cast<std::uint8_t>(out.rejected);
  r.rejected_request = static_cast<std::uint8_t>(out.rejected_request);
  r.mission_leg = out.mission_leg;
  r.faults_raised = out.faults_raised;
  r.faults_cleared = out.faults_cleared;
  r.times_raised = emcy_.counts();
  r.max_depth_limit_m = out.max_depth_limit_m;
  r.depth_rate_m_s = out.depth_rate_m_s;
  r.bus_state = static_cast<std::uint8_t>(bus_state_);
  r.overrun = overrun;
  r.missing_mask = in.bus.missing_frames;
  r.pressure_pa = in.pressure.pressure_pa;
  r.pitch_in_rad = in.attitude.pitch_rad;
  r.pitch_rate_rad_s = in.attitude.pitch_rate_rad_s;
  r.plane_feedback_rad = in.servo.angle_rad;
  r.rpm_feedback = in.thruster.speed_rpm;
  r.echo_down_m = in.echo_down.range_m;
  r.echo_ahead_m = in.echo_ahead.range_m;
  r.speed_log_m_s = in.speed_log.speed_m_s;
  r.depth_m = out.depth_m;
  r.pitch_rad = out.pitch_rad;
  r.altitude_m = out.altitude_m;
  r.speed_m_s = out.speed_m_s;
  r.speed_source = static_cast<std::uint8_t>(out.speed_source);
  r.speed_setpoint_m_s = out.speed_setpoint_m_s;
  r.depth_setpoint_m = out.depth_setpoint_m;
  r.depth_reference_m = out.depth_reference_m;
  r.plane_cmd_rad = out.plane_cmd_rad;
  r.rpm_cmd = out.thruster_cmd_rpm;
  r.est_pitch_rate_rad_s = out.est_pitch_rate_rad_s;
  r.est_pitch_rad = out.est_pitch_rad;
  r.est_depth_m = out.est_depth_m;
  r.law_diagnostic = out.law_diagnostic;
  r.plane_expected_rad = out.plane_expected_rad;
  r.thruster_expected_rpm = out.thruster_expected_rpm;
  r.late_us = microseconds(late_);
  r.log_drops = stats_.log_drops;
}

void FlightCycle::send_stop() noexcept {
  outputs_ = autopilot_.stopped();
  send_outputs(outputs_);
  send(drivers::heartbeat_frame(hal::can::Node::kAutopilot, drivers::NmtState::kStopped));
}

}  // namespace divepilot::app
