#pragma once
// Health monitoring: every cycle, every input is judged (staleness, frame
// errors, range, NaN/Inf, jumps, stuck values), every watched node (heartbeat timeout, NMT state,
// EMCY), the actuators against the core's actuator models (jammed or slow plane, lost thruster),
// the bus, cycle overruns and the envelope (max depth now or predicted from the depth rate, min
// altitude). Each fault goes through its own FaultLatch (raise after N bad cycles, clear after M
// good ones), so each has a counter, a first-seen time and hysteresis.
//
// The monitor only reports; the failsafe policy (safety/failsafe_policy.hpp) decides what to do.
// No heap, no exceptions, bounded time (a fixed number of monitors).

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>

#include "cycle/autopilot_io.hpp"
#include "cycle/fault_id.hpp"
#include "safety/fault_latch.hpp"
#include "safety/jump_gate.hpp"
#include "safety/signal_monitor.hpp"

namespace divepilot::safety {

// Hysteresis of one fault: raised after `raise_cycles` consecutive bad cycles, cleared after
// `clear_cycles` consecutive good ones.
struct LatchConfig {
  std::uint16_t raise_cycles{1};
  std::uint16_t clear_cycles{25};
};

/// The number of cycles that covers `seconds` at `period_s` (rounded, at least 1, at most 65535):
/// how a duration in seconds becomes a latch count.
[[nodiscard]] constexpr std::uint16_t cycles_for(double seconds, double period_s) noexcept {
  if (!(period_s > 0.0) || !(seconds > 0.0)) return 1;
  const double n = seconds / period_s + 0.5;
  if (n >= 65535.0) return 65535;
  return n < 1.0 ? std::uint16_t{1} : static_cast<std::uint16_t>(n);
}

/// The default hysteresis of every fault, with the reason of each. Durations are in seconds and
/// converted at `period_s`, so a 100 Hz core gets the same times; the three duration faults take
/// the given times as their raise count.
[[nodiscard]] constexpr std::array<LatchConfig, kFaultCount> default_latches(
    double period_s, double servo_jam_s, double servo_slow_s, double thruster_lost_s) noexcept {
  std::array<LatchConfig, kFaultCount> l{};
  const auto set = [&l](FaultId f, std::uint16_t raise, std::uint16_t clear) {
    l[static_cast<std::size_t>(f)] = LatchConfig{raise, clear};
  };
  const std::uint16_t half_s = cycles_for(0.5, period_s);
  const std::uint16_t one_s = cycles_for(1.0, period_s);
  const std::uint16_t envelope_s = cycles_for(2.5, period_s);
  // Stale: one cycle of grace past sensor_stale_s, for a frame that arrives just after the cycle
  // started (bus jitter); cleared after 0.5 s of frames again.
  for (const FaultId f : {FaultId::depth_stale, FaultId::attitude_stale, FaultId::servo_stale,
                          FaultId::thruster_stale}) {
    set(f, 2, half_s);
  }
  // Frame errors: one bad frame now and then is a noisy bus; three cycles in a row is a link.
  set(FaultId::depth_frame_errors, 3, one_s);
  set(FaultId::attitude_frame_errors, 3, one_s);
  // Physics violations: one sample is proof (the value itself is already rejected); 1 s of
  // plausible samples before the sensor is trusted again.
  for (const FaultId f : {FaultId::depth_out_of_range, FaultId::depth_jump, FaultId::depth_stuck,
                          FaultId::attitude_jump, FaultId::attitude_stuck}) {
    set(f, 1, one_s);
  }
  // Actuators: the durations are the settings (cycles = seconds / period).
  set(FaultId::servo_jammed, cycles_for(servo_jam_s, period_s), one_s);
  set(FaultId::servo_slow, cycles_for(servo_slow_s, period_s), one_s);
  set(FaultId::thruster_lost, cycles_for(thruster_lost_s, period_s), one_s);
  // Speed log: stale (with sensor_stale_s's grace), rejected frames, implausible or stuck values
  // and its node's silence are one fault; three cycles like the frame errors, so one bad frame
  // is noise; 1 s of good ones before the measured speed is used again.
  set(FaultId::speed_invalid, 3, one_s);
  // Echo sounders ping at about 5 Hz and lose a ping now and then over soft ground: 0.5 s.
  set(FaultId::altitude_invalid, half_s, half_s);
  // Timeouts (mission, heartbeats) and bus states are already integrated over time: at once.
  for (const FaultId f : {FaultId::mission_silent, FaultId::pressure_node_silent,
                          FaultId::attitude_node_silent, FaultId::servo_node_silent,
                          FaultId::thruster_node_silent, FaultId::echo_node_silent,
                          FaultId::mission_node_silent, FaultId::node_not_operational,
                          FaultId::bus_off, FaultId::bus_error_passive, FaultId::overruns}) {
    set(f, 1, one_s);
  }
  // An EMCY error reset (code 0) is the device's own statement that the error is gone.
  set(FaultId::device_emergency, 1, 1);
  // Envelope: at once; held 2.5 s (half the prediction horizon) so that a vehicle hovering at
  // the limit does not make the failsafe flap.
  set(FaultId::max_depth, 1, envelope_s);
  set(FaultId::min_altitude, 1, envelope_s);
  // Per-cycle statements of the core: at once; 1 s clear so that a set point that stays clipped
  // is one log line, not one per cycle.
  set(FaultId::setpoint_clipped, 1, one_s);
  set(FaultId::command_not_finite, 1, one_s);
  return l;
}

// The tilt from the vertical (beam angle + pitch) beyond which the sounder ahead's range gives no
// altitude: 80 deg, the beam nearly level. Also the bound of its configured beam angle.
inline constexpr double kMaxEchoBeamTilt_rad = 1.3962634015954636;

struct HealthConfig {
  double period_s{0.02};
  double sensor_stale_s{0.1};           // 5 cycles at 50 Hz (every sensor answers every SYNC)
  double echo_stale_s{0.1};             // echo sounders: the same unless they answer slower
  // The sounder ahead's beam, tilted forward of body-down (ECHO_SOUNDER_AHEAD; the configuration's
  // sensors.echo_ahead.beam_angle_deg, 0 <= angle < 80 deg). Where the down beam has no usable
  // range, the altitude is this beam's range r cos(angle + pitch): r alone is 1/cos(angle) high
  // (15 % at 30 deg).
  double echo_ahead_beam_angle_rad{0.5235987755982988};  // 30 deg

