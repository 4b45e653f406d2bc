#include "app/input_mapping.hpp"

#include <array>
#include <chrono>
#include <utility>

namespace divepilot::app {
namespace {

double stamp_s(bool has_value, hal::Nanoseconds stamp, hal::Nanoseconds epoch) noexcept {
  // A frame stamped before the first slot (queued before start) reads as negative, i.e. "never"
  // to the core: conservative, it cannot make an old frame look fresh.
  return has_value ? flight_seconds(stamp, epoch) : -1.0;
}

// NodeMonitor watches the nodes in the order of the core's NodeSlot.
constexpr bool node_order_matches() noexcept {
  using hal::can::Node;
  using autopilot::NodeSlot;
  constexpr std::array<std::pair<NodeSlot, Node>, autopilot::kNodeSlots> expected{{
      {NodeSlot::pressure, Node::kPressureSensor},  {NodeSlot::attitude, Node::kAttitudeSensor},
      {NodeSlot::servo, Node::kSternServo},         {NodeSlot::thruster, Node::kThruster},
      {NodeSlot::echo_down, Node::kEchoSounderDown}, {NodeSlot::echo_ahead, Node::kEchoSounderAhead},
      {NodeSlot::speed_log, Node::kSpeedLog},       {NodeSlot::mission, Node::kMissionComputer},
  }};
  if (hal::drivers::NodeMonitor::kNodeCount != autopilot::kNodeSlots) return false;
  for (const auto& [slot, node] : expected) {
    if (hal::drivers::NodeMonitor::kWatched[static_cast<std::size_t>(slot)] != node) return false;
  }
  return true;
}
static_assert(node_order_matches(), "NodeMonitor::kWatched must follow autopilot::NodeSlot");

autopilot::ModeRequest request_of(hal::ModeRequestCode m) noexcept {
  // Same numbering on the bus and in the core (cycle/mode.hpp); the codec range-checks 0..8.
  return static_cast<autopilot::ModeRequest>(static_cast<std::uint8_t>(m));
}

}  // namespace

double flight_seconds(hal::Nanoseconds t, hal::Nanoseconds epoch) noexcept {
  return std::chrono::duration<double>(t - epoch).count();
}

autopilot::Inputs map_inputs(const hal::drivers::AutopilotDevices& dev, const CycleContext& ctx) noexcept {
  const hal::Nanoseconds e = ctx.epoch;
  autopilot::Inputs in;
  in.time_s = flight_seconds(ctx.slot_start, e);
  in.cycle = ctx.cycle;

  const hal::PressureReading& p = dev.pressure.latest();
  in.pressure = {p.pressure_pa, p.temperature_degc, stamp_s(dev.pressure.has_value(), p.stamp, e)};

  const hal::AttitudeReading& a = dev.attitude.latest();
  in.attitude = {a.pitch_rad, a.pitch_rate_rad_s, stamp_s(dev.attitude.has_value(), a.stamp, e)};

  const hal::SternServoFeedback& s = dev.stern_servo.feedback();
  in.servo = {s.angle_rad, stamp_s(dev.stern_servo.has_feedback(), s.stamp, e)};

  const hal::ThrusterFeedback& t = dev.thruster.feedback();
  in.thruster = {t.speed_rpm, stamp_s(dev.thruster.has_feedback(), t.stamp, e)};

  const hal::EchoSounderReading& down = dev.echo_down.latest();
  in.echo_down = {down.range_m, down.quality_percent, stamp_s(dev.echo_down.has_value(), down.stamp, e)};
  const hal::EchoSounderReading& ahead = dev.echo_ahead.latest();
  in.echo_ahead = {ahead.range_m, ahead.quality_percent, stamp_s(dev.echo_ahead.has_value(), ahead.stamp, e)};

  const hal::SpeedLogReading& sl = dev.speed_log.latest();
  in.speed_log = {sl.speed_m_s, stamp_s(dev.speed_log.has_value(), sl.stamp, e)};

  const hal::MissionSetpoints& sp = dev.mission.setpoints();
  in.setpoint = {sp.depth_m, sp.altitude_m, sp.speed_m_s, stamp_s(dev.mission.has_setpoints(), sp.stamp, e)};

  const hal::MissionModeRequest& mr = dev.mission.mode_request();
  in.mode_request = {request_of(mr.mode), mr.pitch_rad, stamp_s(dev.mission.has_mode_request(), mr.stamp, e)};

  in.bus.bus_off = ctx.bus == hal::BusState::kBusOff || ctx.bus == hal::BusState::kLinkDown;
  in.bus.error_passive = ctx.bus == hal::BusState::kErrorPassive;
  in.bus.missing_frames = ctx.missing_mask;
  in.bus.overruns = ctx.overruns;

  for (std::size_t i = 0; i < autopilot::kNodeSlots; ++i) {
    const hal::NodeStatus& n = dev.nodes.status(i);
    in.nodes[i] = {stamp_s(n.has_heartbeat, n.heartbeat_stamp, e), n.nmt_state, n.emcy_code,
                   stamp_s(n.has_emcy, n.emcy_stamp, e)};
  }

  in.frame_errors.pressure = dev.pressure.statistics().rejected();
  in.frame_errors.attitude = dev.attitude.statistics().rejected();
  in.frame_errors.servo = dev.stern_servo.statistics().rejected();
  in.frame_errors.thruster = dev.thruster.statistics().rejected();
  in.frame_errors.speed_log = dev.speed_log.statistics().rejected();
  in.frame_errors.mission = dev.mission.setpoint_statistics().rejected() + dev.mission.mode_statistics().rejected();
  return in;
}

}  // namespace divepilot::app
