#include <filesystem>
#include <fstream>
#include <string>

#include "physics/toml_reader.hpp"
#include "physics/scenario.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

// `[scenario] base = "FILE"` (physics/scenario_document.hpp): a scenario built on another. Tables
// merge at every depth, arrays (of tables too) and values replace, relative paths belong to the
// file that sets them, messages name the file and line a value came from, and every kind of bad
// base is its own one-line error at the `base` key.

using namespace divepilot::sil;
using namespace divepilot::sil::test;
namespace fs = std::filesystem;

namespace {

// 26 lines (the line numbers matter to the messages checked below).
const std::string kBase =
    "[scenario]\n"                                                // 1
    "name = \"base\"\n"                                           // 2
    "duration_s = 100.0\n"                                        // 3
    "seed = 7\n"                                                  // 4
    "[vehicle]\n"                                                 // 5
    "file = \"remus100.toml\"\n"                                  // 6
    "buoyancy_N = 299.0\n"                                        // 7
    "[initial]\n"                                                 // 8
    "z_m = 2.0\n"                                                 // 9
    "[sensors.depth]\n"                                           // 10
    "rate_hz = 10.0\n"                                            // 11
    "noise_sd_m = 0.02\n"                                         // 12
    "[environment.seabed]\n"                                      // 13
    "points = [[0.0, 40.0], [200.0, 38.0]]\n"                     // 14
    "[[mission.setpoint]]\n"                                      // 15
    "t_s = 0.0\n"                                                 // 16
    "depth_m = 10.0\n"                                            // 17
    "[[mission.setpoint]]\n"                                      // 18
    "t_s = 50.0\n"                                                // 19
    "depth_m = 20.0\n"                                            // 20
    "[[fault]]\n"                                                 // 21
    "kind = \"servo_jam\"\nstart_s = 60.0\n"                      // 22, 23
    "[[fault]]\n"                                                 // 24
    "kind = \"thruster_loss\"\nstart_s = 70.0\n";                 // 25, 26

class Folder {
 public:
  Folder() : dir_(scratch_dir("divepilot_sil_base_test")) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  Folder(const Folder&) = delete;
  Folder& operator=(const Folder&) = delete;

