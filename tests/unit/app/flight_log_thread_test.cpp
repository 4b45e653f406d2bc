// The cycle feeding the real logging thread: every cycle becomes one firmware.csv row, in order,
// with the header of csv_log, and the file is complete after stop().
#include <cstdio>
#include <sstream>
#include <string>

#include "app/csv_log.hpp"
#include "app/log_writer.hpp"
#include "flight_rig.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;

TEST_GROUP(FlightLogThread){};

TEST(FlightLogThread, EveryCycleIsOneRowInOrder) {
  hal::memory::LockstepClock clock;
  test::FlightRig rig{clock};
  CHECK(rig.ok);
  std::FILE* f = std::tmpfile();
  CHECK(f != nullptr);
  const std::string header = app::csv_header();
  constexpr int kCycles = 300;
  {
    app::LogWriter<app::CycleRecord, app::kLogRingCapacity> writer(*rig.ring, f, header.c_str(), &app::write_csv_row);
    writer.start();
    for (int k = 0; k < kCycles; ++k) (void)rig.step();
    writer.stop();
    LONGS_EQUAL(kCycles, writer.rows_written());
  }
  std::rewind(f);
  std::string text;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, f) != nullptr) text += buf;
  std::fclose(f);
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  STRCMP_EQUAL(header.c_str(), line.c_str());
  int rows = 0;
  while (std::getline(lines, line)) {
    const std::string time = line.substr(0, line.find(','));
    const std::string rest = line.substr(line.find(',') + 1);
    const std::string cycle = rest.substr(0, rest.find(','));
    LONGS_EQUAL(rows, std::stoi(cycle));
    DOUBLES_EQUAL(0.02 * rows, std::stod(time), 1e-9);
    ++rows;
  }
  LONGS_EQUAL(kCycles, rows);
  UNSIGNED_LONGS_EQUAL(0, rig.cycle->statistics().log_drops);
}
