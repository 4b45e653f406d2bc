#pragma once
// The vehicle side of divepilot-bench's whole-core rows (autopilot.*, flight_cycle.*): a small
// benchmark-side driver, because the test rigs that do the same (tests/unit/autopilot/
// autopilot_bench.hpp, tests/unit/app/flight_rig.hpp + scripted_devices.hpp) are test headers, not
// a library.
//
//   Vehicle          the linear dive-plane model of Cristi1990 in SI units (exact ZOH discretisation
//                    at 50 Hz), a stern-plane servo and a thruster shaft with the same first-order
//                    models the core predicts them with, and deterministic sensor noise (so the
//                    health monitor's stuck-sensor checks stay on, as on a vehicle);
//   InputsDriver     turns the vehicle into autopilot::Inputs the way the app's input mapping does
//                    (pressure, attitude, servo and thruster feedback, the speed log, both echo sounders with
//                    bottom lock, mission set points at 10 Hz, 1 Hz heartbeats of every node, and
//                    the mission computer's ARM then DEPTH requests);
//   BusDevices       the same vehicle as CAN nodes on a hal::memory bus: answers each SYNC with
//                    the seven sensor/feedback frames (the set points every 5th SYNC, heartbeats every
//                    50th, a mode request when one is pending) and decodes the autopilot's frames
//                    with the HAL's device-side receivers, the servo and thruster following the
//                    commands they receive;
//   CycleRig         a FlightCycle on that bus with a LockstepClock, single-threaded the way
//                    divepilot-sim --bus memory runs it.
// The mission: DEPTH mode after ARM, set point 20 m for 200 s, then 40 m for 200 s, and so on,
// over a 80 m deep seabed, with the command generator (guidance) shaping the set point.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "app/cycle_record.hpp"
#include "app/flight_cycle.hpp"
#include "app/flight_timing.hpp"
#include "autopilot/autopilot.hpp"
#include "autopilot/autopilot_config.hpp"
#include "cycle/autopilot_io.hpp"
#include "control/actuator_model/stern_plane_servo.hpp"
#include "control/actuator_model/thruster_shaft.hpp"
#include "control/observer/luenberger_observer.hpp"
#include "divepilot/hal/autopilot_mode.hpp"
#include "divepilot/hal/can_port.hpp"
#include "divepilot/hal/device_data.hpp"
#include "divepilot/hal/drivers/attitude_sensor.hpp"
#include "divepilot/hal/drivers/autopilot_reports.hpp"
#include "divepilot/hal/drivers/echo_sounder.hpp"
#include "divepilot/hal/drivers/speed_log.hpp"
#include "divepilot/hal/drivers/mission_link.hpp"
#include "divepilot/hal/drivers/node_monitor.hpp"
#include "divepilot/hal/drivers/pressure_sensor.hpp"
#include "divepilot/hal/drivers/stern_plane_servo.hpp"
#include "divepilot/hal/drivers/sync_producer.hpp"
#include "divepilot/hal/drivers/thruster.hpp"
#include "divepilot/hal/memory/lockstep_clock.hpp"
#include "divepilot/hal/memory/memory_bus.hpp"
#include "divepilot/hal/memory/memory_can_port.hpp"
#include "autopilot/law_table.hpp"
#include "model/dive_plane_model.hpp"
#include "model/heave_pitch_model.hpp"

