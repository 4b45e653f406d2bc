#pragma once
// A scripted autopilot facing divepilot-sim's device emulators on one MemoryBus, in one thread:
// the test plays the autopilot node (SYNC, collect with hal's AutopilotDevices, commands with
// their alive counters and CRCs) and checks what the emulated devices sent and did.

#include <chrono>
#include <cstdint>
#include <string>
#include <utility>

#include "devices/bus_devices.hpp"
#include "devices/lockstep_emulator.hpp"
#include "divepilot/hal/drivers/autopilot_devices.hpp"
#include "divepilot/hal/memory/lockstep_clock.hpp"
#include "divepilot/hal/memory/memory_bus.hpp"
#include "divepilot/hal/memory/memory_can_port.hpp"
#include "divepilot/hal/posix/monotonic_clock.hpp"
#include "physics/scenario.hpp"
#include "physics/simulation.hpp"
#include "remus100_fixture.hpp"

namespace divepilot::sil::test {

inline constexpr const char* kClosedLoopScenario = "scenarios/remus100-5-to-15m.toml";

struct EmulatorBench {
  explicit EmulatorBench(const std::string& scenario_rel = kClosedLoopScenario,
                         devices::DeviceSet set = devices::DeviceSet::all())
      : EmulatorBench(load_scenario(sil_path(scenario_rel)), set) {}
  // A scenario built by the test (e.g. the closed-loop one with faults added).
  explicit EmulatorBench(Scenario s, devices::DeviceSet set = devices::DeviceSet::all())
      : scenario(std::move(s)),
        sim(scenario),
        sim_filters(devices::BusDevices::filters()),
        sim_port(bus, wall, sim_filters),
        ap_filters(hal::drivers::AutopilotDevices::filters()),
        ap_port(bus, ap_clock, ap_filters),
        nodes(scenario, set),
        emulator(sim, nodes, sim_port, wall, std::chrono::milliseconds{1}) {
    nodes.sample(sim);
  }

  // The autopilot's begin(): SYNC out, collection open.
  void sync() {
    ap_port.send(ap.sync.next());
    ap.begin_cycle();
  }
  // Everything the devices sent so far, through the autopilot's drivers (never waits: the
  // lockstep clock stands still, so a deadline of "now" means "what is already there").
  void collect() {
    hal::CanFrame f{};
    while (ap_port.receive(f, ap_clock.now()) == hal::ReceiveStatus::kFrame) (void)ap.handle(f);
  }
  void send_plane(double rad) {
    hal::CanFrame f{};
    (void)ap.stern_servo.encode(hal::SternServoCommand{{}, rad}, f);
    ap_port.send(f);
  }
  void send_rpm(double rpm) {
    hal::CanFrame f{};
    (void)ap.thruster.encode(hal::ThrusterCommand{{}, rpm}, f);
    ap_port.send(f);
  }
  // One full lockstep cycle with both commands, the autopilot's clock moving one period.
  void cycle(double plane_rad, double rpm) {
    sync();
    (void)emulator.answer_sync(std::chrono::milliseconds{1});
    collect();
    send_plane(plane_rad);
    send_rpm(rpm);
    emulator.complete_cycle();
    ap_clock.advance_by(std::chrono::milliseconds{20});
  }

  Scenario scenario;
  Simulation sim;
  hal::memory::MemoryBus bus;
  hal::posix::MonotonicClock wall;
  hal::memory::LockstepClock ap_clock;
  std::array<hal::CanFilter, devices::BusDevices::kFilterCount> sim_filters;
  hal::memory::MemoryCanPort sim_port;
  std::array<hal::CanFilter, hal::drivers::AutopilotDevices::kFilterCount> ap_filters;
  hal::memory::MemoryCanPort ap_port;
  devices::BusDevices nodes;
  devices::LockstepEmulator emulator;
  hal::drivers::AutopilotDevices ap;
};

}  // namespace divepilot::sil::test
