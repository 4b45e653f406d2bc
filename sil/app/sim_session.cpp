#include "sim_session.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "physics/toml_reader.hpp"
#include "physics/truth_csv.hpp"

namespace divepilot::sil::app {

int load_session_inputs(const SimOptions& o, SessionInputs& in) {
  try {
    in.scenario = load_scenario(o.scenario, o.seed);
  } catch (const ConfigError& e) {
    std::cerr << "divepilot-sim: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "divepilot-sim: " << o.scenario << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  for (const std::string& name : o.no_device) {
    const auto d = devices::device_from_name(name);
    if (!d) {
      std::cerr << "divepilot-sim: --no-device " << name << ": not a device; one of " << devices::device_names_list()
                << "\n";
      return kExitBadInput;
    }
    if (*d == devices::Device::kSternServo || *d == devices::Device::kThruster) {
      std::cerr << "divepilot-sim: --no-device " << name
                << ": the actuators are the simulation's inputs and cannot be left to another node\n";
      return kExitBadInput;
    }
    in.devices.remove(*d);
  }
  // A fault on a node another program plays cannot be injected: the run would not test what the
  // scenario says, so it is refused rather than silently skipped.
  for (const FaultSpec& f : in.scenario.faults) {
    if (f.node == FaultNode::none || f.physical()) continue;
    const auto d = static_cast<devices::Device>(f.node);
    if (!in.devices.has(d)) {
      std::cerr << "divepilot-sim: " << f.where << ": fault \"" << fault_kind_name(f.kind) << "\" on '"
                << devices::device_name(d) << "', which --no-device " << devices::device_name(d)
                << " leaves to another node: the simulator cannot inject it\n";
      return kExitBadInput;
    }
  }
  in.duration_s = o.duration_s.value_or(in.scenario.duration_s);
  in.steps = std::lround(in.duration_s * in.scenario.control_rate_hz);
  return kExitOk;
}

RunDirectory::~RunDirectory() {
  if (truth_ != nullptr) std::fclose(truth_);
}

bool RunDirectory::open(const std::string& dir, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = (std::filesystem::path(dir) / "truth.csv").string();
  truth_ = ec ? nullptr : std::fopen(path.c_str(), "w");
  if (truth_ == nullptr) {
    error = "cannot write " + path + ": " + (ec ? ec.message() : std::strerror(errno));
    return false;
  }
  // One large buffer allocated here, so the rows never make stdio allocate during the run.
  constexpr std::size_t kBuffer = 1U << 20U;
  buffer_ = std::make_unique<char[]>(kBuffer);
  std::setvbuf(truth_, buffer_.get(), _IOFBF, kBuffer);
  dir_ = dir;
  write_truth_header(truth_);
  return true;
}

void RunDirectory::truth_row(const Simulation& sim, const Commands& commands) noexcept {
  if (truth_ != nullptr) write_truth_row(truth_, sim, commands);
}

bool RunDirectory::close(std::string& error) {
  if (truth_ == nullptr) return true;
  const bool ok = std::fflush(truth_) == 0 && std::ferror(truth_) == 0;
  const bool closed = std::fclose(truth_) == 0;
  truth_ = nullptr;
  if (!ok || !closed) error = "write failed: " + dir_ + "/truth.csv";
  return ok && closed;
}

namespace {

void json_counters(std::FILE* f, const RunSummary& s) {
  const devices::BusCounters& b = s.devices->counters();
  const devices::CommandCounters& c = s.devices->commands().counters();
  const devices::SaturationCounters& sat = s.devices->readings().saturations();
  std::fprintf(f,
               "  \"counters\": {\n"
               "    \"syncs\": %llu, \"sync_gaps\": %u, \"frames_sent\": %llu, \"send_failures\": %u,\n"
               "    \"status_frames\": %llu, \"status_rejected\": %u, \"other_frames\": %llu,\n"
               "    \"plane_commands_applied\": %u, \"rpm_commands_applied\": %u,\n"
               "    \"plane_commands_missing\": %u, \"rpm_commands_missing\": %u,\n"
               "    \"plane_commands_rejected\": %u, \"rpm_commands_rejected\": %u,\n",
               static_cast<unsigned long long>(b.syncs), b.sync_gaps, static_cast<unsigned long long>(b.frames_sent),
               b.send_failures, static_cast<unsigned long long>(b.status_frames), b.status_rejected,
               static_cast<unsigned long long>(b.other_frames), c.plane_applied, c.rpm_applied, c.plane_missing,
               c.rpm_missing, c.plane_rejected, c.rpm_rejected);
  if (s.lockstep != nullptr) {
    std::fprintf(f, "    \"command_timeouts\": %u, \"early_syncs\": %u,\n", s.lockstep->command_timeouts,
                 s.lockstep->early_syncs);
  }
  std::fprintf(f,
               "    \"saturated_pressure\": %u, \"saturated_attitude\": %u, \"saturated_servo\": %u, "
               "\"saturated_thruster\": %u, \"saturated_echo\": %u,\n",
               sat.pressure, sat.attitude, sat.servo, sat.thruster, sat.echo);
  const devices::FaultCounters& fc = s.devices->faults().counters();
  std::fprintf(f,
               "    \"fault_frames_suppressed\": %u, \"fault_heartbeats_suppressed\": %u, \"fault_nan_frames\": %u,\n"
               "    \"fault_crc_corrupted\": %u, \"fault_crc_discarded\": %u, \"fault_emcy_frames\": %u,\n"
               "    \"fault_flood_frames\": %llu, \"plane_commands_unheard\": %u, \"rpm_commands_unheard\": %u\n  }",
               fc.frames_suppressed, fc.heartbeats_suppressed, fc.nan_frames, fc.crc_corrupted, fc.crc_discarded,
               fc.emcy_frames, static_cast<unsigned long long>(fc.flood_frames), c.plane_unheard, c.rpm_unheard);
}

// The scheduled faults as the simulator applied them (tools/metrics lists them beside the
// autopilot's detections).
void json_faults(std::FILE* f, const Scenario& sc) {
  std::fputs(",\n  \"faults\": [", f);
  for (std::size_t i = 0; i < sc.faults.size(); ++i) {
    const FaultSpec& x = sc.faults[i];
    std::fprintf(f, "%s\n    {\"kind\": \"%s\", \"start_s\": %.6f, ", i == 0 ? "" : ",", fault_kind_name(x.kind), x.start_s);
    if (std::isfinite(x.end_s)) {
      std::fprintf(f, "\"end_s\": %.6f", x.end_s);
    } else {
      std::fputs("\"end_s\": null", f);
    }
    if (x.node != FaultNode::none) std::fprintf(f, ", \"node\": \"%s\"", devices::device_name(static_cast<devices::Device>(x.node)));
    if (x.channel != FaultChannel::none) std::fprintf(f, ", \"channel\": \"%s\"", fault_channel_name(x.channel));
    std::fputs("}", f);
  }
  std::fputs(sc.faults.empty() ? "]\n" : "\n  ]\n", f);
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

}  // namespace

void report(const SessionInputs& in, const RunSummary& s, const RunDirectory& dir, bool quiet) {
  const double speed = s.wall_s > 0.0 ? s.simulated_s / s.wall_s : 0.0;
  if (!dir.dir().empty()) {
    const std::string path = dir.dir() + "/sim.json";
    if (std::FILE* f = std::fopen(path.c_str(), "w")) {
      std::fprintf(f,
                   "{\n  \"scenario\": %s,\n  \"scenario_file\": %s,\n  \"seed\": %llu,\n  \"mode\": %s,\n"
                   "  \"end\": %s,\n  \"steps\": %lld,\n  \"simulated_s\": %.6f,\n  \"wall_time_s\": %.3f,\n"
                   "  \"speed_x_real_time\": %.2f,\n",
                   json_string(in.scenario.name).c_str(), json_string(in.scenario.file).c_str(),
                   static_cast<unsigned long long>(in.scenario.seed), json_string(s.mode).c_str(),
                   json_string(s.end).c_str(), static_cast<long long>(s.steps), s.simulated_s, s.wall_s, speed);
      json_counters(f, s);
      json_faults(f, in.scenario);
      std::fputs("}\n", f);
      std::fclose(f);
    } else {
      std::cerr << "divepilot-sim: cannot write " << path << "\n";
    }
  }
  if (quiet) return;
  const devices::CommandCounters& c = s.devices->commands().counters();
  std::fprintf(stderr,
               "divepilot-sim: %s: %s after %lld steps, %.2f s simulated in %.2f s wall (%.1fx real time); "
               "commands missing plane %u rpm %u, rejected plane %u rpm %u; SYNC gaps %u; send failures %u\n",
               s.mode.c_str(), s.end.c_str(), static_cast<long long>(s.steps), s.simulated_s, s.wall_s, speed,
               c.plane_missing, c.rpm_missing, c.plane_rejected, c.rpm_rejected, s.devices->counters().sync_gaps,
               s.devices->counters().send_failures);
}

}  // namespace divepilot::sil::app
