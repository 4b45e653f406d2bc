#include "devices/realtime_emulator.hpp"

namespace divepilot::sil::devices {

RealtimeEmulator::RealtimeEmulator(Simulation& sim, BusDevices& devices, hal::CanPort& port,
                                   const hal::Clock& wall_clock) noexcept
    : sim_(sim), devices_(devices), port_(port), clock_(wall_clock), applied_(devices.commands().commands()) {}

bool RealtimeEmulator::wait_for_first_sync(hal::Nanoseconds deadline) noexcept {
  for (;;) {
    hal::CanFrame f{};
    if (port_.receive(f, deadline) != hal::ReceiveStatus::kFrame) return false;
    if (devices_.handle(f) == Incoming::kSync) {
      devices_.commands().begin_cycle();
      cycle_open_ = true;
      last_sync_ = clock_.now();
      devices_.send_sensor_frames(port_);
      return true;
    }
  }
}

PeriodResult RealtimeEmulator::run_period(hal::Nanoseconds until) noexcept {
  devices_.send_periodic_frames(step_, sim_.time_s(), port_);
  ActuatorCommands& cmd = devices_.commands();
  for (;;) {
    hal::CanFrame f{};
    const hal::ReceiveStatus r = port_.receive(f, until);
    if (r == hal::ReceiveStatus::kTimeout) break;
    if (r == hal::ReceiveStatus::kLinkDown) return PeriodResult::kLinkDown;
    if (r != hal::ReceiveStatus::kFrame) return PeriodResult::kPortError;
    const Incoming in = devices_.handle(f);
    if (in == Incoming::kSync) {
      if (cycle_open_) cmd.end_cycle();  // the previous SYNC's commands, counted if missing
      cmd.begin_cycle();
      cycle_open_ = true;
      last_sync_ = clock_.now();
      devices_.send_sensor_frames(port_);
    } else if (in == Incoming::kAutopilotStopped) {
      return PeriodResult::kAutopilotStopped;
    }
  }
  applied_ = cmd.commands();
  sim_.step(applied_);
  devices_.sample(sim_);
  ++step_;
  return PeriodResult::kOk;
}

}  // namespace divepilot::sil::devices
