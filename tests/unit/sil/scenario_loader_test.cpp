#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "physics/toml_reader.hpp"
#include "physics/scenario.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;
using namespace divepilot::sil::test;

namespace {

// Writes a scenario into a temporary folder beside a copy of the shipped vehicle file.
std::string write_scenario(const std::string& name, const std::string& body) {
  const auto dir = scratch_dir("divepilot_sil_loader_test");
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(sil_path("vehicles/remus100.toml"), dir / "remus100.toml",
                             std::filesystem::copy_options::overwrite_existing);
  const auto path = dir / name;
  std::ofstream(path) << body;
  return path.string();
}

const std::string kMinimal =
    "[scenario]\nname = \"t\"\nduration_s = 10.0\nseed = 1\n"
    "[vehicle]\nfile = \"remus100.toml\"\n"
    "[initial]\nz_m = 10.0\n";

std::string error_of(const std::string& path) {
  try {
    (void)load_scenario(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_GROUP(ScenarioLoader){};

TEST(ScenarioLoader, ShippedScenariosLoad) {
  const Scenario s = load_scenario(sil_path("scenarios/open-loop-remus100.toml"));
  STRCMP_EQUAL("remus100", s.vehicle.kind.c_str());
  DOUBLES_EQUAL(299.0, s.vehicle.remus100.buoyancy_N, 0.0);  // the scenario's trim overrides 308 N
  DOUBLES_EQUAL(10.0, s.initial_state[state_index::z], 0.0);
  DOUBLES_EQUAL(15.0 * 3.141592653589793 / 180.0, s.servo.limit_rad, 1e-12);
  DOUBLES_EQUAL(22.0, s.seabed.depth_m(80.0), 0.0);
  LONGS_EQUAL(1, s.mission.size());
  const Scenario w = load_scenario(sil_path("scenarios/waves-remus100.toml"));
  CHECK(w.waves.kind == WaveConfig::Kind::pierson_moskowitz);
  LONGS_EQUAL(30, w.waves.components);
}

TEST(ScenarioLoader, MinimalScenarioTakesDefaults) {
  const Scenario s = load_scenario(write_scenario("minimal.toml", kMinimal));
  DOUBLES_EQUAL(50.0, s.control_rate_hz, 0.0);
  LONGS_EQUAL(4, s.substeps);
  DOUBLES_EQUAL(308.0, s.vehicle.remus100.buoyancy_N, 0.0);
  CHECK(s.waves.kind == WaveConfig::Kind::none);
}

TEST(ScenarioLoader, OutOfRangeNamesFileLineKeyValueAndRange) {
  const std::string path = write_scenario("range.toml", kMinimal + "[actuators.stern_plane]\nlimit_rad = 2.0\n");
  const std::string e = error_of(path);
  CHECK_TEXT(contains(e, path + ":10:"), e.c_str());
  CHECK_TEXT(contains(e, "'actuators.stern_plane.limit_rad'"), e.c_str());
  CHECK_TEXT(contains(e, "= 2"), e.c_str());
  CHECK_TEXT(contains(e, ": out of range; accepted 0 .. 1.6"), e.c_str());
}

TEST(ScenarioLoader, UnknownKeyIsNamed) {
  const std::string e = error_of(write_scenario("unknown.toml", kMinimal + "depht_m = 3\n"));
  CHECK_TEXT(contains(e, "key 'initial.depht_m' = 3: unknown key; accepted the keys of [initial]: plane_rad, q_rad_s, rpm, theta_rad, u_m_s, w_m_s, x_m, z_m"), e.c_str());
}

TEST(ScenarioLoader, MissingKeyIsNamed) {
  const std::string e = error_of(write_scenario("missing.toml", "[scenario]\nname = \"t\"\nduration_s = 1.0\n"));
  CHECK_TEXT(contains(e, "key 'scenario.seed': missing (required); accepted an integer 0 .. "), e.c_str());
}

TEST(ScenarioLoader, WrongTypeAndBadChoiceAreNamed) {
  CHECK(contains(error_of(write_scenario("type.toml", kMinimal + "x_m = \"far\"\n")), "'initial.x_m' = \"far\": not a number; accepted -10000000 .. 10000000"));
  const std::string e = error_of(write_scenario("choice.toml", kMinimal + "[environment.waves]\nmodel = \"jonswap\"\n"));
  CHECK_TEXT(contains(e, "not one of the accepted values; accepted \"none\", \"pierson_moskowitz\", \"regular\""), e.c_str());
}

TEST(ScenarioLoader, KeysOfTheOtherWaveModelAreUnknown) {
  const std::string e = error_of(write_scenario(
      "wavekeys.toml", kMinimal + "[environment.waves]\nmodel = \"regular\"\namplitude_m = 0.5\nfrequency_rad_s = 1.0\n"
                                  "significant_height_m = 1.0\n"));
  CHECK_TEXT(contains(e, "'environment.waves.significant_height_m'"), e.c_str());
}

TEST(ScenarioLoader, VehicleFileErrorsNameTheVehicleFile) {
  const std::string vehicle = write_scenario("bad_vehicle.toml", "model = \"remus100\"\nname = \"x\"\n");
  const std::string e = error_of(write_scenario("uses_bad.toml",
                                                "[scenario]\nname = \"t\"\nduration_s = 1.0\nseed = 1\n[vehicle]\nfile = \"bad_vehicle.toml\"\n[initial]\nz_m = 1.0\n"));
  CHECK_TEXT(contains(e, vehicle + ":"), e.c_str());
  CHECK_TEXT(contains(e, "key 'mass_properties': missing (required); accepted a table [mass_properties]"), e.c_str());
}

TEST(ScenarioLoader, WrongSignCoefficientIsRejected) {
  std::ifstream in(sil_path("vehicles/remus100.toml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("Zww = -131.0"), 12, "Zww = +131.0");
  const std::string path = write_scenario("flipped.toml", text);
  try {
    (void)load_vehicle_file(path);
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK_TEXT(contains(e.what(), "'drag.Zww' = 131: out of range; accepted -100000 .. 0"), e.what());
  }
}

TEST(ScenarioLoader, MissionTimesMustIncrease) {
  const std::string e = error_of(write_scenario(
      "mission.toml", kMinimal + "[[mission.setpoint]]\nt_s = 5.0\ndepth_m = 10.0\n[[mission.setpoint]]\nt_s = 2.0\ndepth_m = 15.0\n"));
  CHECK_TEXT(contains(e, "'mission.setpoint[1].t_s' = 2"), e.c_str());
}

// Yang2016's 30 % uncertainty: each hydrodynamic coefficient within ±30 % of the file, reproducible
// from the seed, different for another seed; Cristi1990's named scaling (Muuds × 2) on top.
TEST(ScenarioLoader, PerturbationIsBoundedSeededAndNamed) {
  const std::string body = kMinimal + "[vehicle.perturbation]\nrandom_percent = 30.0\nseed = 7\n[vehicle.perturbation.scale]\nMuuds = 2.0\n";
  const Scenario a = load_scenario(write_scenario("pert.toml", body));
  const Scenario b = load_scenario(write_scenario("pert.toml", body));
  Remus100Parameters nominal = a.nominal_vehicle.remus100, truth = a.vehicle.remus100;
  int moved = 0;
  for (const auto& [cname, member] : remus100_coefficient_names()) {
    const std::string name = cname;
    if (name == "zG_m") continue;
    double ratio = truth.*member / (nominal.*member);
    if (name == "Muuds") ratio /= 2.0;
    CHECK_TEXT(ratio >= 0.7 && ratio <= 1.3, name.c_str());
    if (std::abs(ratio - 1.0) > 0.01) ++moved;
    DOUBLES_EQUAL(truth.*member, b.vehicle.remus100.*member, 0.0);
  }
  CHECK(moved > 12);
  DOUBLES_EQUAL(nominal.mass_kg, truth.mass_kg, 0.0);
  const Scenario c = load_scenario(write_scenario("pert8.toml", kMinimal + "[vehicle.perturbation]\nrandom_percent = 30.0\nseed = 8\n"));
  CHECK(c.vehicle.remus100.Muw != a.vehicle.remus100.Muw);
  CHECK(contains(error_of(write_scenario("pertbad.toml", kMinimal + "[vehicle.perturbation.scale]\nMfoo = 2.0\n")),
                 "key 'vehicle.perturbation': scale.Mfoo is not a coefficient of a remus100 model; accepted the names of"));
}

// The shipped vehicle file holds Prestero's REMUS 100 set. The values are copied here from
// T. Prestero, "Verification of a six-degree of freedom simulation model for the REMUS autonomous
// underwater vehicle", MSc thesis, MIT/WHOI 2001: mass properties (Tables A.1-A.4), added mass
// (Tables C.5-C.6), drag (Table C.2), body and fin lift (Tables C.4, C.8, C.10), all in SI units.
// Where sources disagree the thesis' tabulated value is kept (Zww = -131 kg/m, not the -1310 some
// codes use: a cross-flow drag estimate, 0.5 rho Cdc times the projected area, is of order -130;
// buoyancy 308 N as measured, 9 N above the 299 N weight). The propeller coefficient gives 3.87 N
// of thrust at 1500 rpm (c n|n|, n in rad/s).
TEST(ScenarioLoader, ShippedVehicleMatchesPresterosReferenceSet) {
  struct Reference {
    const char* name;
    double value;
  };
  constexpr Reference kPrestero2001[] = {
      {"Xudot", -0.93}, {"Zwdot", -35.5}, {"Zqdot", -1.93}, {"Mwdot", -1.93}, {"Mqdot", -4.88},  {"Xuu", -1.62},
      {"Zww", -131.0},  {"Zqq", -0.632},  {"Mww", 3.18},    {"Mqq", -188.0},  {"Xwq", -35.5},    {"Xqq", -1.93},
      {"Zuw", -28.6},   {"Zuq", -5.22},   {"Muw", 24.0},    {"Muq", -2.0},    {"Zuuds", -9.64},  {"Muuds", -6.15},
  };
  const Remus100Parameters p = shipped_remus100();
  auto member_of = [](const std::string& key) {
    for (const auto& c : remus100_coefficient_names()) {
      if (key == c.name) return c.member;
    }
    FAIL(key.c_str());
    return &Remus100Parameters::Xuu;
  };
  for (const Reference& r : kPrestero2001) DOUBLES_EQUAL(r.value, p.*member_of(r.name), 0.0);
  DOUBLES_EQUAL(30.48, p.mass_kg, 0.0);
  DOUBLES_EQUAL(299.0, p.weight_N, 0.0);
  DOUBLES_EQUAL(308.0, p.buoyancy_N, 0.0);
  DOUBLES_EQUAL(0.0196, p.zG_m, 0.0);
  DOUBLES_EQUAL(3.45, p.Iyy_kg_m2, 0.0);
  DOUBLES_EQUAL(1.569759e-4, p.thrust_coeff, 0.0);
  DOUBLES_EQUAL(0.0, p.xB_m, 0.0);
}
