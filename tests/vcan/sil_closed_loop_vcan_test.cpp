#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "run_command.hpp"
#include "sil_run_files.hpp"

#include <CppUTest/TestHarness.h>

// The closed-loop SIL over virtual CAN, two processes in lockstep: divepilot-sim (vehicle and every
// device node) and the flight binary divepilot, Cristi1990's SMC with its depth observer, REMUS 100 from
// 5 m to 15 m. Runs inside tools/with-vcan (UML where the host kernel has no CAN); never under ASan.

using namespace divepilot::sil::test;
using divepilot::test::CommandResult;
using divepilot::test::make_temp_dir;
using divepilot::test::remove_tree;
using divepilot::test::run_command;
using divepilot::test::shell_quote;

namespace {

const std::string kSim = DIVEPILOT_SIM_BIN;
const std::string kFlight = DIVEPILOT_BIN;
const std::string kScenario = std::string(DIVEPILOT_SIL_DIR) + "/scenarios/remus100-5-to-15m.toml";
const std::string kConfig = std::string(DIVEPILOT_SIL_DIR) + "/scenarios/remus100-smc-observer.autopilot.toml";
const std::string kPeer = std::string(DIVEPILOT_SIL_DIR) + "/peers/pressure_sensor.py";
const std::string kGuest = DIVEPILOT_SIL_GUEST;

// The hold band this configuration is held to (stated in the report and the config file): from
// t = 30 s (25 s after the step) to the end, the TRUE depth stays within 15 m +- 0.10 m.
constexpr double kBandM = 0.10;
constexpr double kHoldFromS = 30.0;

struct PairResult {
  int flight_status{-1};
  int sim_status{-1};
  std::string log;
};

// -1 where processes.json has null (not started) or no such entry.
int status_of(const std::string& json, const std::string& name) {
  const std::string key = "\"" + name + "\": ";
  const auto at = json.find(key);
  if (at == std::string::npos) return -1;
  int v = -1;
  return std::sscanf(json.c_str() + at + key.size(), "%d", &v) == 1 ? v : -1;
}

// Both in lockstep on vcan0 through the SIL harness (tools/lib/sil-guest), which starts candump,
// then each `peer` command line, then divepilot-sim, then divepilot, each once the one before it
// reported ready, and records the bus into OUT/bus.log.
PairResult fly_pair(const std::string& out, double duration_s, const std::string& sim_args = "",
                    const std::string& peer = "", double flight_duration_s = 0.0) {
  std::ostringstream sh;
  sh << shell_quote(kGuest) << " " << (peer.empty() ? "" : "--peer " + shell_quote(peer) + " ") << shell_quote(out)
     << " " << shell_quote(kSim) << " --scenario " << shell_quote(kScenario) << " --can vcan0 --lockstep --out "
     << shell_quote(out) << " --duration " << duration_s << " " << sim_args << " -- " << shell_quote(kFlight)
     << " --config " << shell_quote(kConfig) << " --can vcan0 --lockstep --log " << shell_quote(out) << " --duration "
     << (flight_duration_s > 0.0 ? flight_duration_s : duration_s);
  const CommandResult r = run_command(sh.str());
  PairResult p;
  p.log = r.out + r.err;
  const std::string statuses = file_bytes(out + "/processes.json");
  p.flight_status = status_of(statuses, "divepilot");
  p.sim_status = status_of(statuses, "divepilot-sim");
  p.log += "\nprocesses.json: " + statuses;
  return p;
}

void check_closed_loop(const std::string& out, const PairResult& p) {
  LONGS_EQUAL_TEXT(0, p.flight_status, p.log.c_str());
  LONGS_EQUAL_TEXT(0, p.sim_status, p.log.c_str());
  const CsvTable truth = read_csv(out + "/truth.csv");
  const StepFigures f = step_figures(truth, 5.0, 5.0, 15.0, 0.1, kHoldFromS);
  CHECK_TEXT(f.band_m <= kBandM, ("hold band " + std::to_string(f.band_m) + " m").c_str());
  CHECK_TEXT(f.overshoot_percent < 2.0, ("overshoot " + std::to_string(f.overshoot_percent) + " %").c_str());
  CHECK_TEXT(f.settling_s > 5.0 && f.settling_s < 25.0, ("settling " + std::to_string(f.settling_s) + " s").c_str());
  CHECK_TEXT(f.max_pitch_rad < 0.785, ("max pitch " + std::to_string(f.max_pitch_rad) + " rad").c_str());
  // It really flew the step: 10 m deeper at the end than at the start.
  const auto z = truth.column("depth_m");
  DOUBLES_EQUAL(5.0, z.front(), 1e-9);
  DOUBLES_EQUAL(15.0, z.back(), kBandM);

  const CsvTable fw = read_csv(out + "/firmware.csv");
  LONGS_EQUAL(4500, static_cast<long>(fw.rows.size()));
  double missed = 0.0;
  for (double m : fw.column("missed_frames")) missed += m;
  DOUBLES_EQUAL(0.0, missed, 0.0);
  // DEPTH throughout after the start-up handshake: BOOT until a depth, IDLE, then ARMED once the
  // mission computer's first MISSION_MODE (arm) is in and until its second (depth), 0.1 s later.
  std::size_t starting = 0;
  for (const std::string& mode : fw.text("mode")) {
    if ((mode == "BOOT" || mode == "IDLE" || mode == "ARMED") && starting < 10) {
      ++starting;
      continue;
    }
    STRCMP_EQUAL("DEPTH", mode.c_str());
  }
}

}  // namespace