namespace divepilot::bench {

inline constexpr double kFoot = 0.3048;
inline constexpr double kCyclePeriod = 0.02;
inline constexpr double kSeabedDepth = 80.0;     // m
inline constexpr double kEchoAheadBeamRad = 0.5235987755982988;  // 30 deg, the configuration's default
inline constexpr long kSetpointHold = 10000;     // cycles (200 s) per set point
inline constexpr double kCruiseRpm = 1200.0;
inline constexpr double kSurfacePa = 101325.0;
inline constexpr double kRhoG = 1025.0 * 9.80665;

// REMUS 100 at 1.54 m/s, for the laws that fly on the 4-state estimate (the laws of the redefined
// output, which design on it): its Jacobian on [w, q, theta, z] (divepilot-design --vehicle
// sil/vehicles/remus100.toml --speed 1.54 --emit-config, 5 decimals) and its reduced pitch model.
inline model::HeavePitchModel remus100_heave_pitch() {
  model::HeavePitchModel m;
  m.a << -1.13918, 0.60431, 0.01324, 0.0, 4.76480, -0.50376, -0.70556, 0.0, 0.0, 1.0, 0.0, 0.0, 0.99853, 0.0,
      -1.54227, 0.0;
  m.b << -0.29730, -1.68206, 0.0, 0.0;
  m.speed_m_s = 1.54;
  m.min_speed_m_s = 1.31;
  m.max_speed_m_s = 1.77;
  return m;
}

// Cristi1990's nominal model in SI (U0 = 6 ft/s), the example configuration's law gains and
// actuator models (firmware/app/config/example_autopilot.toml), guidance on, health defaults
// (REMUS 100's models above for the laws on the 4-state estimate).
inline autopilot::AutopilotConfig vehicle_config(autopilot::Law law) {
  autopilot::AutopilotConfig c;
  if (autopilot::law_entry(law).needs_heave_pitch_state) {
    c.heave_pitch_model = remus100_heave_pitch();
    c.model = model::DivePlaneModel{0.36975, 0.70353, -1.75094, 1.54};
    // As sil/scenarios/chockalingam-servo.autopilot.toml flies them: the plane filter, and
    // inverse_servo's servocompensator on (its 6-state gain in every step).
    c.params<control::InverseServoLaw>().plane_filter_s = 0.1;
    c.params<control::InverseServoLaw>().depth.servo_omega_rad_s = 0.657;
    c.params<control::InverseServoLaw>().depth.servo_weight = 0.003;
    c.params<control::IntegralSmcLaw>().plane_filter_s = 0.1;
  }
  c.cycle_period_s = kCyclePeriod;
  c.law = law;
  if (!autopilot::law_entry(law).needs_heave_pitch_state) c.model = model::DivePlaneModel{0.7, 0.03, -0.035, 6.0 * kFoot};
  c.params<control::SmcLaw>() = {{0.0, -0.25, -0.27}, control::SlidingModeGains{4.0, 0.4, 0.4}};
  // The smc law with the three options REMUS flies it with (sil/scenarios/remus100-default): the
  // reference feedforward, the depth integral on the surface (a pole below the surface's) and the
  // plane filter; the per-step cost of the published law is no more than this.
  c.params<control::SmcLaw>().gains.reference_feedforward = 1.0;
  c.params<control::SmcLaw>().gains.plane_filter_s = 0.2;
  c.params<control::SmcLaw>().integral_pole_per_s = -0.1;
  // PID cascade on this model (metres): inner pitch loop at 0.3 rad/s ((0.3^2 - a2) / |b|), the
  // depth loop 5x slower (2 * 0.06 / U0, 0.06^2 / U0); only for timing, not a tuned design.
  c.params<control::PidCascadeLaw>().depth = {0.0656, 0.00197, 0.0};
  c.params<control::PidCascadeLaw>().pitch = {1.714, 0.05, 0.0};
  c.stern_plane = control::SternPlaneServoParams{0.4, 0.35, 0.1, 1.0, 0.0};
  c.thruster = control::ThrusterShaftParams{0.5, 1.0, 0.0, 1500.0};
  c.guidance.enabled = true;
  c.guidance.lambda_rad_s = 0.3;
  c.guidance.max_depth_rate_m_s = 0.5;
  c.start.mode = autopilot::Mode::idle;  // the mission computer arms, then asks for DEPTH
  c.start.cruise_rpm = kCruiseRpm;
  c.envelope.max_depth_m = 100.0;
  return c;
}

[[nodiscard]] inline double setpoint_depth(long cycle) { return ((cycle / kSetpointHold) % 2) ? 40.0 : 20.0; }

struct Vehicle {
  explicit Vehicle(const autopilot::AutopilotConfig& c)
      : m{c.model}, servo{c.stern_plane, c.cycle_period_s}, shaft{c.thruster, c.cycle_period_s} {
    control::ObserverDesign od;
    (void)control::design_observer(m, control::MeasuredChannels{}, {-4.5, -4.75, -4.95}, c.cycle_period_s, od);
    ad = od.ad;
    bd = od.bd;
    x = model::StateVector(0.0, 0.0, 2.0);  // level at 2 m
    four_state = c.heave_pitch_model.b.any();
    hp = c.heave_pitch_model;
    x4 << 0.0, 0.0, 0.0, 2.0;
  }