  // Depth (from pressure, m, positive down).
  double depth_min_m{-1.0};             // above the surface by more than waves explain: a bad sensor
  double depth_max_m{1000.0};           // the sensor's rating
  double depth_max_rate_m_s{3.0};       // no dive-plane vehicle moves faster vertically
  double depth_jump_allowance_m{0.5};   // noise allowance on top of the rate (many sigma)
  double depth_stuck_s{10.0};           // <= 0: not checked (noiseless simulations)
  // Attitude.
  double pitch_max_rate_rad_s{2.0};     // |d theta / dt| limit between two fresh samples
  double pitch_jump_allowance_rad{0.05};
  double attitude_stuck_s{10.0};        // <= 0: not checked
  // Stern plane against the actuator model (its expected angle).
  double servo_error_rad{0.05};         // |expected - actual| beyond this is a tracking error (2.9 deg)
  double servo_jam_motion_rad{0.002};   // ... and moving less than this per cycle is a jam
  double servo_jam_s{0.5};              // tracking error and no motion this long: jammed
  double servo_slow_s{1.0};             // tracking error while moving this long: slow
  // Thruster against its shaft model.
  double thruster_lost_fraction{0.5};   // actual below this fraction of the expected rpm ...
  double thruster_min_expected_rpm{300.0};  // ... while the model expects at least this
  double thruster_lost_s{1.0};
  // Mission computer and nodes.
  double mission_silent_s{5.0};         // T of the failsafe "mission computer silent"
  double heartbeat_timeout_s{3.0};      // three missed 1 Hz heartbeats
  // Timing.
  std::uint16_t overrun_window_cycles{50};
  std::uint16_t overruns_in_window{5};  // this many overruns within the window: fault
  // Envelope.
  double max_depth_m{100.0};
  double max_depth_horizon_s{5.0};      // predicted depth z + max(dz/dt, 0) * horizon
  double depth_rate_time_constant_s{1.0};  // low-pass of the depth derivative
  double min_altitude_m{3.0};           // <= 0: not checked
  // Speed log (speed through the water). Not fitted: never judged, its frames are ignored.
  bool speed_log_fitted{false};
  double speed_min_m_s{-1.0};           // plausible range of a dive-plane vehicle's surge
  double speed_max_m_s{5.0};
  double speed_stuck_s{10.0};           // <= 0: not checked (a live log is noisy)

