#include "app/input_mapping.hpp"

#include <chrono>

namespace divepilot::app {
namespace {

double stamp_s(bool has_value, hal::Nanoseconds stamp, hal::Nanoseconds epoch) noexcept {
  // A frame stamped before the first slot (queued before start) reads as negative, i.e. "never"
  // to the core: conservative, it cannot make an old frame look fresh.
  return has_value ? flight_seconds(stamp, epoch) : -1.0;
}

autopilot::ModeRequest request_of(hal::ModeRequestCode m) noexcept {
  // Same numbering on the bus and in the core (autopilot/mode.hpp); the codec range-checks 0..8.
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

  const hal::EchoSounderReading& ef = dev.echo_forward.latest();
  in.echo_forward = {ef.range_m, ef.quality_percent, stamp_s(dev.echo_forward.has_value(), ef.stamp, e)};
  const hal::EchoSounderReading& ea = dev.echo_aft.latest();
  in.echo_aft = {ea.range_m, ea.quality_percent, stamp_s(dev.echo_aft.has_value(), ea.stamp, e)};

  const hal::MissionSetpoints& sp = dev.mission.setpoints();
  in.setpoint = {sp.depth_m, sp.altitude_m, sp.speed_m_s, stamp_s(dev.mission.has_setpoints(), sp.stamp, e)};

  const hal::MissionModeRequest& mr = dev.mission.mode_request();
  in.mode_request = {request_of(mr.mode), mr.pitch_rad, stamp_s(dev.mission.has_mode_request(), mr.stamp, e)};

  in.bus.bus_off = ctx.bus == hal::BusState::kBusOff || ctx.bus == hal::BusState::kLinkDown;
  in.bus.error_passive = ctx.bus == hal::BusState::kErrorPassive;
  in.bus.missing_frames = ctx.missing_mask;
  return in;
}

}  // namespace divepilot::app