  // One cycle: the servo and the shaft move towards the commands, the vehicle flies the new angle
  // (the 4-state model by RK4 in 4 sub-steps where the configuration has one).
  void advance(double plane_cmd_rad, double rpm_cmd) noexcept {
    plane_rad = servo.step(plane_cmd_rad);
    rpm = shaft.step(rpm_cmd);
    if (!four_state) {
      x = ad * x + bd * plane_rad;
      return;
    }
    const double h = kCyclePeriod / 4.0;
    const auto f = [&](const model::HeavePitchVector& s) -> model::HeavePitchVector { return hp.a * s + hp.b * plane_rad; };
    for (int i = 0; i < 4; ++i) {
      const model::HeavePitchVector k1 = f(x4), k2 = f(x4 + 0.5 * h * k1), k3 = f(x4 + 0.5 * h * k2), k4 = f(x4 + h * k3);
      x4 += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    x = model::StateVector(x4(model::kHpPitchRate), x4(model::kHpPitch), x4(model::kHpDepth));
  }

  // Uniform in [-1, 1), deterministic (an LCG), so two runs fly the same trajectory.
  double noise() noexcept {
    noise_state = noise_state * 1664525U + 1013904223U;
    return static_cast<double>(noise_state >> 8U) * (2.0 / 16777216.0) - 1.0;
  }
  double pressure_pa() noexcept { return kSurfacePa + kRhoG * x(2) + 20.0 * noise(); }  // +-2 mm
  double pitch_rad() noexcept { return x(1) + 2e-4 * noise(); }
  double pitch_rate_rad_s() noexcept { return x(0) + 2e-4 * noise(); }
  [[nodiscard]] double altitude_m() const noexcept { return kSeabedDepth - x(2); }
  // The sounder ahead's range over the flat seabed (its beam points down by cos(angle + pitch)).
  [[nodiscard]] double range_ahead_m() const noexcept { return altitude_m() / std::cos(kEchoAheadBeamRad + x(1)); }

  model::DivePlaneModel m;
  model::StateMatrix ad;
  model::StateVector bd;
  model::StateVector x;
  bool four_state{false};
  model::HeavePitchModel hp{};
  model::HeavePitchVector x4{model::HeavePitchVector::Zero()};
  control::SternPlaneServo servo;
  control::ThrusterShaft shaft;
  double plane_rad{0.0};
  double rpm{0.0};
  std::uint32_t noise_state{12345U};
};

// The mission computer's side of the mode handshake: ARM once the core is disarmed in IDLE, DEPTH
// once it is ARMED; nothing once it flies DEPTH.
[[nodiscard]] inline autopilot::ModeRequest next_request(autopilot::Mode m) noexcept {
  if (m == autopilot::Mode::idle) return autopilot::ModeRequest::arm;
  if (m == autopilot::Mode::armed) return autopilot::ModeRequest::depth;
  return autopilot::ModeRequest::none;
}

// Autopilot::step fed directly: what the app's input mapping would hand over from the bus.
class InputsDriver {
 public:
  explicit InputsDriver(const autopilot::AutopilotConfig& c) : v_{c} {}

  autopilot::Inputs next(long k) noexcept {
    const double t = static_cast<double>(k) * kCyclePeriod;
    autopilot::Inputs in;
    in.time_s = t;
    in.cycle = static_cast<std::uint32_t>(k);
    in.pressure = {v_.pressure_pa(), 12.0, t};
    in.attitude = {v_.pitch_rad(), v_.pitch_rate_rad_s(), t};
    in.servo = {v_.plane_rad, t};
    in.thruster = {v_.rpm, t};
    in.echo_down = {v_.altitude_m(), 90.0, t};
    in.echo_ahead = {v_.range_ahead_m(), 85.0, t};
    in.speed_log = {1.5, t};
    const long setpoint_k = k - k % 5;  // 10 Hz
    in.setpoint = {setpoint_depth(setpoint_k), 0.0, 1.5, static_cast<double>(setpoint_k) * kCyclePeriod};
    const autopilot::ModeRequest wanted = next_request(mode_);
    if (wanted != autopilot::ModeRequest::none && wanted != request_) {
      request_ = wanted;
      request_stamp_ = t;
    }
    in.mode_request = {request_, 0.0, request_stamp_};
    const double beat = static_cast<double>(k - k % 50) * kCyclePeriod;  // 1 Hz
    for (auto& n : in.nodes) n = {beat, 5, 0, -1.0};
    return in;
  }

