#include <cstdio>
#include <string>

#include "app/log_writer.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::app::LogWriter;
using divepilot::app::SpscRing;

namespace {

struct Row {
  int cycle;
  double depth_m;
};

void format_row(std::FILE* f, const Row& r) { std::fprintf(f, "%d,%.3f\n", r.cycle, r.depth_m); }

std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f) != nullptr) s += buf;
  return s;
}

}  // namespace

TEST_GROUP(LogWriter){};

TEST(LogWriter, WritesHeaderThenEveryPushedRecordInOrderAndFlushesOnStop) {
  SpscRing<Row, 16> ring;
  std::FILE* f = std::tmpfile();
  CHECK(f != nullptr);
  {
    LogWriter<Row, 16> writer(ring, f, "cycle,depth_m", format_row);
    writer.start();
    for (int i = 0; i < 100; ++i) {
      while (!ring.push(Row{i, 0.5 * i})) {
      }
    }
    writer.stop();
    LONGS_EQUAL(100, writer.rows_written());
  }
  std::string expected = "cycle,depth_m\n";
  char line[64];
  for (int i = 0; i < 100; ++i) {
    std::snprintf(line, sizeof line, "%d,%.3f\n", i, 0.5 * i);
    expected += line;
  }
  STRCMP_EQUAL(expected.c_str(), read_all(f).c_str());
  std::fclose(f);
}

TEST(LogWriter, StopWithoutStartStillDrainsTheRing) {
  SpscRing<Row, 4> ring;
  std::FILE* f = std::tmpfile();
  LogWriter<Row, 4> writer(ring, f, "cycle,depth_m", format_row);
  CHECK(ring.push(Row{7, 1.25}));
  writer.stop();
  STRCMP_EQUAL("cycle,depth_m\n7,1.250\n", read_all(f).c_str());
  std::fclose(f);
}

namespace {
// An event formatter as app::write_event_lines is one: most records have no line.
void format_event(std::FILE* f, const Row& r) {
  if (r.cycle % 10 == 0) std::fprintf(f, "event at cycle %d\n", r.cycle);
}
}  // namespace

TEST(LogWriter, EventLinesGoToTheirOwnStreamBesideTheCsv) {
  SpscRing<Row, 64> ring;
  std::FILE* csv = std::tmpfile();
  std::FILE* events = std::tmpfile();
  {
    LogWriter<Row, 64> writer(ring, csv, "cycle,depth_m", format_row, events, format_event);
    writer.start();
    for (int i = 0; i < 25; ++i) {
      while (!ring.push(Row{i, 1.0})) {
      }
    }
    writer.stop();
    LONGS_EQUAL(25, writer.rows_written());
  }
  STRCMP_EQUAL("event at cycle 0\nevent at cycle 10\nevent at cycle 20\n", read_all(events).c_str());
  CHECK(read_all(csv).rfind("24,1.000\n") != std::string::npos);
  std::fclose(csv);
  std::fclose(events);
}

// divepilot without --log: no CSV, the event lines still written by the logging thread.
TEST(LogWriter, WithoutACsvOnlyTheEventLinesAreWritten) {
  SpscRing<Row, 16> ring;
  std::FILE* events = std::tmpfile();
  {
    LogWriter<Row, 16> writer(ring, nullptr, "unused header", format_row, events, format_event);
    CHECK(ring.push(Row{10, 0.0}));
    CHECK(ring.push(Row{11, 0.0}));
    writer.stop();
    LONGS_EQUAL(2, writer.rows_written());
  }
  STRCMP_EQUAL("event at cycle 10\n", read_all(events).c_str());
  std::fclose(events);
}
