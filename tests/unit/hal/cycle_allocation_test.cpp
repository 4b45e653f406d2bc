#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>

#include "divepilot/hal/drivers/autopilot_devices.hpp"
#include "divepilot/hal/memory/lockstep_clock.hpp"
#include "divepilot/hal/memory/memory_bus.hpp"
#include "divepilot/hal/memory/memory_can_port.hpp"

#include "allocation_scope.hpp"

#include <CppUTest/TestHarness.h>

// The HAL's part of the cycle (SYNC, collecting and decoding the sensor frames, encoding and sending
// the commands and the status) in lockstep on the memory bus, with a simulated device set answering
// each SYNC like divepilot-sim will; every operator new in between is counted and must be zero.

using namespace divepilot::hal;
using namespace divepilot::hal::drivers;
using namespace std::chrono_literals;

namespace {

// The devices' side of the bus, as the simulator will be: answers SYNC with this cycle's frames.
struct SimulatedDevices {
  PressureSensorDevice pressure;
  AttitudeSensorDevice attitude;
  SternPlaneServoDevice servo;
  ThrusterDevice thruster;
  DownEchoSounderDevice echo_down;
  AheadEchoSounderDevice echo_ahead;
  SpeedLogDevice speed_log;
  SternPlaneServoCommandReceiver servo_commands;
  ThrusterCommandReceiver thruster_commands;
  AutopilotStatusReceiver status;
  std::uint32_t syncs{0};

  void answer(CanPort& port, double t_s) {
    CanFrame f{};
    CanFrame in{};
    while (port.receive(in, Nanoseconds{0}) == ReceiveStatus::kFrame) {
      if (sync_counter(in)) {
        ++syncs;
        const double servo_angle = servo_commands.has_value() ? servo_commands.latest().angle_rad : 0.0;
        (void)pressure.encode({{}, 101'325.0 + 10'000.0 * t_s, 12.0, 0}, f), (void)port.send(f);
        (void)attitude.encode({{}, 0.01, 0.1 * t_s, 0.0, 0}, f), (void)port.send(f);
        (void)servo.encode({{}, servo_angle, 1.5, 0}, f), (void)port.send(f);
        (void)thruster.encode({{}, 1200.0, 8.0, 0}, f), (void)port.send(f);
        (void)echo_down.encode({{}, 20.0 - t_s, 90.0, 0}, f), (void)port.send(f);
        (void)echo_ahead.encode({{}, 21.0 - t_s, 85.0, 0}, f), (void)port.send(f);
        (void)speed_log.encode({{}, 1.5, 0}, f), (void)port.send(f);
      } else {
        (void)servo_commands.handle(in);
        (void)thruster_commands.handle(in);
        (void)status.handle(in);
      }
    }
  }
};

}  // namespace

TEST_GROUP(CycleOnMemoryBus){};

TEST(CycleOnMemoryBus, LockstepCyclesAllocateNothingAndEveryFramePasses) {
  memory::LockstepClock clock;
  memory::MemoryBus bus;
  AutopilotDevices ap;
  const auto filters = AutopilotDevices::filters();
  memory::MemoryCanPort ap_port{bus, clock, filters};
  const std::array<CanFilter, 1> everything{{{0, 0}}};
  memory::MemoryCanPort sim_port{bus, clock, everything};
  SimulatedDevices sim;
  constexpr Nanoseconds kPeriod = 20ms;
  constexpr int kCycles = 300;  // > 16 and > 240: both counters wrap

  divepilot::test::AllocationScope allocations;
  int complete_cycles = 0;
  for (int k = 0; k < kCycles; ++k) {
    const Nanoseconds start = kPeriod * k;
    clock.sleep_until(start);
    (void)ap_port.send(ap.sync.next());
    ap.begin_cycle();
    sim.answer(sim_port, static_cast<double>(k) * 0.02);  // single process: the sim runs in between
    CanFrame f{};
    while (!ap.cycle_complete() && ap_port.receive(f, start + kPeriod / 2) == ReceiveStatus::kFrame) {
      (void)ap.handle(f);
    }
    if (ap.cycle_complete()) ++complete_cycles;
    (void)ap.stern_servo.encode({{}, 0.1 * ap.attitude.latest().pitch_rad}, f), (void)ap_port.send(f);
    (void)ap.thruster.encode({{}, 1200.0}, f), (void)ap_port.send(f);
    (void)ap.mission.encode({{}, AutopilotMode::kDepth, 0, static_cast<std::uint8_t>(k), 1.0, ap.attitude.latest().pitch_rad, 20.0}, f);
    (void)ap_port.send(f);
    sim.answer(sim_port, 0);
  }
  allocations.stop();

  UNSIGNED_LONGS_EQUAL(0, allocations.count());
  LONGS_EQUAL(kCycles, complete_cycles);
  UNSIGNED_LONGS_EQUAL(kCycles, sim.syncs);
  UNSIGNED_LONGS_EQUAL(kCycles, ap.pressure.statistics().valid);
  UNSIGNED_LONGS_EQUAL(kCycles, ap.echo_ahead.statistics().valid);
  UNSIGNED_LONGS_EQUAL(kCycles, sim.servo_commands.statistics().valid);
  UNSIGNED_LONGS_EQUAL(0, sim.servo_commands.statistics().rejected());
  UNSIGNED_LONGS_EQUAL(kCycles, sim.thruster_commands.statistics().valid);
  UNSIGNED_LONGS_EQUAL(kCycles, sim.status.statistics().valid);
  CHECK(ap.pressure.latest().stamp == kPeriod * (kCycles - 1));  // stamped in simulated time
  UNSIGNED_LONGS_EQUAL(0, ap_port.statistics().rx_overflow);
}

// The counter proves itself: a cycle path that allocated would be caught.
TEST(CycleOnMemoryBus, TheAllocationCounterSeesAnAllocation) {
  divepilot::test::AllocationScope allocations;
  auto* p = new int(3);
  delete p;
  allocations.stop();
  UNSIGNED_LONGS_EQUAL(1, allocations.count());
}
