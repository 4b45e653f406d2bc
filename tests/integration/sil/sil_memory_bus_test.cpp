#include <filesystem>
#include <string>

#include "run_command.hpp"
#include "sil_run_files.hpp"

#include <CppUTest/TestHarness.h>

// divepilot-sim as a user runs it: the single-process closed loop on the memory bus (simulator +
// the autopilot's FlightCycle), the run directory it writes, and its command-line contract.

using namespace divepilot::sil::test;
using divepilot::test::CommandResult;
using divepilot::test::make_temp_dir;
using divepilot::test::remove_tree;
using divepilot::test::run_command;
using divepilot::test::shell_quote;

namespace {

const std::string kSim = DIVEPILOT_SIM_BIN;
const std::string kSource = DIVEPILOT_SOURCE_DIR;
const std::string kScenario = kSource + "/sil/scenarios/remus100-5-to-15m.toml";
const std::string kConfig = kSource + "/sil/scenarios/remus100-smc-observer.autopilot.toml";

CommandResult sim(const std::string& args) { return run_command(shell_quote(kSim) + " " + args); }

}  // namespace

TEST_GROUP(SimMemoryBus) {
  std::string dir;
  void setup() override { dir = make_temp_dir(); }
  void teardown() override { remove_tree(dir); }
};

TEST(SimMemoryBus, TheSmcHoldsRemus100At15mInOneProcess) {
  const CommandResult r = sim("--scenario " + shell_quote(kScenario) + " --bus memory --autopilot-config " +
                              shell_quote(kConfig) + " --out " + shell_quote(dir));
  LONGS_EQUAL_TEXT(0, r.exit_status, r.err.c_str());
  CHECK(r.err.find("single process on the in-memory bus") != std::string::npos);  // it says so
  const StepFigures f = step_figures(read_csv(dir + "/truth.csv"), 5.0, 5.0, 15.0, 0.1, 30.0);
  CHECK_TEXT(f.band_m <= 0.10, std::to_string(f.band_m).c_str());
  CHECK(f.overshoot_percent < 2.0);
  CHECK(f.settling_s > 5.0 && f.settling_s < 25.0);
  const CsvTable fw = read_csv(dir + "/firmware.csv");
  LONGS_EQUAL(4500, static_cast<long>(fw.rows.size()));
  // The lockstep clock stamps the log: cycle k at k * 20 ms exactly.
  const auto t = fw.column("time_s");
  DOUBLES_EQUAL(0.0, t.front(), 0.0);
  DOUBLES_EQUAL(89.98, t.back(), 1e-9);
}

TEST(SimMemoryBus, TheRunDirectoryFollowsTheToolsContract) {
  const CommandResult r = sim("--scenario " + shell_quote(kScenario) + " --bus memory --autopilot-config " +
                              shell_quote(kConfig) + " --out " + shell_quote(dir) + " --duration 20 --quiet");
  LONGS_EQUAL_TEXT(0, r.exit_status, r.err.c_str());
  const CsvTable truth = read_csv(dir + "/truth.csv");
  for (const char* c : {"time_s", "depth_m", "pitch_rad", "plane_rad", "rpm", "u_m_s", "w_m_s", "q_rad_s", "x_m",
                        "wave_elevation_m", "seabed_depth_m", "altitude_m"}) {
    (void)truth.index(c);  // throws if absent
  }
  LONGS_EQUAL(1001, static_cast<long>(truth.rows.size()));  // t = 0 and 1000 steps
  // Seabed 40 m -> 38 m over 200 m, vehicle at ~5 m: altitude is seabed minus depth.
  const auto alt = truth.column("altitude_m");
  const auto z = truth.column("depth_m");
  const auto sb = truth.column("seabed_depth_m");
  DOUBLES_EQUAL(sb[10] - z[10], alt[10], 1e-6);
  CHECK(alt[10] > 30.0 && alt[10] < 36.0);
  const std::string json = file_bytes(dir + "/sim.json");
  CHECK(json.find("\"steps\": 1000,") != std::string::npos);
  CHECK(json.find("\"plane_commands_missing\": 0,") != std::string::npos);
  // tools/metrics reads it (the same code the plots use).
  const CommandResult m = run_command(shell_quote(kSource + "/tools/metrics") + " --no-write " + shell_quote(dir));
  LONGS_EQUAL_TEXT(0, m.exit_status, (m.out + m.err).c_str());
  CHECK(m.out.find("15.00") != std::string::npos);  // the second leg's set point
}

