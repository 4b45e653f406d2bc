// firmware.csv: the header is run_directory.py's contract, and a row parses back to the record.
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "app/csv_log.hpp"
#include "cycle/fault_id.hpp"
#include "cycle/mode.hpp"
#include "cycle/transition.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string row_of(const app::CycleRecord& r) {
  char buffer[4096] = {};
  std::FILE* f = fmemopen(buffer, sizeof buffer, "w");
  app::write_csv_row(f, r);
  std::fclose(f);
  return buffer;
}

int index_of(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

TEST_GROUP(CsvLog){};

TEST(CsvLog, HeaderStartsWithTheRunDirectoryContractAndHasTheEstimates) {
  const std::vector<std::string> h = split(app::csv_header());
  const std::vector<std::string> required{"time_s", "cycle", "mode", "faults", "depth_m", "pitch_rad",
                                          "pitch_rate_rad_s", "depth_setpoint_m", "plane_cmd_rad", "rpm_cmd",
                                          "overrun", "missed_frames"};
  CHECK(h.size() > required.size());
  for (std::size_t i = 0; i < required.size(); ++i) STRCMP_EQUAL(required[i].c_str(), h[i].c_str());
  for (const char* name : {"est_pitch_rate_rad_s", "est_pitch_rad", "est_depth_m", "law_diagnostic", "plane_expected_rad",
                           "plane_feedback_rad", "rpm_feedback", "thruster_expected_rpm", "log_drops"}) {
    CHECK_TEXT(index_of(h, name) >= 0, name);
  }
  // No name twice: a reader keyed on names must not see one column shadow another.
  for (std::size_t i = 0; i < h.size(); ++i) {
    for (std::size_t j = i + 1; j < h.size(); ++j) CHECK_TEXT(h[i] != h[j], h[i].c_str());
  }
}

TEST(CsvLog, ARowParsesBackUnderItsHeader) {
  app::CycleRecord r;
  r.time_s = 12.34;
  r.cycle = 617;
  r.mode = static_cast<std::uint8_t>(autopilot::Mode::depth);
  r.faults = safety::bit(safety::FaultId::depth_stale) | safety::bit(safety::FaultId::bus_off);
  r.depth_m = 19.875;
  r.pitch_rad = -0.0625;
  r.pitch_rate_rad_s = 0.001953125;
  r.depth_setpoint_m = 20.0;
  r.plane_cmd_rad = 0.1234567891;
  r.rpm_cmd = 500.0;
  r.overrun = true;
  r.missed_frames = 2;
  r.est_depth_m = 19.5;
  r.law_diagnostic = -0.75;
  r.log_drops = 3;
  const std::vector<std::string> h = split(app::csv_header());
  const std::string row = row_of(r);
  CHECK(!row.empty() && row.back() == '\n');
  const std::vector<std::string> v = split(row.substr(0, row.size() - 1));
  UNSIGNED_LONGS_EQUAL(h.size(), v.size());
  auto num = [&](const char* name) { return std::stod(v.at(static_cast<std::size_t>(index_of(h, name)))); };
  auto text = [&](const char* name) { return v.at(static_cast<std::size_t>(index_of(h, name))); };
  DOUBLES_EQUAL(12.34, num("time_s"), 0.0);
  DOUBLES_EQUAL(617, num("cycle"), 0.0);
  STRCMP_EQUAL("DEPTH", text("mode").c_str());
  STRCMP_EQUAL("depth_stale|bus_off", text("faults").c_str());
  DOUBLES_EQUAL(19.875, num("depth_m"), 0.0);
  DOUBLES_EQUAL(-0.0625, num("pitch_rad"), 0.0);
  DOUBLES_EQUAL(0.001953125, num("pitch_rate_rad_s"), 0.0);
  DOUBLES_EQUAL(0.1234567891, num("plane_cmd_rad"), 1e-10);
  DOUBLES_EQUAL(500.0, num("rpm_cmd"), 0.0);
  DOUBLES_EQUAL(1, num("overrun"), 0.0);
  DOUBLES_EQUAL(2, num("missed_frames"), 0.0);
  DOUBLES_EQUAL(19.5, num("est_depth_m"), 0.0);
  DOUBLES_EQUAL(-0.75, num("law_diagnostic"), 0.0);
  DOUBLES_EQUAL(3, num("log_drops"), 0.0);
  STRCMP_EQUAL("error-active", text("bus_state").c_str());
}

// The safety columns come after every older column (which keep their order), by name.
TEST(CsvLog, SafetyColumnsAreAppendedAndWrittenAsNames) {
  const std::vector<std::string> h = split(app::csv_header());
  const std::vector<std::string> appended{"degraded", "previous_mode", "cause", "cause_fault", "rejected", "rejected_request",
                                          "mission_leg", "max_depth_limit_m", "depth_rate_m_s",
                                          "speed_log_m_s", "speed_m_s", "speed_source", "speed_setpoint_m_s"};
  CHECK(h.size() >= appended.size());
  const std::size_t first = h.size() - appended.size();
  STRCMP_EQUAL("busy_us", h[first - 1].c_str());  // the last column before the safety columns
  for (std::size_t i = 0; i < appended.size(); ++i) STRCMP_EQUAL(appended[i].c_str(), h[first + i].c_str());

  app::CycleRecord r;
  r.mode = static_cast<std::uint8_t>(autopilot::Mode::abort);
  r.previous_mode = static_cast<std::uint8_t>(autopilot::Mode::depth);
  r.degraded = true;
  r.cause = static_cast<std::uint8_t>(autopilot::TransitionCause::fault);
  r.cause_fault = static_cast<std::uint8_t>(safety::FaultId::max_depth);
  r.rejected = static_cast<std::uint8_t>(autopilot::RejectReason::not_armed);
  r.rejected_request = static_cast<std::uint8_t>(autopilot::ModeRequest::start_mission);
  r.mission_leg = 3;
  r.max_depth_limit_m = 80.0;
  r.depth_rate_m_s = 0.375;
  r.speed_setpoint_m_s = 1.75;
  const std::string row = row_of(r);
  const std::vector<std::string> v = split(row.substr(0, row.size() - 1));
  auto text = [&](const char* name) { return v.at(static_cast<std::size_t>(index_of(h, name))); };
  STRCMP_EQUAL("1", text("degraded").c_str());
  STRCMP_EQUAL("fault", text("cause").c_str());
  STRCMP_EQUAL("max_depth", text("cause_fault").c_str());
  STRCMP_EQUAL("not_armed", text("rejected").c_str());
  STRCMP_EQUAL("start_mission", text("rejected_request").c_str());
  STRCMP_EQUAL("3", text("mission_leg").c_str());
  STRCMP_EQUAL("80", text("max_depth_limit_m").c_str());
  STRCMP_EQUAL("0.375", text("depth_rate_m_s").c_str());
  STRCMP_EQUAL("1.75", text("speed_setpoint_m_s").c_str());
  STRCMP_EQUAL("ABORT", text("mode").c_str());
  STRCMP_EQUAL("DEPTH", text("previous_mode").c_str());
}

TEST(CsvLog, QuietCycleSafetyCellsSayNone) {
  app::CycleRecord r;
  const std::vector<std::string> h = split(app::csv_header());
  const std::string row = row_of(r);
  const std::vector<std::string> v = split(row.substr(0, row.size() - 1));
  auto text = [&](const char* name) { return v.at(static_cast<std::size_t>(index_of(h, name))); };
  STRCMP_EQUAL("0", text("degraded").c_str());
  STRCMP_EQUAL("none", text("cause").c_str());
  STRCMP_EQUAL("", text("cause_fault").c_str());
  STRCMP_EQUAL("none", text("rejected").c_str());
  STRCMP_EQUAL("none", text("rejected_request").c_str());
}

TEST(CsvLog, NoFaultsIsAnEmptyCell) {
  app::CycleRecord r;
  r.mode = static_cast<std::uint8_t>(autopilot::Mode::idle);
  const std::vector<std::string> h = split(app::csv_header());
  const std::string row = row_of(r);
  const std::vector<std::string> v = split(row.substr(0, row.size() - 1));
  STRCMP_EQUAL("", v.at(static_cast<std::size_t>(index_of(h, "faults"))).c_str());
  STRCMP_EQUAL("IDLE", v.at(static_cast<std::size_t>(index_of(h, "mode"))).c_str());
}