  // Per FaultId. The default member initialiser and default_config() are the same table; if you
  // change period_s after construction, refresh it with default_latches(). servo_jammed,
  // servo_slow and thruster_lost take their raise count from servo_jam_s, servo_slow_s and
  // thruster_lost_s in any case (init() writes it; config() shows the count in force).
  std::array<LatchConfig, kFaultCount> latch{
      default_latches(period_s, servo_jam_s, servo_slow_s, thruster_lost_s)};
};

// What the core knows that the monitors compare against (from the previous cycle's actuator
// models and commands, and this cycle's guidance).
struct CoreObservations {
  double plane_expected_rad{0.0};      // the servo model's prediction of the angle now
  double thruster_expected_rpm{0.0};
  bool setpoint_clipped{false};        // this cycle's depth set point was clipped by the envelope
  bool command_not_finite{false};      // the previous cycle's law output was not finite
  bool altitude_needed{false};         // ALTITUDE mode: a missing echo sounder is a fault
};

struct HealthReport {
  FaultSet active{0};
  FaultSet raised{0};    // this cycle
  FaultSet cleared{0};   // this cycle
  // The validated measurements the core may use this cycle (NaN-free: *_valid says whether; an
  // invalid one holds the last valid value, 0 before the first).
  // depth_valid: a frame within sensor_stale_s, finite, in [depth_min_m, depth_max_m], the latest
  // sample passed the jump gate, and none of depth_stale/out_of_range/jump/stuck is active.
  bool depth_valid{false};
  double depth_m{0.0};
  double depth_rate_m_s{0.0};          // low-passed; held while the depth is invalid
  bool attitude_valid{false};          // likewise: fresh, finite pitch and q, the pitch passed
                                       // its gate, attitude_stale/jump/stuck not active
  // altitude_valid: the down beam's range while it is usable (fresh, lock, finite, >= 0), else the
  // beam ahead's range r cos(beam angle + pitch) while that one is usable and the attitude valid
  // with |beam angle + pitch| < 80 deg; else invalid (altitude_m holds).
  bool altitude_valid{false};
  double altitude_m{0.0};
  // The seabed where the beam ahead meets it, while that beam is usable and the attitude and depth
  // valid with |beam angle + pitch| < 80 deg: depth z + r cos(angle + pitch), r sin(angle + pitch)
  // ahead of the vehicle (the min-altitude guard's preview). Invalid otherwise, nothing held.
  bool ahead_seabed_valid{false};
  double ahead_seabed_depth_m{0.0};
  double ahead_seabed_distance_m{0.0};
  bool speed_valid{false};             // a fitted speed log, fresh, plausible, speed_invalid not active
  double speed_m_s{0.0};               // held while invalid, 0 before the first
};

class HealthMonitor {
 public:
  /// The defaults: the same as HealthConfig{} (latch reasons in default_latches()).
  [[nodiscard]] static HealthConfig default_config() noexcept;

  /// Depth is (p - surface_pressure) / (density g). Resets every monitor, filter and latch.
  void init(const HealthConfig& config, double water_density_kg_m3, double surface_pressure_pa,
            double gravity_m_s2) noexcept;

  const HealthReport& update(const autopilot::Inputs& in, const CoreObservations& obs) noexcept;

  [[nodiscard]] const HealthReport& report() const noexcept { return report_; }
  [[nodiscard]] const FaultLatch& latch(FaultId f) const noexcept { return latches_[static_cast<std::size_t>(f)]; }
  [[nodiscard]] const HealthConfig& config() const noexcept { return config_; }

  /// The longest overrun window the fixed ring holds (10 s at 50 Hz); longer configs are cut.
  static constexpr std::size_t kMaxOverrunWindow = 500;

 private:
  void judge(FaultId f, bool bad, double time_s) noexcept;
  void update_depth(const autopilot::Inputs& in) noexcept;
  void update_attitude(const autopilot::Inputs& in) noexcept;
  void update_actuators(const autopilot::Inputs& in, const CoreObservations& obs) noexcept;
  void update_altitude(const autopilot::Inputs& in, const CoreObservations& obs) noexcept;
  void update_speed(const autopilot::Inputs& in) noexcept;
  void update_links(const autopilot::Inputs& in) noexcept;
  void update_envelope(const autopilot::Inputs& in) noexcept;
  [[nodiscard]] bool active(FaultId f) const noexcept { return latch(f).active(); }

  HealthConfig config_{};
  std::array<FaultLatch, kFaultCount> latches_{};
  HealthReport report_{};

  double rho_g_{1025.0 * 9.80665};
  double surface_pressure_pa_{101325.0};

  // Depth: SignalMonitor for stale/range/NaN/stuck, JumpGate for the rate check (see jump_gate.hpp).
  SignalMonitor depth_signal_{SignalLimits{}};
  JumpGate depth_gate_{0.0, 0.0};
  double depth_last_stamp_s_{-1.0};
  bool depth_rejected_{false};       // the latest sample failed the jump gate
  std::uint32_t pressure_errors_{0};
  // Depth rate: low-pass of the difference of valid samples.
  bool rate_have_sample_{false};
  double rate_prev_depth_m_{0.0};
  double rate_prev_stamp_s_{0.0};

  // Attitude: pitch (stale, NaN; jump through the gate) and q (NaN, stuck).
  SignalMonitor pitch_signal_{SignalLimits{}};
  SignalMonitor rate_signal_{SignalLimits{}};
  JumpGate pitch_gate_{0.0, 0.0};
  double attitude_last_stamp_s_{-1.0};
  bool pitch_rejected_{false};
  std::uint32_t attitude_errors_{0};

  // Actuators.
  SignalMonitor servo_signal_{SignalLimits{}};
  SignalMonitor thruster_signal_{SignalLimits{}};
  SignalMonitor speed_signal_{SignalLimits{}};
  std::uint32_t speed_log_errors_{0};
  bool servo_have_previous_{false};
  double servo_previous_rad_{0.0};

  // Cycle overruns: per-cycle increases over the last `window` cycles.
  std::array<std::uint8_t, kMaxOverrunWindow> overrun_ring_{};
  std::size_t overrun_window_{1};
  std::size_t overrun_pos_{0};
  std::uint32_t overrun_sum_{0};
  std::uint32_t overruns_seen_{0};
};

}  // namespace divepilot::safety
