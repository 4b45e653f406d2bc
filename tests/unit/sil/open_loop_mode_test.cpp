#include <filesystem>
#include <fstream>
#include <string>

#include "open_loop_mode.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;
using namespace divepilot::sil::test;

TEST_GROUP(OpenLoopMode){};

TEST(OpenLoopMode, WritesTheCsvAndReturnsZero) {
  const auto dir = scratch_dir("divepilot_sil_open_loop_mode");
  std::filesystem::remove_all(dir);
  app::OpenLoopOptions o;
  o.plane_rad = 0.02;
  o.rpm = 1500.0;
  o.out_dir = dir.string();
  o.duration_s = 2.0;
  LONGS_EQUAL(0, app::run_open_loop_mode(sil_path("scenarios/open-loop-remus100.toml"), o));
  std::ifstream in(dir / "open_loop.csv");
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  LONGS_EQUAL(102, lines);  // header, t = 0, 100 steps
}

TEST(OpenLoopMode, BadInputExitsTwo) {
  app::OpenLoopOptions o;
  LONGS_EQUAL(2, app::run_open_loop_mode(sil_path("scenarios/open-loop-remus100.toml"), o));  // no --out
  o.out_dir = (scratch_dir("divepilot_sil_open_loop_bad")).string();
  LONGS_EQUAL(2, app::run_open_loop_mode(sil_path("vehicles/remus100.toml"), o));  // not a scenario
}
