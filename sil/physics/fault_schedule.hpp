#pragma once
// Faults scheduled by the scenario's [[fault]] tables (sil/scenarios/faults/README.md): what goes
// wrong, on which device or node, from when and for how long. Plain data, loaded and checked by
// fault_loader.cpp; the physical faults (servo_jam, servo_slow, thruster_loss) act in the
// Simulation, every other kind in the device emulators (sil/devices/bus_faults.hpp).
//
// Timing: faults act on control steps. A fault is active at the step of time t_k when
// start_s <= t_k < end_s (half a microsecond of slack, as the mission player: t = k·dt in floating
// point may land just below a round start). The physical ones act over the integration step that
// starts at t_k; the bus ones on the frames answering SYNC k (the readings of t_k).

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace divepilot::sil {

enum class FaultKind : std::uint8_t {
  sensor_dropout,   // the device's data frames stop (heartbeat goes on)
  stuck_value,      // the device keeps sending the values it had at start_s
  nan_payload,      // one signal carries the raw "not a number" pattern (out of the frame's range)
  bias_step,        // a channel reads + bias
  noise_burst,      // a channel gets extra white Gaussian noise (seeded)
  bad_crc,          // frames arrive with a corrupted CRC byte (all, or a seeded fraction)
  node_silence,     // the node's heartbeat and frames stop (or its heartbeat only)
  servo_jam,        // the stern plane stays where it is
  servo_slow,       // the servo's rate limit divided by a factor
  thruster_loss,    // the shaft spins down to 0 with the thruster's time constant
  bus_off,          // the node neither sends nor receives anything
  frame_flood,      // junk frames (DLC 8, seeded data) at a rate
  emcy,             // the node sends an EMCY frame (and the error reset at the end)
  mission_silence,  // the emulated mission computer stops
};
inline constexpr std::size_t kFaultKindCount = 14;

[[nodiscard]] const char* fault_kind_name(FaultKind k) noexcept;

// The device nodes a fault can name, in the order (and with the names) of devices::Device.
enum class FaultNode : std::uint8_t {
  pressure, attitude, stern_servo, thruster, echo_down, echo_ahead, speed_log, mission, none
};

// The device's --no-device name ("pressure" ... "mission"); "none" for FaultNode::none.
[[nodiscard]] const char* fault_node_name(FaultNode n) noexcept;

// The value a channel fault (stuck is per device, not per channel) acts on, in the device's units:
// depth m (pressure), pitch_rate rad/s and pitch rad (attitude), range m (echo sounders),
// angle rad (stern servo feedback), speed rpm (thruster feedback), and the speed log's speed m/s
// (water_speed, named "speed" in a fault file: the device tells the two apart).
enum class FaultChannel : std::uint8_t { depth, pitch_rate, pitch, range, angle, speed, water_speed, none };

[[nodiscard]] const char* fault_channel_name(FaultChannel c) noexcept;

inline constexpr double kFaultForever = std::numeric_limits<double>::infinity();

struct FaultSpec {
  FaultKind kind = FaultKind::sensor_dropout;
  double start_s = 0.0;
  double end_s = kFaultForever;  // start_s + duration_s; no duration: to the end of the run
  FaultNode node = FaultNode::none;
  FaultChannel channel = FaultChannel::none;
  double bias = 0.0;              // bias_step, channel units
  double noise_sd = 0.0;          // noise_burst, channel units
  double factor = 1.0;            // servo_slow: rate limit / factor
  double fraction = 1.0;          // bad_crc: share of the device's frames corrupted
  bool heartbeat_only = false;    // node_silence
  std::uint16_t error_code = 0;   // emcy
  std::uint8_t error_register = 0;
  double frames_per_s = 0.0;      // frame_flood
  std::vector<std::uint16_t> ids; // frame_flood: the candidate identifiers (a range is expanded)
  std::uint64_t seed = 0;         // its own random stream (noise, fraction, flood ids and data)
  std::string where;              // "file:line" of its table, for messages about it

  [[nodiscard]] bool active(double t_s) const noexcept {
    constexpr double kSlack = 5e-7;
    return start_s <= t_s + kSlack && t_s + kSlack < end_s;
  }
  [[nodiscard]] bool physical() const noexcept {
    return kind == FaultKind::servo_jam || kind == FaultKind::servo_slow || kind == FaultKind::thruster_loss;
  }
};

using FaultSchedule = std::vector<FaultSpec>;

}  // namespace divepilot::sil
