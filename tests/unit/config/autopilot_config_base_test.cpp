// A configuration built on another (top-level `base = "FILE"`, app/config/base_files.hpp): the
// variant's keys win, the rest comes from the base, tables merge key by key, a bad value in the
// base is reported at the base's own file and line, and a bad base is one line at the `base` key.
// (Every kind of wrong base file is checked on the shared code by the scenario tests,
// tests/unit/sil/scenario_base_test.cpp.)
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/config/autopilot_config.hpp"
#include "autopilot/law_table.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::app::config;
namespace fs = std::filesystem;

namespace {

// 8 lines (the line numbers matter to the messages checked below).
const std::string kBase =
    "[autopilot]\n"                   // 1
    "law = \"pid_cascade\"\n"         // 2
    "[guidance]\n"                    // 3
    "enabled = true\n"                // 4
    "lambda_rad_s = 1.0\n"            // 5
    "max_depth_rate_m_s = 0.4\n"      // 6
    "[envelope]\n"                    // 7
    "max_depth_m = 80.0\n";           // 8

}  // namespace

TEST_GROUP(AutopilotConfigBase) {
  fs::path dir;
  void setup() override {
    dir = fs::temp_directory_path() / ("divepilot_config_base_test_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    write("base.autopilot.toml", kBase);
  }
  void teardown() override {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
};

TEST(AutopilotConfigBase, TheVariantWinsAndTheRestComesFromTheBase) {
  const std::string v = write("raw.autopilot.toml", "base = \"base.autopilot.toml\"\n[guidance]\nenabled = false\n");
  AutopilotConfig c;
  const LoadResult r = load_autopilot_config(v, c);
  CHECK_TEXT(r.ok, r.message.c_str());
  CHECK_FALSE(c.guidance.enabled);                    // the variant's
  DOUBLES_EQUAL(1.0, c.guidance.lambda_rad_s, 0.0);   // the same table, from the base
  DOUBLES_EQUAL(0.4, c.guidance.max_depth_rate_m_s, 0.0);
  DOUBLES_EQUAL(80.0, c.envelope.max_depth_m, 0.0);   // another table, from the base
  CHECK(c.law == divepilot::autopilot::law_id<divepilot::control::PidCascadeLaw>);
  CHECK(r.resolved_json.find("\"base\"") == std::string::npos);  // not a key of the configuration
}

TEST(AutopilotConfigBase, ABadValueInTheBaseIsReportedAtTheBasesLine) {
  write("bad.autopilot.toml", "[guidance]\nlambda_rad_s = -1.0\n");
  const std::string v = write("v.autopilot.toml", "base = \"bad.autopilot.toml\"\n[envelope]\nmax_depth_m = 50.0\n");
  AutopilotConfig c;
  const LoadResult r = load_autopilot_config(v, c);
  CHECK_FALSE(r.ok);
  STRCMP_CONTAINS(((dir / "bad.autopilot.toml").string() + ":2: key 'guidance.lambda_rad_s' = -1: out of range").c_str(),
                  r.message.c_str());
}

TEST(AutopilotConfigBase, ABadBaseIsOneLineAtTheBaseKey) {
  AutopilotConfig c;
  const std::string accepted =
      "; accepted an autopilot configuration (TOML), its path relative to the folder of the file that names it";
  std::string v = write("v.autopilot.toml", "# a variant\nbase = \"nope.toml\"\n");
  LoadResult r = load_autopilot_config(v, c);
  STRCMP_EQUAL((v + ":2: key 'base' = \"nope.toml\": no such file (" + (dir / "nope.toml").string() + ")" + accepted)
                   .c_str(),
               r.message.c_str());
  v = write("v.autopilot.toml", "base = 3\n");
  r = load_autopilot_config(v, c);
  STRCMP_EQUAL((v + ":1: key 'base' = 3: not a string" + accepted).c_str(), r.message.c_str());
  fs::create_directories(dir / "adir");
  v = write("v.autopilot.toml", "base = \"adir\"\n");
  r = load_autopilot_config(v, c);
  STRCMP_CONTAINS("a directory", r.message.c_str());
  write("a.autopilot.toml", "base = \"b.autopilot.toml\"\n");
  write("b.autopilot.toml", "base = \"a.autopilot.toml\"\n");
  r = load_autopilot_config((dir / "a.autopilot.toml").string(), c);
  STRCMP_CONTAINS("the chain of bases is a cycle", r.message.c_str());
  CHECK(r.message.find('\n') == std::string::npos);
}

TEST(AutopilotConfigBase, InlineTextFindsItsBaseInTheFolderOfItsSourceName) {
  AutopilotConfig c;
  const LoadResult r = parse_autopilot_config("base = \"base.autopilot.toml\"\n", (dir / "inline").string(), c);
  CHECK_TEXT(r.ok, r.message.c_str());
  CHECK(c.guidance.enabled);
}
