#include "devices/bus_devices.hpp"

#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/can/signal_codec.hpp"
#include "divepilot/hal/drivers/sync_producer.hpp"

namespace divepilot::sil::devices {
namespace {

namespace can = hal::can;
namespace drivers = hal::drivers;

constexpr std::uint32_t kAutopilotHeartbeatId =
    static_cast<std::uint32_t>(can::FunctionCode::kHeartbeat) + can::node_id(can::Node::kAutopilot);

// The mission computer never sends a value its frame cannot carry (the scenario loader allows a
// wider range than the bus does, e.g. depths below 655 m).
template <const can::MessageDefinition& M>
double clip(std::string_view signal, double v) noexcept {
  return can::clamp_physical(M.signals[M.index_of(signal)], v);
}

}  // namespace

BusDevices::BusDevices(const Scenario& scenario, DeviceSet devices)
    : devices_(devices),
      readings_(scenario),
      faults_(scenario),
      period_s_(1.0 / scenario.control_rate_hz),
      commands_(Commands{scenario.initial_plane_rad, scenario.initial_rpm}),
      mission_(scenario.mission, scenario.initial_state[state_index::z]),
      mission_every_(steps_per_period(scenario.control_rate_hz, 10.0)),
      heartbeat_every_(steps_per_period(scenario.control_rate_hz, 1.0)) {}

std::array<hal::CanFilter, BusDevices::kFilterCount> BusDevices::filters() noexcept {
  return {hal::CanFilter{can::kSync.cob_id(), hal::CanFrame::kStandardIdMask}, ActuatorCommands::plane_filter(),
          ActuatorCommands::rpm_filter(), drivers::AutopilotStatusReceiver::filter(),
          hal::CanFilter{kAutopilotHeartbeatId, hal::CanFrame::kStandardIdMask}};
}

void BusDevices::sample(const Simulation& sim) noexcept {
  readings_.sample(sim);
  faults_.update(sim.time_s());
  values_.pressure = readings_.pressure();
  values_.attitude = readings_.attitude();
  values_.servo = readings_.servo();
  values_.thruster = readings_.thruster();
  values_.echo[kEchoDown] = readings_.echo(kEchoDown);
  values_.echo[kEchoAhead] = readings_.echo(kEchoAhead);
  values_.speed_log = readings_.speed_log();
  faults_.apply(values_);
  // A bus-off actuator does not hear its commands over this step: it holds the last one.
  commands_.set_deaf(faults_.deaf(Device::kSternServo), faults_.deaf(Device::kThruster));
}

std::optional<hal::AutopilotMode> BusDevices::reported_mode() const noexcept {
  if (!status_.has_value()) return std::nullopt;
  return status_.latest().mode;
}

void BusDevices::send(const hal::CanFrame& f, hal::CanPort& port) noexcept {
  if (port.send(f) == hal::SendStatus::kSent) {
    ++counters_.frames_sent;
  } else {
    ++counters_.send_failures;
  }
}

template <typename Sender, typename Value>
void BusDevices::device_frame(Device d, Sender& sender, const Value& v, hal::CanPort& port) noexcept {
  if (faults_.frames_stopped(d)) {
    faults_.count_suppressed_frame();
    return;
  }
  hal::CanFrame f{};
  if (!sender.encode(v, f).ok()) {
    ++counters_.send_failures;  // cannot happen after the readings' saturation; counted anyway
    return;
  }
  if (faults_.corrupt(d, Sender::kMessage, f)) send(f, port);
}

void BusDevices::send_step_frames(std::int64_t step, double t_s, hal::CanPort& port) noexcept {
  send_periodic_frames(step, t_s, port);
  send_sensor_frames(port);
}

void BusDevices::send_periodic_frames(std::int64_t step, double t_s, hal::CanPort& port) noexcept {
  const MissionTargets& m = mission_.at(t_s);
  if (devices_.has(Device::kMission) && step % mission_every_ == 0) {
    hal::MissionSetpoints sp{};
    sp.depth_m = clip<can::kMissionSetpoint>("depth_setpoint", m.depth_m);
    sp.altitude_m = clip<can::kMissionSetpoint>("altitude_setpoint", m.altitude_m);
    sp.speed_m_s = clip<can::kMissionSetpoint>("speed_setpoint", m.speed_m_s);
    device_frame(Device::kMission, setpoint_, sp, port);
    // A silent mission computer makes no decision either: the request is asked for only when
    // the frame goes out, so its stand-down logic sees the frames the autopilot saw.
    if (!faults_.frames_stopped(Device::kMission)) {
      hal::MissionModeRequest mr{};
      mr.mode = mission_.request(reported_mode());
      mr.pitch_rad = clip<can::kMissionMode>("pitch_setpoint", m.pitch_rad);
      device_frame(Device::kMission, mode_, mr, port);
    } else {
      faults_.count_suppressed_frame();
    }
  }
  if (step % heartbeat_every_ == 0) {
    for (unsigned i = 0; i < static_cast<unsigned>(Device::kCount); ++i) {
      const auto d = static_cast<Device>(i);
      if (!devices_.has(d)) continue;
      if (faults_.heartbeat_stopped(d)) {
        faults_.count_suppressed_heartbeat();
      } else {
        send(drivers::heartbeat_frame(device_node(d), drivers::NmtState::kOperational), port);
      }
    }
  }
  faults_.event_frames(t_s, period_s_, [&](const hal::CanFrame& f) { send(f, port); });
}

void BusDevices::send_sensor_frames(hal::CanPort& port) noexcept {
  // The speed log first: an autopilot that has not fitted one stops collecting without it, and a
  // frame queued behind the last one it waits for would land in this cycle on one back end and in
  // the next on another (see send_step_frames).
  if (devices_.has(Device::kSpeedLog)) device_frame(Device::kSpeedLog, speed_log_, values_.speed_log, port);
  if (devices_.has(Device::kPressure)) device_frame(Device::kPressure, pressure_, values_.pressure, port);
  if (devices_.has(Device::kAttitude)) device_frame(Device::kAttitude, attitude_, values_.attitude, port);
  // The actuators always answer: they are the simulation's inputs (see emulated_devices.hpp).
  device_frame(Device::kSternServo, servo_, values_.servo, port);
  device_frame(Device::kThruster, thruster_, values_.thruster, port);
  if (devices_.has(Device::kEchoDown)) device_frame(Device::kEchoDown, echo_down_, values_.echo[kEchoDown], port);
  if (devices_.has(Device::kEchoAhead)) {
    device_frame(Device::kEchoAhead, echo_ahead_, values_.echo[kEchoAhead], port);
  }
}

Incoming BusDevices::handle(const hal::CanFrame& frame) noexcept {
  if (const auto c = drivers::sync_counter(frame)) {
    if (last_sync_) {
      const std::uint8_t expected = *last_sync_ >= drivers::SyncProducer::kLast
                                        ? drivers::SyncProducer::kFirst
                                        : static_cast<std::uint8_t>(*last_sync_ + 1U);
      if (*c != expected) ++counters_.sync_gaps;
    }
    last_sync_ = c;
    ++counters_.syncs;
    return Incoming::kSync;
  }
  if (commands_.handle(frame)) return Incoming::kCommand;
  const drivers::FrameStatus s = status_.handle(frame);
  if (s != drivers::FrameStatus::kNotMine) {
    if (s == drivers::FrameStatus::kValid) {
      ++counters_.status_frames;
    } else {
      ++counters_.status_rejected;
    }
    return Incoming::kStatus;
  }
  if (frame.id == kAutopilotHeartbeatId && frame.dlc >= 1 &&
      frame.data[0] == static_cast<std::uint8_t>(drivers::NmtState::kStopped)) {
    return Incoming::kAutopilotStopped;
  }
  ++counters_.other_frames;
  return Incoming::kOther;
}

}  // namespace divepilot::sil::devices
