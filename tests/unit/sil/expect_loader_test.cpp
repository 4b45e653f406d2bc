#include <filesystem>
#include <fstream>
#include <string>

#include "physics/toml_reader.hpp"
#include "physics/scenario.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

// The scenario's [expect] table (what tools/fault-campaign checks): every key read with its value,
// and the loader's messages (file:line, key, value, accepted range or values) for what it refuses.

using namespace divepilot::sil;
using namespace divepilot::sil::test;

namespace {

std::string write_scenario(const std::string& body) {
  const auto dir = scratch_dir("divepilot_sil_expect_loader_test");
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(sil_path("vehicles/remus100.toml"), dir / "remus100.toml",
                             std::filesystem::copy_options::overwrite_existing);
  const auto path = dir / "e.toml";
  std::ofstream(path) << body;
  return path.string();
}

// 9 lines: [expect] is line 9, its first key line 10.
const std::string kMinimal =
    "[scenario]\nname = \"t\"\nduration_s = 100.0\nseed = 1\n"
    "[vehicle]\nfile = \"remus100.toml\"\n"
    "[initial]\nz_m = 10.0\n"
    "[expect]\n";

std::string error_of(const std::string& body) {
  try {
    (void)load_scenario(write_scenario(kMinimal + body));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_GROUP(ExpectLoader){};

TEST(ExpectLoader, AbsentTableLeavesNothingExpected) {
  const Scenario s = load_scenario(write_scenario(kMinimal.substr(0, kMinimal.size() - 9)));
  CHECK_FALSE(s.expect.present);
  CHECK(s.expect.faults.empty());
  CHECK_FALSE(s.expect.mode.has_value());
}

TEST(ExpectLoader, EveryKeyIsRead) {
  const Scenario s = load_scenario(write_scenario(kMinimal +
                                                  "faults = [\"depth_stale\", \"pressure_node_silent\"]\n"
                                                  "mode = \"ABORT\"\ndegraded = false\ndetect_within_cycles = 12\n"
                                                  "max_depth_margin_m = -0.25\nmin_altitude_m = 2.5\n"));
  CHECK(s.expect.present);
  LONGS_EQUAL(2, s.expect.faults.size());
  STRCMP_EQUAL("depth_stale", s.expect.faults[0].c_str());
  STRCMP_EQUAL("pressure_node_silent", s.expect.faults[1].c_str());
  STRCMP_EQUAL("ABORT", s.expect.mode->c_str());
  CHECK_FALSE(*s.expect.degraded);
  LONGS_EQUAL(12, *s.expect.detect_within_cycles);
  DOUBLES_EQUAL(-0.25, *s.expect.max_depth_margin_m, 0.0);
  DOUBLES_EQUAL(2.5, *s.expect.min_altitude_m, 0.0);
  CHECK_FALSE(s.expect.no_faults.has_value());
}

TEST(ExpectLoader, NoFaultsAndStayingInDepth) {
  const Scenario s = load_scenario(write_scenario(kMinimal + "no_faults = true\nmode = \"DEPTH\"\n"));
  CHECK(*s.expect.no_faults);
  STRCMP_EQUAL("DEPTH", s.expect.mode->c_str());
}

TEST(ExpectLoader, UnknownFaultNameIsRejectedWithTheCatalogue) {
  const std::string e = error_of("faults = [\"depth_stale\", \"depth_lost\"]\n");
  CHECK_TEXT(contains(e, "e.toml:10"), e.c_str());
  CHECK_TEXT(contains(e, "expect.faults"), e.c_str());
  CHECK_TEXT(contains(e, "element 1 = \"depth_lost\" is not a fault"), e.c_str());
  CHECK_TEXT(contains(e, "; accepted depth_stale, depth_frame_errors"), e.c_str());
  CHECK_TEXT(contains(e, "command_not_finite"), e.c_str());  // the last of the 31
}

TEST(ExpectLoader, FaultsMustBeStringsNonEmptyAndDistinct) {
  CHECK(contains(error_of("faults = [3]\n"), "element 0 is not a string"));
  CHECK(contains(error_of("faults = []\n"), "names no fault; accepted at least one of depth_stale"));
  CHECK(contains(error_of("faults = [\"max_depth\", \"max_depth\"]\n"), "element 1 = \"max_depth\" is listed twice"));
}

TEST(ExpectLoader, UnknownModeIsRejectedWithTheAcceptedValues) {
  const std::string e = error_of("mode = \"abort\"\n");
  CHECK_TEXT(contains(e, "e.toml:10"), e.c_str());
  CHECK_TEXT(contains(e, "expect.mode"), e.c_str());
  CHECK_TEXT(contains(e, "= \"abort\": not one of the accepted values; accepted \"DEPTH\", \"PITCH\", \"ALTITUDE\", \"SURFACE\", \"ABORT\""),
             e.c_str());
}

TEST(ExpectLoader, RangesAndTypes) {
  CHECK(contains(error_of("detect_within_cycles = -1\nfaults = [\"depth_stale\"]\n"), "= -1: out of range; accepted an integer 0 .. 1000000"));
  CHECK(contains(error_of("faults = [\"depth_stale\"]\ndetect_within_cycles = 2.5\n"), "= 2.5: not an integer"));
  CHECK(contains(error_of("min_altitude_m = -1.0\n"), "= -1: out of range; accepted 0 .. 1000"));
  CHECK(contains(error_of("degraded = 1\n"), "= 1: not a boolean; accepted true, false"));
  CHECK(contains(error_of("max_depth_margin_m = \"x\"\n"), "= \"x\": not a number"));
}

TEST(ExpectLoader, ContradictionsAndMissingContextAreRejected) {
  CHECK(contains(error_of("faults = [\"depth_stale\"]\nno_faults = true\n"), "no_faults' = true: contradicts faults = [...]; accepted one of no_faults = true and faults = [...]"));
  CHECK(contains(error_of("detect_within_cycles = 10\n"), "needs faults = [...]"));
}

TEST(ExpectLoader, UnknownKeyIsRejected) {
  const std::string e = error_of("mode = \"ABORT\"\nmax_depth_m = 100.0\n");
  CHECK_TEXT(contains(e, "e.toml:11"), e.c_str());
  CHECK_TEXT(contains(e, "expect.max_depth_m"), e.c_str());
}
