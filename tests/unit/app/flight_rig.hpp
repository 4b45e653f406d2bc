#pragma once
// FlightCycle on the memory bus in one thread, the way divepilot-sim --bus memory runs it:
// begin() sends SYNC, the scripted devices answer on their own port, finish() collects, steps and
// sends; the devices then read the commands.
//
// Modes: the core starts in BOOT and leaves it for the configured start mode once it is ready;
// from IDLE a mission mode needs ARM first. leave_boot(), request() and fly_mode() script that the
// way a mission computer does, so a test states "after arm and depth the vehicle is in DEPTH".

#include <array>
#include <chrono>
#include <memory>

#include "cycle/mode.hpp"
#include "divepilot/hal/autopilot_mode.hpp"
#include "app/cycle_record.hpp"
#include "app/flight_cycle.hpp"
#include "autopilot/autopilot.hpp"
#include "divepilot/hal/clock.hpp"
#include "divepilot/hal/memory/lockstep_clock.hpp"
#include "divepilot/hal/memory/memory_bus.hpp"
#include "divepilot/hal/memory/memory_can_port.hpp"
#include "scripted_devices.hpp"

namespace divepilot::test {

inline constexpr double kFoot = 0.3048;

// Cristi1990's nominal law in SI, flying from the start (depth mode, 500 rpm), ideal servo.
inline autopilot::AutopilotConfig flying_config() {
  autopilot::AutopilotConfig c;
  c.cycle_period_s = 0.02;
  c.model = model::DivePlaneModel{0.7, 0.03, -0.035, 6.0 * kFoot};
  c.params<control::SmcLaw>().gains = control::SlidingModeGains{4.0, 0.4, 0.4};
  c.stern_plane = control::SternPlaneServoParams{0.4, 0.0, 0.0, 1.0, 0.0};
  c.start.mode = autopilot::Mode::depth;
  c.start.depth_setpoint_m = 20.0;
  c.start.cruise_rpm = 500.0;
  // The scripted devices send constant, noiseless values: a stuck-value check would be right to
  // fire after 10 s, so the rig turns it off (the monitors' own tests cover it).
  c.health.depth_stuck_s = 0.0;
  c.health.attitude_stuck_s = 0.0;
  return c;
}

inline app::FlightTiming lockstep_timing() {
  app::FlightTiming t;
  t.lockstep = true;
  // Single thread: whoever answers has answered before finish(); a silent device costs this much
  // wall time per cycle.
  t.lockstep_wait = std::chrono::milliseconds{1};
  return t;
}

struct FlightRig {
  explicit FlightRig(hal::Clock& clk, app::FlightTiming timing = lockstep_timing(),
                     autopilot::AutopilotConfig config = flying_config())
      : clock{clk}, ap_port{bus, clock, filters}, device_port{bus, clock, everything} {
    const bool designed = autopilot.init(config).ok();
    (void)designed;
    ok = designed && ap_port.attached() && device_port.attached();
    cycle = std::make_unique<app::FlightCycle>(ap_port, clock, autopilot, timing, ring.get());
  }

  const app::CycleRecord& step() {
    cycle->begin();
    devices.service(device_port);
    const app::CycleRecord& r = cycle->finish();
    devices.service(device_port);
    return r;
  }

  [[nodiscard]] autopilot::Mode mode() const { return cycle->last_outputs().mode; }

  /// Cycles until the core has left BOOT (at most max_cycles); the mode it is in then.
  autopilot::Mode leave_boot(int max_cycles = 50) {
    for (int k = 0; k < max_cycles && (cycle->statistics().cycles == 0 || mode() == autopilot::Mode::boot); ++k) {
      (void)step();
    }
    return mode();
  }

  /// One MISSION_MODE frame with the next SYNC answer, then that cycle.
  const app::CycleRecord& request(hal::ModeRequestCode code, double pitch_rad = 0.0) {
    devices.request(code, pitch_rad);
    return step();
  }

  /// Out of BOOT, then, as a mission computer does: ARM when disarmed, then `code` once armed
  /// (nothing when already there). True when the mode is `expect` afterwards.
  bool fly_mode(hal::ModeRequestCode code, autopilot::Mode expect, double pitch_rad = 0.0) {
    (void)leave_boot();
    if (mode() == autopilot::Mode::idle) (void)request(hal::ModeRequestCode::kArm);
    if (mode() != expect) (void)request(code, pitch_rad);
    return mode() == expect;
  }

  hal::Clock& clock;
  hal::memory::MemoryBus bus;
  static constexpr auto filters = app::FlightCycle::can_filters();
  static constexpr std::array<hal::CanFilter, 1> everything{{{0, 0}}};
  hal::memory::MemoryCanPort ap_port;
  hal::memory::MemoryCanPort device_port;
  ScriptedDevices devices;
  autopilot::Autopilot autopilot;
  std::unique_ptr<app::LogRing> ring = std::make_unique<app::LogRing>();
  std::unique_ptr<app::FlightCycle> cycle;
  bool ok{false};
};

}  // namespace divepilot::test
