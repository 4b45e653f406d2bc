// tools/with-vcan: frames cross the virtual bus, the command's exit status and output come back
// unchanged, a hanging command is stopped at the timeout, nothing is left behind.
#include <dirent.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "run_command.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::test::run_command;
using divepilot::test::shell_quote;

namespace {

const std::string kRunner = std::string(DIVEPILOT_SOURCE_DIR) + "/tools/with-vcan";

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// Every running process whose command line mentions `text`.
int processes_mentioning(const std::string& text) {
  int count = 0;
  DIR* proc = opendir("/proc");
  if (proc == nullptr) return -1;
  while (dirent* e = readdir(proc)) {
    const std::string pid = e->d_name;
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in("/proc/" + pid + "/cmdline", std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    if (contains(s.str(), text)) ++count;
  }
  closedir(proc);
  return count;
}

}  // namespace

TEST_GROUP(WithVcan){};

TEST(WithVcan, FrameSentWithCansendIsSeenByCandump) {
  const auto r = run_command(kRunner +
                             " -- sh -c 'candump -n 1 vcan0 & sleep 0.3; cansend vcan0 123#DEADBEEF; wait'");
  CHECK_EQUAL_TEXT(0, r.exit_status, r.err.c_str());
  CHECK_TEXT(contains(r.out, "vcan0  123   [4]  DE AD BE EF"), r.out.c_str());
}

TEST(WithVcan, SaysWhichPathItTookInOneLine) {
  const auto r = run_command(kRunner + " -- true");
  CHECK_EQUAL(0, r.exit_status);
  const bool native = contains(r.err, "native vcan: vcan0 up");
  const bool uml = contains(r.err, "running COMMAND in User-Mode Linux");
  CHECK_TEXT(native != uml, r.err.c_str());
}

TEST(WithVcan, CommandExitStatusIsPropagated) {
  CHECK_EQUAL(3, run_command(kRunner + " -- sh -c 'exit 3'").exit_status);
  CHECK_EQUAL(0, run_command(kRunner + " -- sh -c 'exit 0'").exit_status);
}

TEST(WithVcan, StdoutAndStderrStaySeparate) {
  const auto r = run_command(kRunner + " -- sh -c 'echo to-out; echo to-err >&2'");
  CHECK_EQUAL(0, r.exit_status);
  STRCMP_EQUAL("to-out\n", r.out.c_str());
  CHECK(contains(r.err, "to-err\n"));
  CHECK_FALSE(contains(r.err, "to-out"));
}

TEST(WithVcan, ArgumentsWorkingDirectoryAndEnvironmentArrive) {
  const std::string awkward = "two words, a 'quote' and $HOME";
  const auto r = run_command("cd /tmp && DIVEPILOT_PROBE='x y' " + kRunner +
                             " -- sh -c 'pwd; printf \"[%s]\\n\" \"$1\"; echo \"$DIVEPILOT_PROBE\"' sh " +
                             shell_quote(awkward));
  CHECK_EQUAL_TEXT(0, r.exit_status, r.err.c_str());
  STRCMP_EQUAL(("/tmp\n[" + awkward + "]\nx y\n").c_str(), r.out.c_str());
}

TEST(WithVcan, SeveralInterfacesAreAllUp) {
  const auto r = run_command(kRunner + " --iface vcan0 --iface vcan7 -- sh -c "
                                       "'ip -o link show dev vcan0; ip -o link show dev vcan7'");
  CHECK_EQUAL_TEXT(0, r.exit_status, r.err.c_str());
  CHECK(contains(r.out, "vcan0: <NOARP,UP,LOWER_UP>"));
  CHECK(contains(r.out, "vcan7: <NOARP,UP,LOWER_UP>"));
}

TEST(WithVcan, HangingCommandIsKilledAtTheTimeout) {
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_command(kRunner + " --timeout 2 -- sleep 120");
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK_EQUAL(124, r.exit_status);
  CHECK_TEXT(contains(r.err, "timed out after 2 s"), r.err.c_str());
  // Functional bound, not a timing claim: it must not have waited for the sleep.
  CHECK_TEXT(took < 60.0, std::to_string(took).c_str());
}

TEST(WithVcan, LeavesNoTemporaryFilesOrProcesses) {
  const std::string dir = divepilot::test::make_temp_dir();
  const auto r = run_command("TMPDIR=" + shell_quote(dir) + " " + kRunner + " -- true");
  CHECK_EQUAL(0, r.exit_status);
  DIR* d = opendir(dir.c_str());
  CHECK(d != nullptr);
  int entries = 0;
  while (dirent* e = readdir(d)) {
    if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") ++entries;
  }
  closedir(d);
  CHECK_EQUAL(0, entries);
  CHECK_EQUAL(0, processes_mentioning(dir));
  divepilot::test::remove_tree(dir);
}

TEST(WithVcan, BadUsageExitsTwoWithAReason) {
  auto r = run_command(kRunner + " --timeout soon -- true");
  CHECK_EQUAL(2, r.exit_status);
  CHECK(contains(r.err, "--timeout: 'soon' is not a whole number of seconds"));
  r = run_command(kRunner + " --iface");
  CHECK_EQUAL(2, r.exit_status);
  r = run_command(kRunner);
  CHECK_EQUAL(2, r.exit_status);
  CHECK(contains(r.err, "no COMMAND given"));
}

TEST(WithVcan, NativeModeIsUsedExactlyWhenTheKernelHasCan) {
  const bool kernel_has_can = run_command("grep -q '^CAN_RAW ' /proc/net/protocols || "
                                          "{ modprobe -q can-raw 2>/dev/null && grep -q '^CAN_RAW ' /proc/net/protocols; }")
                                  .exit_status == 0;
  const auto r = run_command(kRunner + " --mode native -- true");
  if (kernel_has_can) {
    CHECK_EQUAL_TEXT(0, r.exit_status, r.err.c_str());
    CHECK(contains(r.err, "native vcan:"));
  } else {
    CHECK_EQUAL(125, r.exit_status);
    CHECK_TEXT(contains(r.err, "this kernel has no CAN support"), r.err.c_str());
  }
}