TEST_GROUP(ClosedLoopVcan) {
  std::string dir;
  void setup() override { dir = make_temp_dir(); }
  void teardown() override { remove_tree(dir); }
};

TEST(ClosedLoopVcan, TheSmcFliesRemus100From5To15mAndHoldsTheBand) {
  const PairResult p = fly_pair(dir + "/vcan", 90.0);
  check_closed_loop(dir + "/vcan", p);
  // No command was missing or rejected: the lockstep handshake worked every cycle.
  const std::string sim_json = file_bytes(dir + "/vcan/sim.json");
  CHECK(sim_json.find("\"plane_commands_missing\": 0,") != std::string::npos);
  CHECK(sim_json.find("\"plane_commands_rejected\": 0,") != std::string::npos);
  CHECK(sim_json.find("\"sync_gaps\": 0,") != std::string::npos);
}

TEST(ClosedLoopVcan, TheSameScenarioOnTheMemoryBusLogsTheSameBytes) {
  const PairResult p = fly_pair(dir + "/vcan", 90.0);
  LONGS_EQUAL_TEXT(0, p.flight_status, p.log.c_str());
  const CommandResult m = run_command(shell_quote(kSim) + " --scenario " + shell_quote(kScenario) +
                                      " --bus memory --autopilot-config " + shell_quote(kConfig) + " --out " +
                                      shell_quote(dir + "/memory") + " --quiet");
  LONGS_EQUAL_TEXT(0, m.exit_status, m.err.c_str());
  const std::string vcan_log = file_bytes(dir + "/vcan/firmware.csv");
  CHECK(vcan_log.size() > 100000);  // 4500 rows: not two empty files
  CHECK_TEXT(vcan_log == file_bytes(dir + "/memory/firmware.csv"), "firmware.csv differs between vcan and memory");
  CHECK_TEXT(file_bytes(dir + "/vcan/truth.csv") == file_bytes(dir + "/memory/truth.csv"), "truth.csv differs");
}

TEST(ClosedLoopVcan, AnAutopilotThatStopsEndsTheRunWithStatusThreeNamingTheCause) {
  // Nobody sends SYNC: after --start-wait the simulator gives up.
  CommandResult r = run_command(shell_quote(kSim) + " --scenario " + shell_quote(kScenario) +
                                " --can vcan0 --start-wait 0.5 --quiet");
  LONGS_EQUAL(3, r.exit_status);
  CHECK_TEXT(r.err.find("the autopilot stopped answering") != std::string::npos, r.err.c_str());
  // The autopilot stops after 2 s of a 10 s run: its "stopped" heartbeat ends the simulation.
  const PairResult p = fly_pair(dir + "/stop", 10.0, "", "", 2.0);
  LONGS_EQUAL_TEXT(0, p.flight_status, p.log.c_str());
  LONGS_EQUAL_TEXT(3, p.sim_status, p.log.c_str());
  CHECK_TEXT(p.log.find("the autopilot stopped (heartbeat 'stopped') at t = 2.00 s") != std::string::npos,
             p.log.c_str());
}

TEST_GROUP(BusTrafficVcan) {
  std::string dir;
  void setup() override { dir = make_temp_dir(); }
  void teardown() override { remove_tree(dir); }
};

