// The divepilot binary's command line and configuration errors, run as a process: bad input
// exits 2 with one message naming the file, the line, the key, the value and the allowed range.
#include <fstream>
#include <string>

#include "run_command.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::test::CommandResult;
using divepilot::test::run_command;
using divepilot::test::shell_quote;

namespace {

const std::string kBinary = DIVEPILOT_BINARY;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_GROUP(DivepilotCli) {
  std::string dir;
  void setup() override { dir = divepilot::test::make_temp_dir(); }
  void teardown() override { divepilot::test::remove_tree(dir); }
  std::string config(const std::string& text) {
    const std::string path = dir + "/divepilot.toml";
    std::ofstream(path) << text;
    return path;
  }
  CommandResult run(const std::string& args) { return run_command(shell_quote(kBinary) + " " + args); }
};

TEST(DivepilotCli, HelpListsEveryOptionAndExitsZero) {
  const CommandResult r = run("--help");
  LONGS_EQUAL(0, r.exit_status);
  for (const char* o : {"--config", "--can", "--lockstep", "--log", "--duration", "--cycles", "--quiet"}) {
    CHECK_TEXT(contains(r.out, o), o);
  }
  CHECK(contains(r.out, "Exit status"));
}

TEST(DivepilotCli, MissingConfigOptionExitsTwo) {
  const CommandResult r = run("--lockstep");
  LONGS_EQUAL(2, r.exit_status);
  CHECK_TEXT(contains(r.err, "--config"), r.err.c_str());
}

TEST(DivepilotCli, UnreadableConfigFileExitsTwoNamingIt) {
  const CommandResult r = run("--config " + shell_quote(dir + "/absent.toml"));
  LONGS_EQUAL(2, r.exit_status);
  CHECK_TEXT(contains(r.err, dir + "/absent.toml"), r.err.c_str());
}

TEST(DivepilotCli, AnUnknownAppKeyExitsTwoNamingFileLineKeyAndValue) {
  const std::string path = config("[cycle]\nperiod_s = 0.02\n\n[app]\ncan_interface = \"vcan0\"\ncolect_window_s = 0.01\n");
  const CommandResult r = run("--config " + shell_quote(path));
  LONGS_EQUAL(2, r.exit_status);
  STRCMP_EQUAL(("divepilot: " + path + ":6: key 'app.colect_window_s' = 0.01: unknown key; accepted the keys of [app]: "
                "can_interface, collect_window_s, lockstep_wait_s, overrun_tolerance_s, realtime_priority\n").c_str(),
               r.err.c_str());
}

TEST(DivepilotCli, AValueOutOfRangeExitsTwoNamingTheRange) {
  const std::string path = config("[cycle]\nperiod_s = 0.05\n[app]\ncollect_window_s = 0.08\n");
  const CommandResult r = run("--config " + shell_quote(path) + " --lockstep --can vcan0");
  LONGS_EQUAL(2, r.exit_status);
  STRCMP_EQUAL(("divepilot: " + path + ":4: key 'app.collect_window_s' = 0.08: out of range; accepted seconds after "
                "the cycle start, 0 < value < cycle.period_s (0.05)\n").c_str(),
               r.err.c_str());
}

TEST(DivepilotCli, ABadCyclePeriodExitsTwo) {
  const std::string path = config("[cycle]\nperiod_s = 5\n");
  const CommandResult r = run("--config " + shell_quote(path));
  LONGS_EQUAL(2, r.exit_status);
  // app/config's message: file, key, value and the accepted range.
  STRCMP_EQUAL(("divepilot: " + path + ":2: key 'cycle.period_s' = 5: out of range; accepted 0.0001 .. 1 s\n").c_str(),
               r.err.c_str());
}

// Each kind of wrong --config input: one line naming the file (and the key), exit 2.
TEST(DivepilotCli, EveryKindOfBadConfigFileIsOneLineAndExitTwo) {
  const auto one_line = [&](const std::string& path, const std::string& expected) {
    const CommandResult r = run("--config " + shell_quote(path) + " --check");
    LONGS_EQUAL_TEXT(2, r.exit_status, r.err.c_str());
    STRCMP_EQUAL(("divepilot: " + expected + "\n").c_str(), r.err.c_str());
  };
  one_line(dir, dir + ": a directory, not a TOML file");
  std::ofstream(dir + "/empty.toml").close();
  one_line(dir + "/empty.toml", dir + "/empty.toml: the file is empty; accepted a TOML file");
  std::ofstream(dir + "/binary.toml", std::ios::binary) << std::string("\x7f" "ELF\x02\x01\0\0", 8);
  one_line(dir + "/binary.toml", dir + "/binary.toml: a binary file, not TOML (a NUL byte at offset 6)");
  one_line(config("[smc\nkn_rad = 4\n"), dir + "/divepilot.toml:1: TOML syntax error: " +
                                             "Error while parsing table header: expected ']', saw '\\n'");
  one_line(config("[smc]\nkn_rad = nan\n"), dir + "/divepilot.toml:2: key 'smc.kn_rad' = nan: not a finite number; accepted 0 .. 100 rad");
  one_line(config("[smc]\nkn_rad = inf\n"), dir + "/divepilot.toml:2: key 'smc.kn_rad' = inf: not a finite number; accepted 0 .. 100 rad");
  one_line(config("[smc]\nkn_rad = 1e9\n"), dir + "/divepilot.toml:2: key 'smc.kn_rad' = 1000000000: out of range; accepted 0 .. 100 rad");
  one_line(config("[smc]\nkn_rad = \"4\"\n"), dir + "/divepilot.toml:2: key 'smc.kn_rad' = \"4\": not a number; accepted 0 .. 100 rad");
  one_line(config("[autopilot]\nlaw = [\"smc\"]\n"),
           dir + "/divepilot.toml:2: key 'autopilot.law' = [\"smc\"]: not a string; accepted \"smc\", \"adaptive_smc\", "
                 "\"self_tuning_smc\", \"pid_cascade\", \"sosm_rhnn\", \"csmc\", \"inverse_servo\", \"ismc\"");
}

TEST(DivepilotCli, ANonPositiveCycleCountIsBadUsage) {
  const std::string path = config("[cycle]\nperiod_s = 0.02\n");
  LONGS_EQUAL(2, run("--config " + shell_quote(path) + " --cycles 0").exit_status);
  LONGS_EQUAL(2, run("--config " + shell_quote(path) + " --duration -1").exit_status);
}

// A good configuration on an interface that is not there: the system refused, exit 1, one line.
TEST(DivepilotCli, AMissingCanInterfaceExitsOneWithOneLine) {
  const std::string path = config("[cycle]\nperiod_s = 0.02\n");
  const CommandResult r = run("--config " + shell_quote(path) + " --can nosuchcan7 --cycles 1");
  LONGS_EQUAL(1, r.exit_status);
  CHECK_TEXT(contains(r.err, "nosuchcan7"), r.err.c_str());
}
