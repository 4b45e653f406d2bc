#include "devices/lockstep_emulator.hpp"

#include "divepilot/hal/drivers/lockstep_marker.hpp"

namespace divepilot::sil::devices {

const char* to_string(SyncWait w) noexcept {
  switch (w) {
    case SyncWait::kAnswered: return "answered";
    case SyncWait::kTimeout: return "no SYNC from the autopilot";
    case SyncWait::kAutopilotStopped: return "the autopilot stopped (heartbeat 'stopped')";
    case SyncWait::kLinkDown: return "CAN link down";
    case SyncWait::kPortError: return "CAN port error";
  }
  return "?";
}

LockstepEmulator::LockstepEmulator(Simulation& sim, BusDevices& devices, hal::CanPort& port,
                                   const hal::Clock& port_clock, hal::Nanoseconds command_wait) noexcept
    : sim_(sim), devices_(devices), port_(port), clock_(port_clock), command_wait_(command_wait),
      applied_(devices.commands().commands()) {}

SyncWait LockstepEmulator::answer_sync(hal::Nanoseconds wait) noexcept {
  if (!pending_sync_) {
    const hal::Nanoseconds deadline = clock_.now() + wait;
    bool synced = false;
    while (!synced) {
      hal::CanFrame f{};
      const hal::ReceiveStatus r = port_.receive(f, deadline);
      if (r == hal::ReceiveStatus::kTimeout) return SyncWait::kTimeout;
      if (r == hal::ReceiveStatus::kLinkDown) return SyncWait::kLinkDown;
      if (r != hal::ReceiveStatus::kFrame) return SyncWait::kPortError;
      // A late command of the previous cycle is taken here too; it will act on this step.
      switch (devices_.handle(f)) {
        case Incoming::kSync: synced = true; break;
        case Incoming::kAutopilotStopped: return SyncWait::kAutopilotStopped;
        default: break;
      }
    }
  }
  pending_sync_ = false;
  devices_.commands().begin_cycle();
  devices_.send_step_frames(counters_.cycles, sim_.time_s(), port_);
  // Everything for this SYNC is out: a device the scenario silenced will not answer, and the
  // autopilot need not wait for it (hal/drivers/lockstep_marker.hpp). Only when this process
  // plays every device that answers SYNC: a peer's frame (--no-device) may still be on its way.
  const DeviceSet d = devices_.devices();
  const bool every_sensor = d.has(Device::kPressure) && d.has(Device::kAttitude) && d.has(Device::kEchoDown) &&
                            d.has(Device::kEchoAhead) && d.has(Device::kSpeedLog);
  if (const auto sync = devices_.last_sync(); sync && every_sensor) {
    (void)port_.send(hal::drivers::lockstep_marker(*sync));
  }
  return SyncWait::kAnswered;
}

void LockstepEmulator::complete_cycle() noexcept {
  ActuatorCommands& cmd = devices_.commands();
  const hal::Nanoseconds deadline = clock_.now() + command_wait_;
  while (!cmd.complete()) {
    hal::CanFrame f{};
    const hal::ReceiveStatus r = port_.receive(f, deadline);
    if (r != hal::ReceiveStatus::kFrame) {
      if (r == hal::ReceiveStatus::kTimeout) ++counters_.command_timeouts;
      break;
    }
    const Incoming in = devices_.handle(f);
    if (in == Incoming::kSync) {
      // The autopilot is already in its next cycle: this one's commands will not come.
      pending_sync_ = true;
      ++counters_.early_syncs;
      break;
    }
    if (in == Incoming::kAutopilotStopped) break;
  }
  cmd.end_cycle();
  applied_ = cmd.commands();
  sim_.step(applied_);
  devices_.sample(sim_);
  ++counters_.cycles;
}

}  // namespace divepilot::sil::devices