  void apply(const autopilot::Outputs& out) noexcept {
    mode_ = out.mode;
    v_.advance(out.plane_cmd_rad, out.thruster_cmd_rpm);
  }

  [[nodiscard]] const Vehicle& vehicle() const noexcept { return v_; }

 private:
  Vehicle v_;
  autopilot::Mode mode_{autopilot::Mode::boot};
  autopilot::ModeRequest request_{autopilot::ModeRequest::none};
  double request_stamp_{-1.0};
};

// The vehicle's CAN nodes. Plain values throughout, so a copy taken before some cycles replays them
// exactly when handed the same frames (divepilot-bench's flight_cycle.devices row).
struct BusDevices {
  explicit BusDevices(const autopilot::AutopilotConfig& c) : v{c} {}

  template <typename Sender, typename Value>
  static void put(hal::CanPort& port, Sender& tx, const Value& value) noexcept {
    hal::CanFrame f{};
    if (tx.encode(value, f).ok()) (void)port.send(f);
  }

  void answer_sync(hal::CanPort& port) noexcept {
    if (syncs > 0U) v.advance(servo_commands.latest().angle_rad, thruster_commands.latest().speed_rpm);
    ++syncs;
    if (pending != hal::ModeRequestCode::kNone) {
      put(port, mode_tx, hal::MissionModeRequest{{}, pending, 0.0});
      pending = hal::ModeRequestCode::kNone;
    }
    if ((syncs - 1U) % 5U == 0U) {
      put(port, setpoint_tx, hal::MissionSetpoints{{}, setpoint_depth(static_cast<long>(syncs - 1U)), 0.0, 1.5});
    }
    if ((syncs - 1U) % 50U == 0U) {
      for (const hal::can::Node node : hal::drivers::NodeMonitor::kWatched) {
        (void)port.send(hal::drivers::heartbeat_frame(node, hal::drivers::NmtState::kOperational));
      }
    }
    put(port, pressure_tx, hal::PressureReading{{}, v.pressure_pa(), 12.0, 0});
    put(port, attitude_tx, hal::AttitudeReading{{}, v.pitch_rate_rad_s(), v.pitch_rad(), 0.0, 0});
    put(port, servo_tx, hal::SternServoFeedback{{}, v.plane_rad, 1.25, 0});
    put(port, thruster_tx, hal::ThrusterFeedback{{}, v.rpm, 7.5, 0});
    put(port, echo_down_tx, hal::EchoSounderReading{{}, v.altitude_m(), 90.0, 0});
    put(port, echo_ahead_tx, hal::EchoSounderReading{{}, v.range_ahead_m(), 85.0, 0});
    put(port, speed_log_tx, hal::SpeedLogReading{{}, 1.5, 0});
  }

  /// One frame from the autopilot: SYNC is answered at once, everything else decoded.
  void handle(hal::CanPort& port, const hal::CanFrame& in) noexcept {
    if (hal::drivers::sync_counter(in)) {
      answer_sync(port);
    } else if (servo_commands.handle(in) != hal::drivers::FrameStatus::kNotMine) {
    } else if (thruster_commands.handle(in) != hal::drivers::FrameStatus::kNotMine) {
    } else if (status.handle(in) != hal::drivers::FrameStatus::kNotMine) {
    } else if (health.handle(in) != hal::drivers::FrameStatus::kNotMine) {
    } else if (emergency.handle(in) != hal::drivers::FrameStatus::kNotMine) {
    } else {
      ++other_frames;  // the autopilot's heartbeat
    }
  }

  /// Reads everything queued on `port`, answering each SYNC at once; with a trace, also appends
  /// every frame read to it (only outside the timed batches).
  void service(hal::CanPort& port) noexcept {
    hal::CanFrame in{};
    while (port.receive(in, hal::Nanoseconds{0}) == hal::ReceiveStatus::kFrame) {
      if (trace != nullptr) trace->push_back(in);
      handle(port, in);
    }
  }

  Vehicle v;
  hal::ModeRequestCode pending{hal::ModeRequestCode::kNone};
  std::uint32_t syncs{0};
  std::uint32_t other_frames{0};
  std::vector<hal::CanFrame>* trace{nullptr};

