#include "can_mode.hpp"

#include <chrono>
#include <cstdio>
#include <string>

#include "devices/bus_devices.hpp"
#include "devices/lockstep_emulator.hpp"
#include "devices/realtime_emulator.hpp"
#include "divepilot/hal/posix/monotonic_clock.hpp"
#include "divepilot/hal/posix/service_notify.hpp"
#include "divepilot/hal/socketcan/socketcan_port.hpp"
#include "pressure_feed.hpp"
#include "progress_line.hpp"
#include "sim_session.hpp"
#include "start_wait.hpp"

namespace divepilot::sil::app {
namespace {

struct Outcome {
  std::string end{"completed"};
  int status{kExitOk};
};

Outcome fly_lockstep(const SimOptions& o, const SessionInputs& in, Simulation& sim, devices::BusDevices& nodes,
                     hal::CanPort& port, const hal::Clock& wall, RunDirectory& dir, ProgressLine& progress,
                     devices::LockstepCounters& counters, PressureFeed& feed) {
  devices::LockstepEmulator emulator(sim, nodes, port, wall, hal::from_seconds(o.command_wait_s));
  Outcome out;
  StartWait start(wall, o.start_wait_s, o.start_on_signal);
  for (std::int64_t k = 0; k < in.steps; ++k) {
    feed.send(k, nodes.readings().pressure());  // before SYNC k: the peer answers it with this
    devices::SyncWait w{};
    if (k == 0) {
      do {
        w = emulator.answer_sync(start.next_slice());
      } while (w == devices::SyncWait::kTimeout && !start.expired());
    } else {
      w = emulator.answer_sync(hal::from_seconds(o.command_wait_s));
    }
    if (w != devices::SyncWait::kAnswered) {
      char msg[200];
      if (w == devices::SyncWait::kTimeout) {
        std::snprintf(msg, sizeof msg, "the autopilot stopped answering: no SYNC for %.1f s (wall%s) at t = %.2f s",
                      k == 0 ? o.start_wait_s : o.command_wait_s,
                      k == 0 && o.start_on_signal ? " after the harness's start signal" : "", sim.time_s());
      } else {
        std::snprintf(msg, sizeof msg, "%s at t = %.2f s", devices::to_string(w), sim.time_s());
      }
      out = {msg, kExitRunFailed};
      break;
    }
    if (k == 0) progress.restart();
    emulator.complete_cycle();
    dir.truth_row(sim, emulator.applied());
    progress.update(sim.time_s());
  }
  counters = emulator.counters();
  return out;
}

Outcome fly_realtime(const SimOptions& o, const SessionInputs& in, Simulation& sim, devices::BusDevices& nodes,
                     hal::CanPort& port, const hal::Clock& wall, RunDirectory& dir, ProgressLine& progress) {
  devices::RealtimeEmulator emulator(sim, nodes, port, wall);
  StartWait start(wall, o.start_wait_s, o.start_on_signal);
  while (!emulator.wait_for_first_sync(wall.now() + start.next_slice())) {
    if (start.expired()) {
      return {"the autopilot never started: no SYNC within " + std::to_string(o.start_wait_s) + " s", kExitRunFailed};
    }
  }
  progress.restart();
  const hal::Nanoseconds t0 = wall.now();
  const hal::Nanoseconds dt = hal::from_seconds(sim.control_period_s());
  const hal::Nanoseconds stall = hal::from_seconds(o.command_wait_s);
  for (std::int64_t k = 0; k < in.steps; ++k) {
    const devices::PeriodResult r = emulator.run_period(t0 + (k + 1) * dt);
    if (r == devices::PeriodResult::kAutopilotStopped) return {"the autopilot stopped (heartbeat 'stopped')", kExitRunFailed};
    if (r != devices::PeriodResult::kOk) return {"CAN link down or port error", kExitRunFailed};
    if (wall.now() - *emulator.last_sync_time() > stall) {
      return {"the autopilot stopped answering: no SYNC for " + std::to_string(o.command_wait_s) + " s", kExitRunFailed};
    }
    dir.truth_row(sim, emulator.applied());
    progress.update(sim.time_s());
  }
  return {};
}

}  // namespace

int run_can_mode(const SimOptions& o) {
  SessionInputs in;
  if (const int rc = load_session_inputs(o, in); rc != kExitOk) return rc;

  hal::posix::MonotonicClock wall;
  hal::socketcan::SocketCanPort port{wall};
  const auto filters = devices::BusDevices::filters();
  if (port.open(o.can_interface, filters) != hal::socketcan::OpenStatus::kOk) {
    std::fprintf(stderr, "divepilot-sim: %s\n", port.error_text());
    return kExitSystem;
  }
  RunDirectory dir;
  std::string error;
  if (!o.out_dir.empty() && !dir.open(o.out_dir, error)) {
    std::fprintf(stderr, "divepilot-sim: %s\n", error.c_str());
    return kExitSystem;
  }

  // Start-up allocations end here; the loops below allocate nothing per step.
  Simulation sim(in.scenario);
  devices::BusDevices nodes(in.scenario, in.devices);
  nodes.sample(sim);
  dir.truth_row(sim, nodes.commands().commands());
  if (!o.quiet) {
    std::fprintf(stderr, "divepilot-sim: %s on %s, %s, %.0f Hz, %.1f s; waiting for divepilot's SYNC\n",
                 in.scenario.name.c_str(), o.can_interface.c_str(), o.realtime ? "real time" : "lockstep",
                 in.scenario.control_rate_hz, in.duration_s);
  }
  PressureFeed feed;
  if (!o.pressure_feed.empty()) {
    if (o.realtime) {
      std::fprintf(stderr, "divepilot-sim: --pressure-feed works in lockstep only\n");
      return kExitBadInput;
    }
    if (!feed.open(o.pressure_feed, error)) {
      std::fprintf(stderr, "divepilot-sim: %s\n", error.c_str());
      return kExitSystem;
    }
  }
  // Ready: the devices' socket is bound with its filters and the output files are open. A harness
  // starts the flight binary only now (its first SYNC would otherwise find nobody listening).
  if (o.start_on_signal) install_start_signal_handler();
  if (const auto n = hal::posix::notify_service("READY=1"); n.status == hal::posix::NotifyStatus::kFailed) {
    std::fprintf(stderr, "divepilot-sim: warning: readiness notification: %s\n", n.error_text.c_str());
  }
  ProgressLine progress(in.duration_s, !o.quiet);
  devices::LockstepCounters lockstep{};
  const Outcome out = o.realtime ? fly_realtime(o, in, sim, nodes, port, wall, dir, progress)
                                 : fly_lockstep(o, in, sim, nodes, port, wall, dir, progress, lockstep, feed);
  feed.send_end();
  progress.finish(sim.time_s());

  int status = out.status;
  if (!dir.close(error)) {
    std::fprintf(stderr, "divepilot-sim: %s\n", error.c_str());
    if (status == kExitOk) status = kExitSystem;
  }
  RunSummary s;
  s.mode = o.realtime ? "realtime/socketcan" : "lockstep/socketcan";
  s.end = out.end;
  s.steps = static_cast<std::int64_t>(std::llround(sim.time_s() * in.scenario.control_rate_hz));
  s.simulated_s = sim.time_s();
  s.wall_s = progress.wall_s();
  s.devices = &nodes;
  s.lockstep = o.realtime ? nullptr : &lockstep;
  report(in, s, dir, o.quiet);
  if (out.status != kExitOk) std::fprintf(stderr, "divepilot-sim: error: %s\n", out.end.c_str());
  return status;
}

}  // namespace divepilot::sil::app
