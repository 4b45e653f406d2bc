#include "devices/bus_faults.hpp"

#include <cmath>

#include "divepilot/hal/can/message_codec.hpp"
#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/can/signal_codec.hpp"

namespace divepilot::sil::devices {
namespace {

namespace can = hal::can;

static_assert(static_cast<int>(FaultNode::pressure) == static_cast<int>(Device::kPressure) &&
                  static_cast<int>(FaultNode::attitude) == static_cast<int>(Device::kAttitude) &&
                  static_cast<int>(FaultNode::stern_servo) == static_cast<int>(Device::kSternServo) &&
                  static_cast<int>(FaultNode::thruster) == static_cast<int>(Device::kThruster) &&
                  static_cast<int>(FaultNode::echo_down) == static_cast<int>(Device::kEchoDown) &&
                  static_cast<int>(FaultNode::echo_ahead) == static_cast<int>(Device::kEchoAhead) &&
                  static_cast<int>(FaultNode::speed_log) == static_cast<int>(Device::kSpeedLog) &&
                  static_cast<int>(FaultNode::mission) == static_cast<int>(Device::kMission),
              "FaultNode names the devices in devices::Device order");

constexpr double kGravity = 9.80665;  // the depth sensor model's g

Device device_of(const FaultSpec& f) noexcept { return static_cast<Device>(f.node); }

template <const can::MessageDefinition& M>
void clip(std::string_view signal, double& v) noexcept {
  v = can::clamp_physical(M.signals[M.index_of(signal)], v);
}

// The value a channel fault acts on, in the device's frame units (pressure: Pa).
double* channel_value(DeviceValues& v, const FaultSpec& f) noexcept {
  switch (f.channel) {
    case FaultChannel::depth: return &v.pressure.pressure_pa;
    case FaultChannel::pitch_rate: return &v.attitude.pitch_rate_rad_s;
    case FaultChannel::pitch: return &v.attitude.pitch_rad;
    case FaultChannel::range: return &v.echo[f.node == FaultNode::echo_ahead ? kEchoAhead : kEchoDown].range_m;
    case FaultChannel::angle: return &v.servo.angle_rad;
    case FaultChannel::speed: return &v.thruster.speed_rpm;
    case FaultChannel::water_speed: return &v.speed_log.speed_m_s;
    case FaultChannel::none: break;
  }
  return nullptr;
}

// The frame signal carrying a channel.
std::string_view signal_of(FaultChannel c) noexcept {
  return c == FaultChannel::depth ? std::string_view{"pressure"} : std::string_view{fault_channel_name(c)};
}

void hold(DeviceValues& v, const DeviceValues& held, FaultNode n) noexcept {
  switch (n) {
    case FaultNode::pressure: v.pressure = held.pressure; break;
    case FaultNode::attitude: v.attitude = held.attitude; break;
    case FaultNode::stern_servo: v.servo = held.servo; break;
    case FaultNode::thruster: v.thruster = held.thruster; break;
    case FaultNode::echo_down: v.echo[kEchoDown] = held.echo[kEchoDown]; break;
    case FaultNode::echo_ahead: v.echo[kEchoAhead] = held.echo[kEchoAhead]; break;
    case FaultNode::speed_log: v.speed_log = held.speed_log; break;
    case FaultNode::mission:
    case FaultNode::none: break;
  }
}

}  // namespace

BusFaults::BusFaults(const Scenario& scenario)
    : pa_per_m_(scenario.sensors.depth.assumed_density_kg_m3 * kGravity) {
  entries_.reserve(scenario.faults.size());
  for (const FaultSpec& f : scenario.faults) {
    if (!f.physical()) entries_.emplace_back(f);
  }
}

void BusFaults::update(double t_s) noexcept {
  mute_ = dropout_ = heartbeat_only_ = deaf_ = 0U;
  for (Entry& e : entries_) {
    const bool was = e.active;
    e.active = e.spec.active(t_s);
    if (!e.active) continue;
    if (!was && e.spec.kind == FaultKind::stuck_value) e.capture = true;
    const std::uint32_t b = e.spec.node == FaultNode::none ? 0U : bit(device_of(e.spec));
    switch (e.spec.kind) {
      case FaultKind::sensor_dropout: dropout_ |= b; break;
      case FaultKind::node_silence: (e.spec.heartbeat_only ? heartbeat_only_ : mute_) |= b; break;
      case FaultKind::mission_silence: mute_ |= b; break;
      case FaultKind::bus_off:
        mute_ |= b;
        deaf_ |= b;
        break;
      default: break;
    }
  }
}

void BusFaults::apply(DeviceValues& v) noexcept {
  bool changed = false;
  // Stuck first (it holds what the device measured at start_s), then bias and noise on top.
  for (Entry& e : entries_) {
    if (!e.active || e.spec.kind != FaultKind::stuck_value) continue;
    if (e.capture) {
      e.held = v;
      e.capture = false;
    }
    hold(v, e.held, e.spec.node);
  }
  for (Entry& e : entries_) {
    if (!e.active) continue;
    const double scale = e.spec.channel == FaultChannel::depth ? pa_per_m_ : 1.0;  // m of depth -> Pa
    if (e.spec.kind == FaultKind::bias_step) {
      if (double* x = channel_value(v, e.spec)) *x += e.spec.bias * scale;
      changed = true;
    } else if (e.spec.kind == FaultKind::noise_burst) {
      if (double* x = channel_value(v, e.spec)) *x += e.spec.noise_sd * scale * e.rng.normal();
      changed = true;
    }
  }
  if (!changed) return;
  // A device saturates as DeviceReadings does rather than send what its frame cannot carry.
  clip<can::kPressure>("pressure", v.pressure.pressure_pa);
  clip<can::kAttitude>("pitch_rate", v.attitude.pitch_rate_rad_s);
  clip<can::kAttitude>("pitch", v.attitude.pitch_rad);
  clip<can::kSternServoStatus>("angle", v.servo.angle_rad);
  clip<can::kThrusterStatus>("speed", v.thruster.speed_rpm);
  for (auto& e : v.echo) clip<can::kEchoSounderDown>("range", e.range_m);
  clip<can::kSpeedLog>("speed", v.speed_log.speed_m_s);
}

bool BusFaults::draw(Entry& e) noexcept { return e.spec.fraction >= 1.0 || e.rng.uniform() < e.spec.fraction; }

bool BusFaults::corrupt(Device d, const can::MessageDefinition& m, hal::CanFrame& f) noexcept {
  const std::uint32_t b = bit(d);
  bool keep = true;
  for (Entry& e : entries_) {
    if (!e.active || e.spec.node == FaultNode::none || bit(device_of(e.spec)) != b) continue;
    if (e.spec.kind == FaultKind::nan_payload) {
      const std::size_t i = m.index_of(signal_of(e.spec.channel));
      if (i >= m.signals.size()) continue;
      const can::SignalDefinition& s = m.signals[i];
      // Unsigned: all ones. Signed: all ones is -1 LSB, a valid value, so the most negative raw
      // (sign bit only) is the "not available" marker. Both lie outside every range in the table.
      can::Payload data = f.data;
      can::insert_raw(data, s, s.is_signed ? can::raw_min(s) : can::raw_max(s));
      if (m.is_protected()) {
        for (const can::SignalDefinition& c : m.signals) {
          if (c.role == can::SignalRole::kCrc) can::insert_raw(data, c, can::frame_crc(f.id, data, f.dlc));
        }
      }
      f.data = data;
      ++counters_.nan_frames;
    } else if (e.spec.kind == FaultKind::bad_crc && draw(e)) {
      if (m.is_protected()) {
        f.data[f.dlc - 1U] = static_cast<std::uint8_t>(f.data[f.dlc - 1U] ^ 0xFFU);  // the CRC is the last byte
        ++counters_.crc_corrupted;
      } else {
        keep = false;
        ++counters_.crc_discarded;
      }
    }
  }
  return keep;
}

hal::CanFrame BusFaults::emcy_frame(Device d, std::uint16_t code, std::uint8_t error_register) noexcept {
  // hal has no EMCY encoder: the generic codec over the message table's EMCY entry of the node.
  const can::MessageDefinition& m = can::kEmergencies[can::node_index(device_node(d))];
  const std::array<double, 3> values{static_cast<double>(code), static_cast<double>(error_register), 0.0};
  hal::CanFrame f{};
  (void)can::encode(m, values, 0, f);  // in range by construction (16 and 8 bit fields)
  return f;
}

std::int64_t BusFaults::flood_due(const Entry& e, double until_s) noexcept {
  // Frame i goes out at start + i / rate: those before min(until, end) are due.
  const double until = until_s < e.spec.end_s ? until_s : e.spec.end_s;
  if (until <= e.spec.start_s) return 0;
  return static_cast<std::int64_t>(std::ceil((until - e.spec.start_s) * e.spec.frames_per_s - 1e-9));
}

hal::CanFrame BusFaults::flood_frame(Entry& e) noexcept {
  hal::CanFrame f{};
  f.id = e.spec.ids[static_cast<std::size_t>(e.rng.bits() % e.spec.ids.size())];
  f.dlc = 8;
  const std::uint64_t data = e.rng.bits();
  for (std::size_t i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(data >> (8U * i));
  return f;
}

}  // namespace divepilot::sil::devices