  hal::drivers::PressureSensorDevice pressure_tx;
  hal::drivers::AttitudeSensorDevice attitude_tx;
  hal::drivers::SternPlaneServoDevice servo_tx;
  hal::drivers::ThrusterDevice thruster_tx;
  hal::drivers::DownEchoSounderDevice echo_down_tx;
  hal::drivers::AheadEchoSounderDevice echo_ahead_tx;
  hal::drivers::SpeedLogDevice speed_log_tx;
  hal::drivers::MissionSetpointSender setpoint_tx;
  hal::drivers::MissionModeSender mode_tx;
  hal::drivers::SternPlaneServoCommandReceiver servo_commands;
  hal::drivers::ThrusterCommandReceiver thruster_commands;
  hal::drivers::AutopilotStatusReceiver status;
  hal::drivers::AutopilotHealthReceiver health;
  hal::drivers::AutopilotEmergencyReceiver emergency;
};

inline app::FlightTiming lockstep_timing() {
  app::FlightTiming t;
  t.lockstep = true;
  // Single thread: every device has answered before finish(); a silent one would cost this much
  // wall time per cycle (and be counted: the rows check that no cycle missed a frame).
  t.lockstep_wait = std::chrono::milliseconds{1};
  return t;
}

// FlightCycle + Autopilot on the memory bus with the vehicle's nodes on a second port.
struct CycleRig {
  explicit CycleRig(autopilot::Law law)
      : config{vehicle_config(law)}, ap_port{bus, clock, filters}, device_port{bus, clock, everything}, devices{config} {
    ok = autopilot.init(config).ok() && ap_port.attached() && device_port.attached();
    if (ok) cycle = std::make_unique<app::FlightCycle>(ap_port, clock, autopilot, lockstep_timing(), ring.get());
  }
  CycleRig(const CycleRig&) = delete;
  CycleRig& operator=(const CycleRig&) = delete;

  // One cycle the way divepilot-sim --bus memory runs it: SYNC out, the devices answer, the
  // autopilot collects, steps and sends, the devices read the commands.
  void step() noexcept {
    cycle->begin();
    devices.service(device_port);
    (void)cycle->finish();
    devices.service(device_port);
  }

  [[nodiscard]] autopilot::Mode mode() const noexcept { return cycle->last_outputs().mode; }

  /// Out of BOOT, ARM, DEPTH, as the mission computer does; true when flying DEPTH.
  bool bring_up(int max_cycles = 500) {
    for (int k = 0; k < max_cycles && mode() != autopilot::Mode::depth; ++k) {
      const autopilot::ModeRequest r = next_request(mode());
      if (r == autopilot::ModeRequest::arm) devices.pending = hal::ModeRequestCode::kArm;
      if (r == autopilot::ModeRequest::depth) devices.pending = hal::ModeRequestCode::kDepth;
      step();
    }
    return mode() == autopilot::Mode::depth;
  }

  /// Pops every logged record (what the logging thread does): counts the cycles that were not in
  /// DEPTH, had a fault or missed a device frame, and keeps the range of depths flown.
  long drain_log() noexcept {
    long bad = 0;
    app::CycleRecord r{};
    while (ring->pop(r)) {
      if (r.mode != static_cast<std::uint8_t>(autopilot::Mode::depth) || r.faults != 0U || r.missing_mask != 0U) ++bad;
      depth_min_m = std::min(depth_min_m, r.depth_m);
      depth_max_m = std::max(depth_max_m, r.depth_m);
    }
    return bad;
  }

  autopilot::AutopilotConfig config;
  hal::memory::LockstepClock clock;
  hal::memory::MemoryBus bus;
  static constexpr auto filters = app::FlightCycle::can_filters();
  static constexpr std::array<hal::CanFilter, 1> everything{{{0, 0}}};
  hal::memory::MemoryCanPort ap_port;
  hal::memory::MemoryCanPort device_port;
  BusDevices devices;
  autopilot::Autopilot autopilot;
  std::unique_ptr<app::LogRing> ring = std::make_unique<app::LogRing>();
  std::unique_ptr<app::FlightCycle> cycle;
  bool ok{false};
  double depth_min_m{1e9};
  double depth_max_m{-1e9};
};

}  // namespace divepilot::bench