  // Writes `rel` (creating its folders) and returns its path.
  std::string write(const std::string& rel, const std::string& text) const {
    const fs::path p = dir_ / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  // The shipped REMUS 100 vehicle file at `rel`.
  void vehicle(const std::string& rel) const {
    fs::create_directories((dir_ / rel).parent_path());
    fs::copy_file(sil_path("vehicles/remus100.toml"), dir_ / rel, fs::copy_options::overwrite_existing);
  }
  [[nodiscard]] std::string path(const std::string& rel) const { return (dir_ / rel).lexically_normal().string(); }

 private:
  fs::path dir_;
};

std::string error_of(const std::string& path) {
  try {
    (void)load_scenario(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_GROUP(ScenarioBase) {
  Folder* folder = nullptr;
  void setup() override {
    folder = new Folder;
    folder->vehicle("remus100.toml");
    folder->write("base.toml", kBase);
  }
  void teardown() override { delete folder; }
};

TEST(ScenarioBase, AScalarOverridesTheBase) {
  const Scenario s = load_scenario(folder->write("d.toml", "[scenario]\nbase = \"base.toml\"\nname = \"derived\"\n"));
  STRCMP_EQUAL("derived", s.name.c_str());
  DOUBLES_EQUAL(100.0, s.duration_s, 0.0);  // the rest of [scenario] is the base's
  LONGS_EQUAL(7, s.seed);
  LONGS_EQUAL(1, s.bases.size());
  STRCMP_EQUAL(folder->path("base.toml").c_str(), s.bases[0].c_str());
  DOUBLES_EQUAL(299.0, s.vehicle.remus100.buoyancy_N, 0.0);
}

TEST(ScenarioBase, TablesMergeAtEveryDepth) {
  const Scenario s = load_scenario(folder->write(
      "d.toml", "[scenario]\nbase = \"base.toml\"\n[sensors.depth]\nnoise_sd_m = 0.05\n[sensors.pitch]\nrate_hz = 25.0\n"
                "[vehicle.perturbation]\nfactor = 2.0\n"));
  DOUBLES_EQUAL(0.05, s.sensors.depth.channel.noise_sd, 0.0);  // overridden
  DOUBLES_EQUAL(10.0, s.sensors.depth.channel.rate_hz, 0.0);   // the base's, beside it
  DOUBLES_EQUAL(25.0, s.sensors.pitch.rate_hz, 0.0);           // a table the base lacks
  DOUBLES_EQUAL(299.0, s.vehicle.remus100.buoyancy_N, 0.0);    // [vehicle] keeps the base's keys
  DOUBLES_EQUAL(2.0 * s.nominal_vehicle.remus100.Zww, s.vehicle.remus100.Zww, 1e-9);
  DOUBLES_EQUAL(2.0, s.initial_state[state_index::z], 0.0);
}

TEST(ScenarioBase, ArraysAndArraysOfTablesReplaceTheBaseWhole) {
  const Scenario s = load_scenario(folder->write(
      "d.toml", "[scenario]\nbase = \"base.toml\"\n[environment.seabed]\npoints = [[0.0, 30.0], [10.0, 31.0], [20.0, 32.0]]\n"
                "[[mission.setpoint]]\nt_s = 0.0\ndepth_m = 5.0\n"
                "[[fault]]\nkind = \"sensor_dropout\"\ndevice = \"pressure\"\nstart_s = 80.0\n"));
  LONGS_EQUAL(1, s.mission.size());
  DOUBLES_EQUAL(5.0, *s.mission[0].depth_m, 0.0);
  LONGS_EQUAL(1, s.faults.size());
  CHECK(s.faults[0].kind == FaultKind::sensor_dropout);
  LONGS_EQUAL(3, s.seabed.points().size());
  // Without its own [[fault]] a derived file keeps the base's, with the base's file:line.
  const Scenario k = load_scenario(folder->write("k.toml", "[scenario]\nbase = \"base.toml\"\n"));
  LONGS_EQUAL(2, k.faults.size());
  STRCMP_EQUAL((folder->path("base.toml") + ":22: fault[0]").c_str(), k.faults[0].where.c_str());
  LONGS_EQUAL(2, k.mission.size());
}

TEST(ScenarioBase, RelativePathsBelongToTheFileThatSetsThem) {
  // common/base.toml names its vehicle, seabed CSV and autopilot configuration beside itself.
  folder->vehicle("common/vehicles/remus100.toml");
  folder->write("common/seabed.csv", "x_m,depth_m\n0,50\n100,45\n");
  folder->write("common/ap.autopilot.toml", "# the test only needs the file to exist\n");
  folder->write("own.autopilot.toml", "# the derived file's own\n");
  std::string common = kBase;
  common.replace(common.find("file = \"remus100.toml\""), 22, "file = \"vehicles/remus100.toml\"");
  common.replace(common.find("points = [[0.0, 40.0], [200.0, 38.0]]"), 37, "csv = \"seabed.csv\"");
  folder->write("common/base.toml", common + "[autopilot]\nconfig = \"ap.autopilot.toml\"\n");
  const Scenario s = load_scenario(folder->write("d.toml", "[scenario]\nbase = \"common/base.toml\"\n"));
  STRCMP_EQUAL(folder->path("common/vehicles/remus100.toml").c_str(), s.nominal_vehicle.file.c_str());
  STRCMP_EQUAL(folder->path("common/ap.autopilot.toml").c_str(), s.autopilot_config.c_str());
  DOUBLES_EQUAL(45.0, s.seabed.depth_m(100.0), 0.0);
  // A path the derived file sets itself is relative to the derived file.
  const Scenario o = load_scenario(
      folder->write("o.toml", "[scenario]\nbase = \"common/base.toml\"\n[autopilot]\nconfig = \"own.autopilot.toml\"\n"));
  STRCMP_EQUAL(folder->path("own.autopilot.toml").c_str(), o.autopilot_config.c_str());
  STRCMP_EQUAL(folder->path("common/vehicles/remus100.toml").c_str(), o.nominal_vehicle.file.c_str());
  // The same name beside the derived file is not what the base meant: it is not there.
  const std::string e = error_of(folder->write("m.toml", "[scenario]\nbase = \"common/base.toml\"\n[autopilot]\nconfig = \"ap.autopilot.toml\"\n"));
  CHECK_TEXT(contains(e, folder->path("m.toml") + ":4: key 'autopilot.config' = \"ap.autopilot.toml\": no such file"), e.c_str());
}

TEST(ScenarioBase, AChainOfThreeFiles) {
  // top.toml -> mid/mid.toml -> ../base.toml (relative to mid/, where it is named).
  folder->write("mid/mid.toml", "[scenario]\nbase = \"../base.toml\"\nname = \"mid\"\nduration_s = 80.0\n"
                                "[sensors.depth]\nrate_hz = 20.0\n");
  const Scenario s = load_scenario(folder->write("top.toml", "[scenario]\nbase = \"mid/mid.toml\"\nname = \"top\"\n"
                                                             "[sensors.depth]\nnoise_sd_m = 0.1\n"));
  STRCMP_EQUAL("top", s.name.c_str());                       // top wins
  DOUBLES_EQUAL(80.0, s.duration_s, 0.0);                    // mid over base
  LONGS_EQUAL(7, s.seed);                                    // base
  DOUBLES_EQUAL(20.0, s.sensors.depth.channel.rate_hz, 0.0);  // mid
  DOUBLES_EQUAL(0.1, s.sensors.depth.channel.noise_sd, 0.0);  // top
  LONGS_EQUAL(2, s.bases.size());
  STRCMP_EQUAL(folder->path("mid/mid.toml").c_str(), s.bases[0].c_str());
  STRCMP_EQUAL(folder->path("base.toml").c_str(), s.bases[1].c_str());
}

TEST(ScenarioBase, MessagesNameTheFileAndLineTheValueCameFrom) {
  std::string bad = kBase;
  bad.replace(bad.find("noise_sd_m = 0.02"), 17, "noise_sd_m = 500");  // line 12, out of range
  folder->write("bad.toml", bad);
  std::string e = error_of(folder->write("d.toml", "[scenario]\nbase = \"bad.toml\"\nname = \"d\"\n"));
  CHECK_TEXT(contains(e, folder->path("bad.toml") + ":12: key 'sensors.depth.noise_sd_m' = 500: out of range; accepted 0 .. 100"), e.c_str());
  // An unknown key is rejected in the merged document and named where it was written.
  e = error_of(folder->write("u.toml", "[scenario]\nbase = \"base.toml\"\n\n[initial]\ndepht_m = 3.0\n"));
  CHECK_TEXT(contains(e, folder->path("u.toml") + ":5: key 'initial.depht_m' = 3: unknown key; accepted the keys of [initial]: "), e.c_str());
  folder->write("ub.toml", kBase + "[actuators]\nservo = 1\n");
  e = error_of(folder->write("v.toml", "[scenario]\nbase = \"ub.toml\"\n"));
  CHECK_TEXT(contains(e, folder->path("ub.toml") + ":28: key 'actuators.servo' = 1: unknown key; accepted the keys of [actuators]: "), e.c_str());
  // `base` anywhere but in [scenario] is an unknown key like any other.
  e = error_of(folder->write("w.toml", "[scenario]\nbase = \"base.toml\"\n[initial]\nbase = \"x\"\n"));
  CHECK_TEXT(contains(e, "key 'initial.base' = \"x\": unknown key"), e.c_str());
}

TEST(ScenarioBase, ACycleIsRejectedNamingTheChain) {
  const std::string a = folder->write("a.toml", "[scenario]\nbase = \"sub/b.toml\"\n");
  const std::string b = folder->write("sub/b.toml", "[scenario]\nname = \"b\"\nbase = \"../a.toml\"\n");
  const std::string e = error_of(a);
  CHECK_TEXT(contains(e, folder->path("sub/b.toml") + ":3: key 'scenario.base' = \"../a.toml\": the chain of bases is a cycle: " +
                             a + " -> " + folder->path("sub/b.toml") + " -> " + folder->path("a.toml") +
                             "; accepted a chain that ends in a file without base"),
             e.c_str());
  const std::string self = folder->write("self.toml", "[scenario]\nbase = \"self.toml\"\n");
  const std::string s = error_of(self);
  CHECK_TEXT(contains(s, self + ":2: key 'scenario.base' = \"self.toml\": the chain of bases is a cycle: " + self + " -> " +
                             folder->path("self.toml")),
             s.c_str());
}

TEST(ScenarioBase, AMissingBaseNamesFileLineAndKey) {
  const std::string d = folder->write("d.toml", "# a comment\n[scenario]\nname = \"d\"\nbase = \"nope.toml\"\n");
  const std::string e = error_of(d);
  STRCMP_EQUAL((d + ":4: key 'scenario.base' = \"nope.toml\": no such file (" + folder->path("nope.toml") +
                "); accepted a scenario file (TOML), its path relative to the folder of the file that names it")
                   .c_str(),
               e.c_str());
}

TEST(ScenarioBase, EveryKindOfWrongBaseHasItsOwnError) {
  fs::create_directories(folder->path("adir"));
  folder->write("empty.toml", "");
  folder->write("blank.toml", "# nothing but a comment\n\n");
  folder->write("binary.toml", std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10));
  folder->write("text.toml", "x_m,depth_m\n0,40\n");
  const std::string prefix = "[scenario]\nbase = ";
  auto error = [&](const std::string& value) { return error_of(folder->write("d.toml", prefix + value + "\n")); };
  const std::string at = folder->path("d.toml") + ":2: key 'scenario.base' = ";
  std::string e = error("\"adir\"");
  CHECK_TEXT(contains(e, at + "\"adir\": a directory (" + folder->path("adir") + "), not a file; accepted a scenario file"), e.c_str());
  e = error("\"empty.toml\"");
  CHECK_TEXT(contains(e, at + "\"empty.toml\": the file is empty (" + folder->path("empty.toml") + "); accepted a scenario file"), e.c_str());
  e = error("\"blank.toml\"");
  CHECK_TEXT(contains(e, at + "\"blank.toml\": defines no keys (" + folder->path("blank.toml") +
                             ": only comments or blank lines); accepted a scenario file"),
             e.c_str());
  e = error("\"binary.toml\"");
  CHECK_TEXT(contains(e, at + "\"binary.toml\": not TOML (" + folder->path("binary.toml") +
                             ": a binary file, not TOML (a NUL byte at offset 7)); accepted a scenario file"),
             e.c_str());
  e = error("\"text.toml\"");
  CHECK_TEXT(contains(e, at + "\"text.toml\": not TOML (" + folder->path("text.toml") + ":1: TOML syntax error: "), e.c_str());
  e = error("42");
  CHECK_TEXT(contains(e, at + "42: not a string; accepted a scenario file"), e.c_str());
  e = error("\"\"");
  CHECK_TEXT(contains(e, at + "\"\": empty; accepted a scenario file"), e.c_str());
}
