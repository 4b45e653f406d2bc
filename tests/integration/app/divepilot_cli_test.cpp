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
  CHECK_TEXT(contains(r.err, path + ":6: app.colect_window_s = 0.01: unknown key"), r.err.c_str());
}

TEST(DivepilotCli, AValueOutOfRangeExitsTwoNamingTheRange) {
  const std::string path = config("[cycle]\nperiod_s = 0.05\n[app]\ncollect_window_s = 0.08\n");
  const CommandResult r = run("--config " + shell_quote(path) + " --lockstep --can vcan0");
  LONGS_EQUAL(2, r.exit_status);
  CHECK_TEXT(contains(r.err, path + ":4: app.collect_window_s = 0.08: allowed"), r.err.c_str());
  CHECK_TEXT(contains(r.err, "0 < value < cycle.period_s (0.05)"), r.err.c_str());
}

TEST(DivepilotCli, ABadCyclePeriodExitsTwo) {
  const std::string path = config("[cycle]\nperiod_s = 5\n");
  const CommandResult r = run("--config " + shell_quote(path));
  LONGS_EQUAL(2, r.exit_status);
  // app/config's message: file, key, value and the accepted range.
  CHECK_TEXT(contains(r.err, path), r.err.c_str());
  CHECK_TEXT(contains(r.err, "cycle.period_s"), r.err.c_str());
  CHECK_TEXT(contains(r.err, "5"), r.err.c_str());
  CHECK_TEXT(contains(r.err, "0.0001 .. 1 s"), r.err.c_str());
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