TEST(SimMemoryBus, ASeedOverrideChangesTheRandomDrawsAndTheSameSeedRepeatsBitForBit) {
  const std::string base = "--scenario " + shell_quote(kScenario) + " --bus memory --autopilot-config " +
                           shell_quote(kConfig) + " --duration 10 --quiet --out ";
  LONGS_EQUAL(0, sim(base + shell_quote(dir + "/a")).exit_status);
  LONGS_EQUAL(0, sim(base + shell_quote(dir + "/b") + " --seed 7").exit_status);
  LONGS_EQUAL(0, sim(base + shell_quote(dir + "/c")).exit_status);
  CHECK(file_bytes(dir + "/a/firmware.csv") == file_bytes(dir + "/c/firmware.csv"));  // same seed: same bits
  CHECK(file_bytes(dir + "/a/firmware.csv") != file_bytes(dir + "/b/firmware.csv"));
  CHECK(file_bytes(dir + "/b/sim.json").find("\"seed\": 7,") != std::string::npos);
}

TEST_GROUP(SimCommandLine){};

TEST(SimCommandLine, HelpNamesTheModesAndTheExitStatuses) {
  const CommandResult r = sim("--help");
  LONGS_EQUAL(0, r.exit_status);
  for (const char* s : {"--scenario", "--can", "--lockstep", "--realtime", "--bus", "--autopilot-config", "--out",
                        "--duration", "--seed", "--no-device", "--quiet", "--open-loop", "Exit status"}) {
    CHECK_TEXT(r.out.find(s) != std::string::npos, s);
  }
}

TEST(SimCommandLine, BadInputExitsTwoAndSaysWhere) {
  CommandResult r = sim("--scenario " + shell_quote(kScenario) + " --no-device barometer");
  LONGS_EQUAL(2, r.exit_status);
  CHECK(r.err.find("barometer") != std::string::npos);
  r = sim("--scenario " + shell_quote(kScenario) + " --no-device stern-servo");
  LONGS_EQUAL(2, r.exit_status);
  r = sim("--scenario " + shell_quote(kScenario) + " --bus memory");
  LONGS_EQUAL(2, r.exit_status);
  CHECK(r.err.find("--autopilot-config") != std::string::npos);
  r = sim("--scenario " + shell_quote(kScenario) + " --lockstep --realtime");
  LONGS_EQUAL(2, r.exit_status);
  // A scenario with a value out of range: file:line, key, value and range.
  const std::string dir = make_temp_dir();
  const std::string bad = dir + "/bad.toml";
  (void)run_command("sed 's/^duration_s = 90.0/duration_s = -3.0/' " + shell_quote(kScenario) + " > " + shell_quote(bad) +
                    "; sed -i 's#../vehicles/#" + kSource + "/sil/vehicles/#; s#^base = \"#base = \"" + kSource +
                    "/sil/scenarios/#' " + shell_quote(bad));
  r = sim("--scenario " + shell_quote(bad) + " --bus memory --autopilot-config " + shell_quote(kConfig));
  remove_tree(dir);
  LONGS_EQUAL(2, r.exit_status);
  CHECK_TEXT(r.err.find("bad.toml:") != std::string::npos && r.err.find("duration_s") != std::string::npos,
             r.err.c_str());
}

// Each kind of wrong --scenario input: one line naming the file (and the key), exit 2.
TEST(SimCommandLine, EveryKindOfBadScenarioFileIsOneLineAndExitTwo) {
  const std::string dir = make_temp_dir();
  const auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
    return path;
  };
  const auto one_line = [&](const std::string& path, const std::string& expected) {
    const CommandResult r = sim("--scenario " + shell_quote(path) + " --check");
    LONGS_EQUAL_TEXT(2, r.exit_status, r.err.c_str());
    STRCMP_EQUAL(("divepilot-sim: " + expected + "\n").c_str(), r.err.c_str());
  };
  one_line(dir, dir + ": a directory, not a TOML file");
  one_line(write("empty.toml", ""), dir + "/empty.toml: the file is empty; accepted a TOML file");
  one_line(write("binary.toml", std::string("\x7f" "ELF\x02\0\0", 7)), dir + "/binary.toml: a binary file, not TOML (a NUL byte at offset 5)");
  const std::string base = "[scenario]\nbase = \"" + kScenario + "\"\n";
  one_line(write("nan.toml", base + "duration_s = nan\n"), dir + "/nan.toml:3: key 'scenario.duration_s' = nan: not a finite number; accepted 0 .. 1000000");
  one_line(write("inf.toml", base + "duration_s = inf\n"), dir + "/inf.toml:3: key 'scenario.duration_s' = inf: not a finite number; accepted 0 .. 1000000");
  one_line(write("range.toml", base + "duration_s = -3\n"), dir + "/range.toml:3: key 'scenario.duration_s' = -3: out of range; accepted 0 .. 1000000");
  one_line(write("type.toml", base + "duration_s = \"long\"\n"), dir + "/type.toml:3: key 'scenario.duration_s' = \"long\": not a number; accepted 0 .. 1000000");
  remove_tree(dir);
}

