#include <cmath>
#include <filesystem>
#include <fstream>

#include "physics/toml_reader.hpp"
#include "physics/seabed.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::sil;

TEST_GROUP(Seabed){};

TEST(Seabed, PiecewiseLinearAndFlatBeyondTheEnds) {
  const Seabed b({{0.0, 30.0}, {100.0, 20.0}, {150.0, 40.0}});
  DOUBLES_EQUAL(30.0, b.depth_m(-50.0), 0.0);
  DOUBLES_EQUAL(25.0, b.depth_m(50.0), 1e-12);
  DOUBLES_EQUAL(30.0, b.depth_m(125.0), 1e-12);
  DOUBLES_EQUAL(40.0, b.depth_m(900.0), 0.0);
}

// A 45° ray from (0, 10) meets the bed z = 30 − 0.1x where 10 + t/√2 = 30 − 0.1 t/√2:
// t = 20√2/1.1 = 25.713 m; it crosses the breakpoint at x = 100 only if longer.
TEST(Seabed, RayMeetsASlopingSegment) {
  const Seabed b({{0.0, 30.0}, {100.0, 20.0}, {150.0, 40.0}});
  const double r = std::sqrt(0.5);
  const auto t = b.ray_range_m(0.0, 10.0, r, r, 100.0);
  CHECK(t.has_value());
  DOUBLES_EQUAL(20.0 * std::sqrt(2.0) / 1.1, *t, 1e-9);
  CHECK_FALSE(b.ray_range_m(0.0, 10.0, r, r, 25.0).has_value());
  // Looking back (dx < 0) from x = 160 at 20 m depth, 45° down: the bed there rises from 40 m at
  // x ≥ 150 to 20 m at x = 100; crossing where 20 + d = 40 − 0.4(150 − (160 − d))·... solved
  // numerically below by bisection to check the segment march.
  const auto back = b.ray_range_m(160.0, 20.0, -r, r, 100.0);
  CHECK(back.has_value());
  const double xs = 160.0 - *back * r, zs = 20.0 + *back * r;
  DOUBLES_EQUAL(b.depth_m(xs), zs, 1e-9);
}

TEST(Seabed, CsvLoadsAndBadRowsNameTheLine) {
  const auto dir = divepilot::sil::test::scratch_dir("divepilot_sil_seabed_test");
  std::filesystem::create_directories(dir);
  const auto good = (dir / "good.csv").string();
  std::ofstream(good) << "x_m,depth_m\n0,30\n100,20\n";
  DOUBLES_EQUAL(25.0, Seabed::from_csv(good).depth_m(50.0), 1e-12);
  const auto bad = (dir / "bad.csv").string();
  std::ofstream(bad) << "x_m,depth_m\n0,30\n-5,20\n";
  try {
    (void)Seabed::from_csv(bad);
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK_TEXT(std::string(e.what()).find(bad + ":3:") != std::string::npos, e.what());
  }
}
