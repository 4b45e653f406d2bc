// The one TOML reader: its message format ("FILE:LINE: key 'K' = VALUE: REASON; accepted RANGE"),
// the files it refuses before parsing, unknown keys found through dotted and single-key readers,
// and the resolved values it records for --check --json.
#include <fstream>
#include <string>

#include "app/config/toml_reader.hpp"
#include "run_command.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::app::config::ConfigError;
using divepilot::app::config::TomlReader;

namespace {

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_GROUP(TomlReader){};

TEST(TomlReader, EveryWrongValueHasTheOneFormat) {
  const toml::table t = TomlReader::parse_text("[a]\nx = 3.5\ns = \"far\"\nn = nan\ni = 2.5\nb = 1\nv = [1, \"two\"]\n", "f.toml");
  TomlReader r(t, "f.toml");
  STRCMP_EQUAL("f.toml:2: key 'a.x' = 3.5: out of range; accepted 0 .. 1",
               error_of([&] { (void)r.number("a.x", 0.0, 1.0); }).c_str());
  STRCMP_EQUAL("f.toml:2: key 'a.x' = 3.5: out of range; accepted 0 .. 1 m (below the keel)",
               error_of([&] { (void)r.number_or("a.x", 0.5, 0.0, 1.0, "0 .. 1 m (below the keel)"); }).c_str());
  STRCMP_EQUAL("f.toml:3: key 'a.s' = \"far\": not a number; accepted -1 .. 1",
               error_of([&] { (void)r.number("a.s", -1.0, 1.0); }).c_str());
  STRCMP_EQUAL("f.toml:4: key 'a.n' = nan: not a finite number; accepted -1 .. 1",
               error_of([&] { (void)r.number("a.n", -1.0, 1.0); }).c_str());
  STRCMP_EQUAL("f.toml:5: key 'a.i' = 2.5: not an integer; accepted an integer 0 .. 9",
               error_of([&] { (void)r.integer("a.i", 0, 9); }).c_str());
  STRCMP_EQUAL("f.toml:6: key 'a.b' = 1: not a boolean; accepted true, false",
               error_of([&] { (void)r.boolean_or("a.b", false); }).c_str());
  STRCMP_EQUAL("f.toml:3: key 'a.s' = \"far\": not one of the accepted values; accepted \"near\", \"mid\"",
               error_of([&] { (void)r.choice("a.s", {"near", "mid"}); }).c_str());
  STRCMP_EQUAL("f.toml:7: key 'a.v' = [1, \"two\"]: element 1 is not a number; accepted an array of 2 numbers, each 0 .. 5",
               error_of([&] { (void)r.numbers("a.v", 2, 2, 0.0, 5.0); }).c_str());
  // Absent: the line is the table's, no value.
  STRCMP_EQUAL("f.toml:1: key 'a.missing': missing (required); accepted 0 .. 1",
               error_of([&] { (void)r.number("a.missing", 0.0, 1.0); }).c_str());
}

TEST(TomlReader, ASubTableReaderNamesTheFullKey) {
  const toml::table t = TomlReader::parse_text("[[fault]]\nkind = \"x\"\n\n[[fault]]\nstart_s = -1\n", "f.toml");
  TomlReader root(t, "f.toml");
  std::vector<TomlReader> faults = root.tables("fault");
  LONGS_EQUAL(2, faults.size());
  STRCMP_EQUAL("f.toml:5: key 'fault[1].start_s' = -1: out of range; accepted 0 .. 10",
               error_of([&] { (void)faults[1].number("start_s", 0.0, 10.0); }).c_str());
}

TEST(TomlReader, UnknownKeysAreFoundBelowDottedReadsWithTheKnownOnes) {
  const toml::table t = TomlReader::parse_text("[smc]\nkn_rad = 1\n[safety.depth]\nmax_m = 10\nmin_mm = 1\n[app]\nz = 1\n", "f.toml");
  TomlReader r(t, "f.toml");
  (void)r.number_or("smc.kn_rad", 0.0, 0.0, 10.0);
  (void)r.number_or("smc.phi", 0.0, 0.0, 10.0);  // known, absent
  (void)r.number_or("safety.depth.max_m", 0.0, 0.0, 100.0);
  (void)r.number_or("safety.depth.min_m", 0.0, -1.0, 0.0);
  r.skip("app");
  STRCMP_EQUAL("f.toml:5: key 'safety.depth.min_mm' = 1: unknown key; accepted the keys of [safety.depth]: max_m, min_m",
               error_of([&] { r.finish(); }).c_str());
  // A whole table nobody asked for is one unknown key at its level.
  const toml::table u = TomlReader::parse_text("[smc]\nkn_rad = 1\n[smcc]\nkn_rad = 1\n", "g.toml");
  TomlReader s(u, "g.toml");
  (void)s.number_or("smc.kn_rad", 0.0, 0.0, 10.0);
  STRCMP_EQUAL("g.toml:3: key 'smcc': unknown key; accepted the keys of the top level: smc",
               error_of([&] { s.finish(); }).c_str());
}

TEST(TomlReader, TheResolvedTableHoldsTheFilesValuesAndTheDefaults) {
  const toml::table t = TomlReader::parse_text("[a]\nx = 0.25\nleg = [{ d = 1 }]\n", "f.toml");
  toml::table resolved;
  TomlReader r(t, "f.toml", {}, &resolved);
  (void)r.number_or("a.x", 1.0, 0.0, 1.0);
  (void)r.number_or("a.y", 0.75, 0.0, 1.0);
  (void)r.choice_or("a.mode", "fast", {"fast", "slow"});
  (void)r.number_or("a.leg[0].d", 0.0, 0.0, 5.0);
  DOUBLES_EQUAL(0.25, resolved.at_path("a.x").value_or(-1.0), 0.0);
  DOUBLES_EQUAL(0.75, resolved.at_path("a.y").value_or(-1.0), 0.0);
  STRCMP_EQUAL("fast", resolved.at_path("a.mode").value_or(std::string()).c_str());
  DOUBLES_EQUAL(1.0, resolved.at_path("a.leg[0].d").value_or(-1.0), 0.0);
}

TEST(TomlReader, FilesThatAreNotTomlAreRefusedBeforeParsing) {
  const std::string dir = divepilot::test::make_temp_dir();
  std::ofstream(dir + "/empty.toml").close();
  std::ofstream(dir + "/binary.toml", std::ios::binary) << std::string("ab\0cd", 5);
  std::ofstream(dir + "/comments.toml") << "# only a comment\n";
  std::ofstream(dir + "/bad.toml") << "x = \n";
  STRCMP_EQUAL((dir + ": a directory, not a TOML file").c_str(),
               error_of([&] { (void)TomlReader::parse_file(dir); }).c_str());
  STRCMP_EQUAL((dir + "/absent.toml: no such file").c_str(),
               error_of([&] { (void)TomlReader::parse_file(dir + "/absent.toml"); }).c_str());
  STRCMP_EQUAL((dir + "/empty.toml: the file is empty; accepted a TOML file").c_str(),
               error_of([&] { (void)TomlReader::parse_file(dir + "/empty.toml"); }).c_str());
  STRCMP_EQUAL((dir + "/binary.toml: a binary file, not TOML (a NUL byte at offset 2)").c_str(),
               error_of([&] { (void)TomlReader::parse_file(dir + "/binary.toml"); }).c_str());
  CHECK(TomlReader::parse_file(dir + "/comments.toml").empty());  // a file of comments is a choice of defaults
  const std::string syntax = error_of([&] { (void)TomlReader::parse_file(dir + "/bad.toml"); });
  CHECK_TEXT(syntax.rfind(dir + "/bad.toml:1: TOML syntax error: ", 0) == 0, syntax.c_str());
  STRCMP_EQUAL("an empty file name; accepted the path of a TOML file", error_of([&] { (void)TomlReader::parse_file(""); }).c_str());
  divepilot::test::remove_tree(dir);
}
