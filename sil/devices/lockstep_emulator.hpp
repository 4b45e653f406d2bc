#pragma once
// Lockstep: the simulation advances only when the autopilot has flown a cycle. Cycle k is
//   answer_sync():     wait for SYNC k, send the frames for t_k (mission/heartbeats when due, then
//                      every sensor frame from the sensor models at t_k);
//   complete_cycle():  wait for that cycle's STERN_SERVO_COMMAND and THRUSTER_COMMAND (bounded
//                      wall time; a missing one holds the last command and is counted), apply
//                      them and integrate to t_k+1.
// Two phases rather than one blocking call so that ONE thread can run the autopilot's FlightCycle
// and the simulator on the same MemoryBus (begin(); answer_sync(); finish(); complete_cycle()),
// while two processes over vcan simply call them back to back. Allocation-free.

#include <cstdint>

#include "devices/bus_devices.hpp"
#include "divepilot/hal/can_port.hpp"
#include "divepilot/hal/clock.hpp"
#include "physics/simulation.hpp"

namespace divepilot::sil::devices {

enum class SyncWait : std::uint8_t {
  kAnswered,          // SYNC came, this step's frames are sent
  kTimeout,           // no SYNC within the wait: the autopilot stopped answering
  kAutopilotStopped,  // its heartbeat said "stopped"
  kLinkDown,
  kPortError,
};

[[nodiscard]] const char* to_string(SyncWait w) noexcept;

struct LockstepCounters {
  std::int64_t cycles{0};              // steps integrated
  std::uint32_t command_timeouts{0};   // cycles that waited the full bound for a command
  std::uint32_t early_syncs{0};        // a SYNC came before this cycle's commands (autopilot moved on)
};

class LockstepEmulator {
 public:
  // `port_clock` is the clock `port` was built with and must be a WALL clock: the waits bound real
  // time (a simulated clock would not move while we wait). `command_wait` bounds each cycle's wait.
  LockstepEmulator(Simulation& sim, BusDevices& devices, hal::CanPort& port, const hal::Clock& port_clock,
                   hal::Nanoseconds command_wait) noexcept;

  [[nodiscard]] SyncWait answer_sync(hal::Nanoseconds wait) noexcept;
  void complete_cycle() noexcept;

  [[nodiscard]] std::int64_t step() const noexcept { return counters_.cycles; }
  [[nodiscard]] const LockstepCounters& counters() const noexcept { return counters_; }
  // Commands applied over the last integrated step.
  [[nodiscard]] const Commands& applied() const noexcept { return applied_; }

 private:
  Simulation& sim_;
  BusDevices& devices_;
  hal::CanPort& port_;
  const hal::Clock& clock_;
  hal::Nanoseconds command_wait_;
  bool pending_sync_{false};
  Commands applied_{};
  LockstepCounters counters_{};
};

}  // namespace divepilot::sil::devices
