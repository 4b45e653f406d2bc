#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "physics/toml_reader.hpp"
#include "physics/scenario.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

// The scenario's [[fault]] tables: every kind with its keys, and the loader's messages
// (file:line, key, value, accepted range or values) for what it refuses.

using namespace divepilot::sil;
using namespace divepilot::sil::test;

namespace {

std::string write_scenario(const std::string& name, const std::string& body) {
  const auto dir = scratch_dir("divepilot_sil_fault_loader_test");
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(sil_path("vehicles/remus100.toml"), dir / "remus100.toml",
                             std::filesystem::copy_options::overwrite_existing);
  const auto path = dir / name;
  std::ofstream(path) << body;
  return path.string();
}

// 7 lines: the first [[fault]] table starts on line 8.
const std::string kMinimal =
    "[scenario]\nname = \"t\"\nduration_s = 100.0\nseed = 1\n"
    "[vehicle]\nfile = \"remus100.toml\"\n"
    "[initial]\nz_m = 10.0\n";

std::string error_of(const std::string& body) {
  try {
    (void)load_scenario(write_scenario("f.toml", kMinimal + body));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

Scenario load(const std::string& body) { return load_scenario(write_scenario("f.toml", kMinimal + body)); }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_GROUP(FaultLoader){};

TEST(FaultLoader, EveryKindLoadsWithItsKeys) {
  const Scenario s = load(
      "[[fault]]\nkind = \"sensor_dropout\"\ndevice = \"pressure\"\nstart_s = 10.0\nduration_s = 5.0\n"
      "[[fault]]\nkind = \"stuck_value\"\ndevice = \"attitude\"\nstart_s = 10.0\n"
      "[[fault]]\nkind = \"nan_payload\"\ndevice = \"attitude\"\nchannel = \"pitch\"\nstart_s = 10.0\n"
      "[[fault]]\nkind = \"bias_step\"\ndevice = \"pressure\"\nbias_m = 5.0\nstart_s = 10.0\n"
      "[[fault]]\nkind = \"noise_burst\"\ndevice = \"attitude\"\nnoise_sd_rad_s = 0.02\nstart_s = 10.0\n"
      "[[fault]]\nkind = \"bad_crc\"\ndevice = \"mission\"\nfraction = 0.25\nstart_s = 10.0\n"
      "[[fault]]\nkind = \"node_silence\"\nnode = \"echo-ahead\"\nheartbeat_only = true\nstart_s = 10.0\n"
      "[[fault]]\nkind = \"servo_jam\"\nstart_s = 10.0\n"
      "[[fault]]\nkind = \"servo_slow\"\nfactor = 20.0\nstart_s = 10.0\n"
      "[[fault]]\nkind = \"thruster_loss\"\nstart_s = 10.0\n"
      "[[fault]]\nkind = \"bus_off\"\nnode = \"stern-servo\"\nstart_s = 10.0\n"
      "[[fault]]\nkind = \"frame_flood\"\nid_range = [0x100, 0x10F]\nframes_per_s = 500.0\nstart_s = 10.0\n"
      "[[fault]]\nkind = \"emcy\"\nnode = \"thruster\"\nerror_code = 0x4210\nstart_s = 10.0\nduration_s = 1.0\n"
      "[[fault]]\nkind = \"mission_silence\"\nstart_s = 10.0\n");
  LONGS_EQUAL(14, s.faults.size());
  for (std::size_t i = 0; i < s.faults.size(); ++i) CHECK(s.faults[i].kind == static_cast<FaultKind>(i));
  DOUBLES_EQUAL(15.0, s.faults[0].end_s, 0.0);
  CHECK(std::isinf(s.faults[1].end_s));  // no duration: to the end
  CHECK(s.faults[0].node == FaultNode::pressure);
  CHECK(s.faults[2].channel == FaultChannel::pitch);
  CHECK(s.faults[3].channel == FaultChannel::depth);  // the device's first channel by default
  DOUBLES_EQUAL(5.0, s.faults[3].bias, 0.0);
  CHECK(s.faults[4].channel == FaultChannel::pitch_rate);
  DOUBLES_EQUAL(0.02, s.faults[4].noise_sd, 0.0);
  CHECK(s.faults[5].node == FaultNode::mission);
  DOUBLES_EQUAL(0.25, s.faults[5].fraction, 0.0);
  CHECK(s.faults[6].heartbeat_only);
  CHECK(s.faults[6].node == FaultNode::echo_ahead);
  DOUBLES_EQUAL(20.0, s.faults[8].factor, 0.0);
  CHECK(s.faults[10].node == FaultNode::stern_servo);
  LONGS_EQUAL(16, s.faults[11].ids.size());
  LONGS_EQUAL(0x10F, s.faults[11].ids.back());
  LONGS_EQUAL(0x4210, s.faults[12].error_code);
  LONGS_EQUAL(0x01, s.faults[12].error_register);  // generic error while a code is set
  CHECK(s.faults[13].node == FaultNode::mission);
  // Every fault has its own random stream, and the seed changes them all.
  CHECK(s.faults[0].seed != s.faults[1].seed);
  const Scenario other = load_scenario(write_scenario("f.toml", kMinimal + "[[fault]]\nkind = \"servo_jam\"\nstart_s = 1.0\n"), 2);
  CHECK(other.faults[0].seed != s.faults[0].seed);
  // Its table's place, for messages about it.
  CHECK_TEXT(contains(s.faults[0].where, "f.toml:10: fault[0]"), s.faults[0].where.c_str());
}

TEST(FaultLoader, AnUnknownKindListsTheKinds) {
  const std::string e = error_of("[[fault]]\nkind = \"gremlin\"\nstart_s = 1.0\n");
  CHECK_TEXT(contains(e, "f.toml:10: key 'fault[0].kind' = \"gremlin\": not one of the accepted values; accepted \"sensor_dropout\""), e.c_str());
  CHECK_TEXT(contains(e, "\"mission_silence\""), e.c_str());
}

TEST(FaultLoader, AMissingKeyIsNamed) {
  std::string e = error_of("[[fault]]\nkind = \"sensor_dropout\"\nstart_s = 1.0\n");
  CHECK_TEXT(contains(e, "key 'fault[0].device': missing (required); accepted \"pressure\""), e.c_str());
  e = error_of("[[fault]]\nkind = \"bias_step\"\ndevice = \"pressure\"\nstart_s = 1.0\n");
  CHECK_TEXT(contains(e, "key 'fault[0].bias_m': missing (required); accepted -1000 .. 1000"), e.c_str());
  e = error_of("[[fault]]\nkind = \"servo_jam\"\n");
  CHECK_TEXT(contains(e, "key 'fault[0].start_s': missing (required); accepted 0 .. 10000000"), e.c_str());
}

TEST(FaultLoader, OutOfRangeValuesNameKeyValueAndRange) {
  std::string e = error_of("[[fault]]\nkind = \"servo_slow\"\nfactor = 0.5\nstart_s = 1.0\n");
  CHECK_TEXT(contains(e, "f.toml:11: key 'fault[0].factor' = 0.5: out of range; accepted 1 .. 1000"), e.c_str());
  e = error_of("[[fault]]\nkind = \"bad_crc\"\ndevice = \"pressure\"\nfraction = 1.5\nstart_s = 1.0\n");
  CHECK_TEXT(contains(e, "'fault[0].fraction' = 1.5: out of range; accepted 0 .. 1"), e.c_str());
  e = error_of("[[fault]]\nkind = \"emcy\"\nnode = \"thruster\"\nerror_code = 70000\nstart_s = 1.0\n");
  CHECK_TEXT(contains(e, "'fault[0].error_code' = 70000: out of range; accepted an integer 0 .. 65535"), e.c_str());
  e = error_of("[[fault]]\nkind = \"servo_jam\"\nstart_s = 100.0\n");  // the scenario lasts 100 s
  CHECK_TEXT(contains(e, "'fault[0].start_s' = 100: not before the end of the scenario: the fault would never act; accepted 0 .. "
                         "scenario.duration_s (100 s), exclusive"), e.c_str());
  e = error_of("[[fault]]\nkind = \"servo_jam\"\nstart_s = 1.0\nduration_s = 0.0\n");
  CHECK_TEXT(contains(e, "'fault[0].duration_s' = 0: not above 0; accepted > 0 s"), e.c_str());
  e = error_of("[[fault]]\nkind = \"bias_step\"\ndevice = \"stern-servo\"\nbias_rad = 0.7\nstart_s = 1.0\n");
  CHECK_TEXT(contains(e, "'fault[0].bias_rad' = 0.7: out of range; accepted -0.6 .. 0.6"), e.c_str());
  e = error_of("[[fault]]\nkind = \"frame_flood\"\nids = [0x100, 0x800]\nframes_per_s = 10.0\nstart_s = 1.0\n");
  CHECK_TEXT(contains(e, "'fault[0].ids' = [0x100, 0x800]: element 1 is not an 11-bit CAN identifier; accepted integers 0 .. 0x7FF"), e.c_str());
  e = error_of("[[fault]]\nkind = \"frame_flood\"\nframes_per_s = 10.0\nstart_s = 1.0\n");
  CHECK_TEXT(contains(e, "key 'fault[0].ids': missing (required); accepted exactly one of ids = [id, ...] and id_range = [first, last]"), e.c_str());
}

TEST(FaultLoader, ADeviceTheKindCannotTakeIsRefusedWithTheAcceptedNames) {
  const std::string e = error_of("[[fault]]\nkind = \"sensor_dropout\"\ndevice = \"mission\"\nstart_s = 1.0\n");
  CHECK_TEXT(contains(e, "'fault[0].device' = \"mission\": not one of the accepted values; accepted \"pressure\", \"attitude\""), e.c_str());
  const std::string c = error_of("[[fault]]\nkind = \"nan_payload\"\ndevice = \"pressure\"\nchannel = \"pitch\"\nstart_s = 1.0\n");
  CHECK_TEXT(contains(c, "'fault[0].channel' = \"pitch\": not one of the accepted values; accepted \"depth\""), c.c_str());
}

TEST(FaultLoader, AKeyOfAnotherKindOrAWrongUnitIsNamedWithTheKindsKeys) {
  std::string e = error_of("[[fault]]\nkind = \"sensor_dropout\"\ndevice = \"pressure\"\nfraction = 0.5\nstart_s = 1.0\n");
  CHECK_TEXT(contains(e, "f.toml:12: key 'fault[0].fraction' = 0.5: not a key of a \"sensor_dropout\" fault; accepted its keys: "
                         "kind, start_s, duration_s, device"),
             e.c_str());
  // The bias of the pitch channel is in rad: bias_m is the depth channel's.
  e = error_of("[[fault]]\nkind = \"bias_step\"\ndevice = \"attitude\"\nchannel = \"pitch\"\nbias_m = 0.1\nstart_s = 1.0\n");
  CHECK_TEXT(contains(e, "'fault[0].bias_m' = 0.1: not a key of a \"bias_step\" fault; accepted its keys: kind, start_s, "
                         "duration_s, device, channel, bias_rad"),
             e.c_str());
  e = error_of("[[fault]]\nkind = \"servo_jam\"\nstart_s = 1.0\nangle_rad = 0.1\n");
  CHECK_TEXT(contains(e, "'fault[0].angle_rad' = 0.1: not a key of a \"servo_jam\" fault"), e.c_str());
}

// The speed log's channel is "speed" in m/s (bias_m_s, noise_sd_m_s), the thruster's "speed" in
// rpm: the device tells them apart.
TEST(FaultLoader, TheSpeedLogsSpeedIsInMetresPerSecond) {
  const Scenario s = load("[[fault]]\nkind = \"bias_step\"\ndevice = \"speed-log\"\nbias_m_s = 0.3\nstart_s = 1.0\n"
                          "[[fault]]\nkind = \"node_silence\"\nnode = \"speed-log\"\nstart_s = 2.0\n");
  CHECK(s.faults[0].node == FaultNode::speed_log);
  CHECK(s.faults[0].channel == FaultChannel::water_speed);
  DOUBLES_EQUAL(0.3, s.faults[0].bias, 0.0);
  CHECK(s.faults[1].node == FaultNode::speed_log);
  std::string e = error_of("[[fault]]\nkind = \"bias_step\"\ndevice = \"speed-log\"\nbias_rpm = 100\nstart_s = 1.0\n");
  CHECK_TEXT(contains(e, "not a key of a \"bias_step\" fault; accepted its keys: kind, start_s, duration_s, device, channel, "
                         "bias_m_s"),
             e.c_str());
  e = error_of("[[fault]]\nkind = \"bias_step\"\ndevice = \"speed-log\"\nbias_m_s = 11\nstart_s = 1.0\n");
  CHECK_TEXT(contains(e, "'fault[0].bias_m_s' = 11"), e.c_str());
}

TEST(FaultLoader, MissionSetpointsTakeAnExplicitMode) {
  const Scenario s = load("[[mission.setpoint]]\nt_s = 0.0\ndepth_m = 5.0\n[[mission.setpoint]]\nt_s = 10.0\nmode = \"surface\"\n");
  CHECK(s.mission[1].mode == MissionMode::surface);
  CHECK_FALSE(s.mission[0].mode.has_value());
  const std::string e = error_of("[[mission.setpoint]]\nt_s = 0.0\nmode = \"loiter\"\n");
  CHECK_TEXT(contains(e, "'mission.setpoint[0].mode' = \"loiter\": not one of the accepted values; accepted \"depth\""), e.c_str());
}

// The fault campaign: every file of sil/scenarios/faults/ loads, schedules at least one fault or
// (max-depth, min-altitude) a mission that provokes one, and names the default autopilot config.
TEST(FaultLoader, EveryFaultCampaignFileLoads) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(sil_path("scenarios/faults"))) {
    if (entry.path().extension() != ".toml") continue;
    const std::string path = entry.path().string();
    Scenario s;
    try {
      s = load_scenario(path);
    } catch (const ConfigError& e) {
      FAIL(e.what());
    }
    ++files;
    const std::string stem = entry.path().stem().string();
    CHECK_TEXT(s.faults.size() >= 1 || stem.rfind("max-depth", 0) == 0 || stem == "min-altitude", path.c_str());
    // The REMUS campaign flies the default configuration; the gyro loss on Cristi1990's linear
    // vehicle flies that paper's Fig. 3, and the gyro loss that aborts the configuration that keeps
    // that option.
    const bool linear = stem == "gyro-dropout-linear";
    const bool long_loss = stem == "gyro-loss-120s";
    const char* config = linear                        ? "scenarios/cristi1990-fig3.autopilot.toml"
                         : stem == "gyro-dropout-abort" ? "scenarios/remus100-gyro-abort.autopilot.toml"
                                                        : "scenarios/remus100-default.autopilot.toml";
    CHECK_TEXT(s.autopilot_config == std::filesystem::path(sil_path(config)).lexically_normal().string(), path.c_str());
    CHECK_TEXT(s.duration_s >= 90.0 && s.duration_s <= (linear ? 260.0 : long_loss ? 300.0 : 180.0), path.c_str());
    for (const FaultSpec& f : s.faults) CHECK_TEXT(f.start_s >= 60.0, path.c_str());  // after the first leg settled
  }
  LONGS_EQUAL(23, files);
}
