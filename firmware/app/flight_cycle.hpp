#pragma once
// One cycle of the autopilot node (docs/architecture.md, "The cycle") against ANY CanPort and Clock:
//   SocketCanPort + MonotonicClock   on the vehicle and in real-time SIL,
//   SocketCanPort + LockstepClock    in lockstep SIL over vcan (divepilot --lockstep),
//   MemoryCanPort + LockstepClock    in one process (divepilot-sim --bus memory, unit tests).
//
//   begin():  wait for the slot start (absolute), drain frames that came between cycles, send
//             SYNC, open the collection;
//   finish(): collect until every device answered or the deadline, map to Inputs, step the core,
//             send plane command, thruster command, AUTOPILOT_STATUS, AUTOPILOT_HEALTH, the
//             EMCYs due (at most EmcyScheduler::kMaxPerCycle), the 1 Hz heartbeat, and push one
//             CycleRecord into the log ring.
// run_one() is both. A single-threaded simulator answers SYNC between begin() and finish() on its
// own port of the same MemoryBus; a simulator in another thread just lets run_one() wait.
//
// Everything per cycle is noexcept, allocation-free and lock-free towards the logging thread (the
// only thing shared with it is the SpscRing); the only blocking calls are clock.sleep_until() and
// port.receive() up to the deadline.

#include <array>
#include <cstdint>

#include "app/cycle_record.hpp"
#include "app/emcy_scheduler.hpp"
#include "app/flight_statistics.hpp"
#include "app/flight_timing.hpp"
#include "app/health_report.hpp"
#include "autopilot/autopilot.hpp"
#include "cycle/autopilot_io.hpp"
#include "divepilot/hal/can_port.hpp"
#include "divepilot/hal/clock.hpp"
#include "divepilot/hal/drivers/autopilot_devices.hpp"

namespace divepilot::app {

class FlightCycle {
 public:
  /// `autopilot` must be initialised (init() ok). `log` may be null (no logging). The port must
  /// be opened with can_filters(). All references must outlive the FlightCycle.
  FlightCycle(hal::CanPort& port, hal::Clock& clock, autopilot::Autopilot& autopilot, const FlightTiming& timing,
              LogRing* log) noexcept;

  /// The ids the autopilot node consumes: open the CAN port with these.
  [[nodiscard]] static constexpr auto can_filters() noexcept { return hal::drivers::AutopilotDevices::filters(); }

  /// Anchors slot 0 at `first_slot` (flight time 0). Without it, the first begin() anchors at now.
  void start_at(hal::Nanoseconds first_slot) noexcept;

  void begin() noexcept;
  const CycleRecord& finish() noexcept;
  const CycleRecord& run_one() noexcept {
    begin();
    return finish();
  }

  /// Orderly stop: plane neutral, thruster zero, a last AUTOPILOT_STATUS with mode idle, then a
  /// heartbeat "stopped". Not a cycle: nothing is logged and the cycle counter does not move.
  void send_stop() noexcept;

  [[nodiscard]] const FlightStatistics& statistics() const noexcept { return stats_; }
  [[nodiscard]] const hal::drivers::AutopilotDevices& devices() const noexcept { return dev_; }
  [[nodiscard]] const autopilot::Inputs& last_inputs() const noexcept { return inputs_; }
  [[nodiscard]] const autopilot::Outputs& last_outputs() const noexcept { return outputs_; }
  [[nodiscard]] const CycleRecord& last_record() const noexcept { return record_; }
  [[nodiscard]] const FlightTiming& timing() const noexcept { return timing_; }
  /// The EMCY bookkeeping: times each fault was raised, frames sent, what waits.
  [[nodiscard]] const EmcyScheduler& emergencies() const noexcept { return emcy_; }
  /// Flight time (s) of the next slot: what a duration limit compares against.
  [[nodiscard]] double next_slot_s() const noexcept;
  /// Cycles between two heartbeats (1 Hz).
  [[nodiscard]] std::uint32_t heartbeat_interval() const noexcept { return heartbeat_every_; }

 private:
  void send(const hal::CanFrame& f) noexcept;
  void drain_between_cycles() noexcept;
  void collect() noexcept;
  void send_outputs(const autopilot::Outputs& out) noexcept;
  void send_emergencies() noexcept;
  void fill_record(bool overrun) noexcept;

  hal::CanPort& port_;
  hal::Clock& clock_;
  autopilot::Autopilot& autopilot_;
  FlightTiming timing_;
  LogRing* log_;
  hal::drivers::AutopilotDevices dev_{};
  std::uint32_t heartbeat_every_{50};

  bool started_{false};
  hal::Nanoseconds epoch_{0};
  hal::Nanoseconds slot_{0};  // start of the slot of the current (or next) cycle
  hal::Nanoseconds late_{0};
  bool late_start_{false};
  hal::BusState bus_state_{hal::BusState::kErrorActive};
  std::uint32_t cycle_{0};
  autopilot::Inputs inputs_{};
  autopilot::Outputs outputs_{};
  CycleRecord record_{};
  FlightStatistics stats_{};
  HealthLatch health_{};
  EmcyScheduler emcy_{};
};

}  // namespace divepilot::app
