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
      commands_(Commands{scenario.initial_plane_rad, scenario.initial_rpm}),
      mission_(scenario.mission, scenario.initial_state[state_index::z]),
      mission_every_(steps_per_period(scenario.control_rate_hz, 10.0)),
      heartbeat_every_(steps_per_period(scenario.control_rate_hz, 1.0)) {}

std::array<hal::CanFilter, BusDevices::kFilterCount> BusDevices::filters() noexcept {
  return {hal::CanFilter{can::kSync.cob_id(), hal::CanFrame::kStandardIdMask}, ActuatorCommands::plane_filter(),
          ActuatorCommands::rpm_filter(), drivers::AutopilotStatusReceiver::filter(),
          hal::CanFilter{kAutopilotHeartbeatId, hal::CanFrame::kStandardIdMask}};
}

void BusDevices::send(const hal::CanFrame& f, hal::CanPort& port) noexcept {
  if (port.send(f) == hal::SendStatus::kSent) {
    ++counters_.frames_sent;
  } else {
    ++counters_.send_failures;
  }
}

template <typename Sender, typename Value>
void BusDevices::encode_and_send(Sender& sender, const Value& v, hal::CanPort& port) noexcept {
  hal::CanFrame f{};
  if (sender.encode(v, f).ok()) {
    send(f, port);
  } else {
    ++counters_.send_failures;  // cannot happen after the readings' saturation; counted anyway
  }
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
    encode_and_send(setpoint_, sp, port);
    hal::MissionModeRequest mr{};
    mr.mode = m.mode;
    mr.pitch_rad = clip<can::kMissionMode>("pitch_setpoint", m.pitch_rad);
    encode_and_send(mode_, mr, port);
  }
  if (step % heartbeat_every_ == 0) {
    for (unsigned i = 0; i < static_cast<unsigned>(Device::kCount); ++i) {
      const auto d = static_cast<Device>(i);
      if (devices_.has(d)) send(drivers::heartbeat_frame(device_node(d), drivers::NmtState::kOperational), port);
    }
  }
}

void BusDevices::send_sensor_frames(hal::CanPort& port) noexcept {
  if (devices_.has(Device::kPressure)) encode_and_send(pressure_, readings_.pressure(), port);
  if (devices_.has(Device::kAttitude)) encode_and_send(attitude_, readings_.attitude(), port);
  // The actuators always answer: they are the simulation's inputs (see emulated_devices.hpp).
  encode_and_send(servo_, readings_.servo(), port);
  encode_and_send(thruster_, readings_.thruster(), port);
  if (devices_.has(Device::kEchoForward)) encode_and_send(echo_forward_, readings_.echo(0), port);
  if (devices_.has(Device::kEchoAft)) encode_and_send(echo_aft_, readings_.echo(1), port);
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
