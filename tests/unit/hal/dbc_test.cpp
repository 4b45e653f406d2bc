#include <fstream>
#include <sstream>
#include <string>

#include "divepilot/hal/can/dbc_writer.hpp"
#include "divepilot/hal/can/message_set.hpp"

#include <CppUTest/TestHarness.h>

TEST_GROUP(Dbc){};

// The committed DBC is what the table exports: regenerate it with
//   divepilot-dbc --out tools/can/divepilot.dbc
TEST(Dbc, CommittedFileEqualsTheExportOfTheTable) {
  std::ifstream in{DIVEPILOT_DBC_FILE, std::ios::binary};
  CHECK_TEXT(in.good(), "cannot open " DIVEPILOT_DBC_FILE);
  std::stringstream committed;
  committed << in.rdbuf();
  const std::string exported = divepilot::hal::can::dbc_text();
  CHECK_TEXT(committed.str() == exported,
             "tools/can/divepilot.dbc differs from the message table: run divepilot-dbc --out tools/can/divepilot.dbc");
}

TEST(Dbc, EveryFrameAndSignalIsInTheExport) {
  const std::string dbc = divepilot::hal::can::dbc_text();
  for (const auto* m : divepilot::hal::can::kMessageSet) {
    const std::string bo = "BO_ " + std::to_string(m->cob_id()) + " " + std::string(m->name) + ": " +
                           std::to_string(m->dlc) + " ";
    CHECK_TEXT(dbc.find(bo) != std::string::npos, bo.c_str());
  }
  CHECK(dbc.find(" SG_ angle_command : 0|16@1- (0.0001,0) [-0.6|0.6] \"rad\" STERN_SERVO\n") != std::string::npos);
  CHECK(dbc.find(" SG_ pressure : 0|32@1+ (1,0) [0|20000000] \"Pa\" AUTOPILOT\n") != std::string::npos);
  CHECK(dbc.find("BA_ \"GenMsgCycleTime\" BO_ 544 20;") != std::string::npos);  // 0x220 at 50 Hz
  // AUTOPILOT_HEALTH (0x281) fills all 64 bits; the autopilot's EMCY has its vendor bytes split.
  CHECK(dbc.find("BO_ 641 AUTOPILOT_HEALTH: 8 AUTOPILOT\n SG_ faults : 0|32@1+ (1,0) [0|4294967295] \"\" MISSION_COMPUTER\n") !=
        std::string::npos);
  CHECK(dbc.find(" SG_ previous_mode : 60|4@1+ (1,0) [0|7] \"\" MISSION_COMPUTER\n") != std::string::npos);
  CHECK(dbc.find(" SG_ times_raised : 32|8@1+ (1,0) [0|255] \"\" MISSION_COMPUTER\n") != std::string::npos);
  CHECK(dbc.find("BA_ \"GenMsgCycleTime\" BO_ 641 20;") != std::string::npos);
}