// candump (can-utils) on the bus during a 10 s lockstep run: the ids of the message set at their
// rates, counted against SYNC (one per 20 ms cycle of simulated time; candump's own time stamps are
// wall time and say nothing in lockstep).
TEST(BusTrafficVcan, CandumpSeesTheExpectedIdsAtTheExpectedRates) {
  const std::string out = dir + "/run";
  // The harness starts the simulator only once candump's socket is bound, and stops candump only
  // once its end marker is in the file: every frame of the run is in bus.log (a large receive
  // buffer keeps candump from dropping lockstep bursts under UML; a drop would show in the counts).
  const PairResult p = fly_pair(out, 10.0);
  LONGS_EQUAL_TEXT(0, p.flight_status, p.log.c_str());
  LONGS_EQUAL_TEXT(0, p.sim_status, p.log.c_str());
  const std::string text = file_bytes(out + "/bus.log");
  // candump -L lines: "(1700000000.123456) vcan0 190#A1B2C3..."
  std::map<std::uint32_t, long> count;
  std::set<std::uint32_t> in_cycle;
  long cycles_with_every_sensor = 0;
  long syncs_seen = 0;
  const std::set<std::uint32_t> sensors{0x190, 0x191, 0x1A0, 0x1A1, 0x1B0, 0x1B1};
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const auto space = line.rfind(' ');
    const auto hash = line.find('#', space);
    if (space == std::string::npos || hash == std::string::npos) continue;
    const std::uint32_t id = static_cast<std::uint32_t>(std::stoul(line.substr(space + 1, hash - space - 1), nullptr, 16));
    ++count[id];
    if (id == 0x080) {
      if (syncs_seen > 0 && in_cycle == sensors) ++cycles_with_every_sensor;
      in_cycle.clear();
      ++syncs_seen;
    } else if (sensors.count(id) != 0U) {
      CHECK_TEXT(in_cycle.insert(id).second, "a sensor frame came twice in one cycle");
    }
  }
  const long n = count[0x080];
  LONGS_EQUAL(500, n);  // 10 s at 50 Hz
  for (std::uint32_t id : sensors) LONGS_EQUAL(n, count[id]);  // once per cycle
  LONGS_EQUAL(n - 1, cycles_with_every_sensor);                 // every complete cycle had all six
  LONGS_EQUAL(n + 1, count[0x220]);  // commands every cycle, plus the stop command (plane neutral)
  LONGS_EQUAL(n + 1, count[0x221]);
  LONGS_EQUAL(n + 1, count[0x181]);  // AUTOPILOT_STATUS, plus the last one (mode idle)
  LONGS_EQUAL(n + 1, count[0x281]);  // AUTOPILOT_HEALTH after each status
  LONGS_EQUAL(n / 5, count[0x201]);  // MISSION_SETPOINT at 10 Hz
  LONGS_EQUAL(n / 5, count[0x301]);  // MISSION_MODE at 10 Hz
  for (std::uint32_t id : {0x710U, 0x711U, 0x720U, 0x721U, 0x730U, 0x731U, 0x740U}) LONGS_EQUAL(n / 50, count[id]);
  LONGS_EQUAL(n / 50 + 1, count[0x701]);  // the autopilot's 1 Hz heartbeat, plus "stopped"
}

// An independent pressure-sensor node in Python (python-can, socketcan) replaces the emulator's:
// the firmware still holds depth, and as the peer encodes the same values the same way, the
// firmware log is the one of the all-emulated run.
TEST(BusTrafficVcan, APythonCanPeerPlaysThePressureSensorAndTheFirmwareStillHoldsDepth) {
  const std::string out = dir + "/peer";
  const std::string feed = dir + "/pressure.sock";
  const PairResult p = fly_pair(out, 90.0, "--no-device pressure --pressure-feed " + shell_quote(feed),
                                "/usr/bin/python3 " + shell_quote(kPeer) + " --channel vcan0 --feed " + shell_quote(feed));
  check_closed_loop(out, p);
  const std::string peer_log = file_bytes(out + "/peer1.stderr");
  CHECK_TEXT(peer_log.find("4500 PRESSURE frames, 0 without a feed record") != std::string::npos, peer_log.c_str());
  // The all-emulated reference on the memory bus.
  const CommandResult m = run_command(shell_quote(kSim) + " --scenario " + shell_quote(kScenario) +
                                      " --bus memory --autopilot-config " + shell_quote(kConfig) + " --out " +
                                      shell_quote(dir + "/memory") + " --quiet");
  LONGS_EQUAL_TEXT(0, m.exit_status, m.err.c_str());
  CHECK_TEXT(file_bytes(out + "/firmware.csv") == file_bytes(dir + "/memory/firmware.csv"),
             "the firmware flew differently with the python-can pressure sensor");
}