TEST(SimCommandLine, ACanInterfaceThatDoesNotExistExitsOneNamingIt) {
  const CommandResult r = sim("--scenario " + shell_quote(kScenario) + " --can nosuchcan7");
  LONGS_EQUAL(1, r.exit_status);
  CHECK_TEXT(r.err.find("nosuchcan7") != std::string::npos, r.err.c_str());
}

TEST_GROUP(SimFaults) {
  std::string dir;
  void setup() override { dir = make_temp_dir(); }
  void teardown() override { remove_tree(dir); }
};

// The fault campaign: divepilot-sim --check accepts every file of sil/scenarios/faults/ (what
// tools/sil runs first).
TEST(SimFaults, EveryCampaignScenarioPassesTheCheck) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/sil/scenarios/faults")) {
    if (e.path().extension() != ".toml") continue;
    const CommandResult r = sim("--scenario " + shell_quote(e.path().string()) + " --check");
    LONGS_EQUAL_TEXT(0, r.exit_status, (e.path().string() + ": " + r.err).c_str());
    CHECK(r.out.find("scenario valid") != std::string::npos);
    ++n;
  }
  LONGS_EQUAL(23, n);
}

TEST(SimFaults, AFaultOnADeviceLeftToAnotherNodeIsRefused) {
  const std::string f = kSource + "/sil/scenarios/faults/depth-dropout.toml";
  const CommandResult r = sim("--scenario " + shell_quote(f) + " --bus memory --no-device pressure --duration 1");
  LONGS_EQUAL(2, r.exit_status);
  CHECK_TEXT(r.err.find("depth-dropout.toml:") != std::string::npos && r.err.find("sensor_dropout") != std::string::npos &&
                 r.err.find("--no-device pressure") != std::string::npos,
             r.err.c_str());
}

// A fault scenario flies on the memory bus (the dropout costs no wall time there), lists its
// faults in sim.json, and repeats bit for bit.
TEST(SimFaults, AFaultRunIsReproducibleAndListsItsFaults) {
  const std::string f = kSource + "/sil/scenarios/faults/depth-nan.toml";
  const std::string base = "--scenario " + shell_quote(f) + " --bus memory --duration 95 --quiet --out ";
  LONGS_EQUAL(0, sim(base + shell_quote(dir + "/a")).exit_status);
  LONGS_EQUAL(0, sim(base + shell_quote(dir + "/b")).exit_status);
  CHECK(file_bytes(dir + "/a/firmware.csv") == file_bytes(dir + "/b/firmware.csv"));
  CHECK(file_bytes(dir + "/a/truth.csv") == file_bytes(dir + "/b/truth.csv"));
  const std::string json = file_bytes(dir + "/a/sim.json");
  CHECK_TEXT(json.find("{\"kind\": \"nan_payload\", \"start_s\": 90.000000, \"end_s\": null, \"node\": \"pressure\", "
                       "\"channel\": \"depth\"}") != std::string::npos,
             json.c_str());
  CHECK(json.find("\"fault_nan_frames\": 250,") != std::string::npos);  // 90 s to 95 s at 50 Hz
  // BOOT ends disarmed (start.mode idle); the mission computer's first MISSION_MODE (cycle 0)
  // arms, its second (cycle 5) asks for depth.
  const CsvTable fw = read_csv(dir + "/a/firmware.csv");
  const std::size_t mode = fw.index("mode");
  STRCMP_EQUAL("IDLE", fw.rows.front()[mode].c_str());
  STRCMP_EQUAL("ARMED", fw.rows[1][mode].c_str());
  STRCMP_EQUAL("DEPTH", fw.rows[5][mode].c_str());
}
