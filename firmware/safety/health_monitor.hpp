#pragma once
// Health monitoring (issue 7, item 3): every cycle, every input is judged (staleness, frame
// errors, range, NaN/Inf, jumps, stuck values), every watched node (heartbeat timeout, NMT state,
// EMCY), the actuators against the core's actuator models (jammed or slow plane, lost thruster),
// the bus, cycle overruns and the envelope (max depth now or predicted from the depth rate, min
// altitude). Each fault goes through its own FaultLatch (raise after N bad cycles, clear after M
// good ones), so each has a counter, a first-seen time and hysteresis.
//
// The monitor only reports; the failsafe policy (safety/failsafe_policy.hpp) decides what to do.
// No heap, no exceptions, bounded time (a fixed number of monitors).

#include <array>
#include <cstdint>

#include "autopilot/autopilot_io.hpp"
#include "safety/fault_id.hpp"
#include "safety/fault_latch.hpp"
#include "safety/signal_monitor.hpp"

namespace divepilot::safety {

// Hysteresis of one fault: raised after `raise_cycles` consecutive bad cycles, cleared after
// `clear_cycles` consecutive good ones.
struct LatchConfig {
  std::uint16_t raise_cycles{1};
  std::uint16_t clear_cycles{25};
};

struct HealthConfig {
  double period_s{0.02};
  double sensor_stale_s{0.1};           // 5 cycles at 50 Hz (every sensor answers every SYNC)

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

  std::array<LatchConfig, kFaultCount> latch{};  // per FaultId; defaults set by the constructor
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
  // The validated measurements the core may use this cycle (NaN-free: *_valid says whether).
  bool depth_valid{false};
  double depth_m{0.0};
  double depth_rate_m_s{0.0};
  bool attitude_valid{false};
  bool altitude_valid{false};
  double altitude_m{0.0};              // from the echo sounder with lock (forward first)
};

class HealthMonitor {
 public:
  /// Defaults for every latch that the config leaves at its default (see health_monitor.cpp).
  [[nodiscard]] static HealthConfig default_config() noexcept;

  void init(const HealthConfig& config, double water_density_kg_m3, double surface_pressure_pa,
            double gravity_m_s2) noexcept;

  const HealthReport& update(const autopilot::Inputs& in, const CoreObservations& obs) noexcept;

  [[nodiscard]] const HealthReport& report() const noexcept { return report_; }
  [[nodiscard]] const FaultLatch& latch(FaultId f) const noexcept { return latches_[static_cast<std::size_t>(f)]; }
  [[nodiscard]] const HealthConfig& config() const noexcept { return config_; }

 private:
  HealthConfig config_{};
  std::array<FaultLatch, kFaultCount> latches_{};
  HealthReport report_{};
  // Implementation state (monitors, previous counts, filters) is the implementer's.
};

}  // namespace divepilot::safety
