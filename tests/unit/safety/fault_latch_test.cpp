#include <cmath>

#include "safety/fault_latch.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::safety::FaultLatch;
using Change = FaultLatch::Change;

TEST_GROUP(FaultLatch){};

TEST(FaultLatch, RaisedOnTheNthConsecutiveBadCycleAndNotBefore) {
  FaultLatch f(3, 5);
  CHECK(f.update(true, 0.00) == Change::none);
  CHECK(f.update(true, 0.02) == Change::none);
  CHECK_FALSE(f.active());
  CHECK(f.update(true, 0.04) == Change::raised);
  CHECK(f.active());
  DOUBLES_EQUAL(0.04, f.first_raised_s(), 0.0);
  LONGS_EQUAL(1, f.times_raised());
}

TEST(FaultLatch, AGoodCycleRestartsTheCount) {
  FaultLatch f(3, 5);
  f.update(true, 0.0);
  f.update(true, 0.1);
  f.update(false, 0.2);
  f.update(true, 0.3);
  f.update(true, 0.4);
  CHECK_FALSE(f.active());
  CHECK(f.update(true, 0.5) == Change::raised);
  LONGS_EQUAL(5, f.bad_cycles());
}

TEST(FaultLatch, ClearedOnlyAfterTheClearCountOfGoodCycles) {
  FaultLatch f(1, 4);
  CHECK(f.update(true, 1.0) == Change::raised);
  for (int i = 0; i < 3; ++i) CHECK(f.update(false, 1.1 + 0.1 * i) == Change::none);
  CHECK(f.active());
  CHECK(f.update(false, 1.4) == Change::cleared);
  CHECK_FALSE(f.active());
  DOUBLES_EQUAL(1.4, f.last_change_s(), 1e-12);
  CHECK(f.update(true, 2.0) == Change::raised);
  LONGS_EQUAL(2, f.times_raised());
  DOUBLES_EQUAL(1.0, f.first_raised_s(), 0.0);  // the first time is kept
}

TEST(FaultLatch, NeverRaisedHasNoFirstTime) {
  FaultLatch f(2, 2);
  f.update(false, 0.0);
  CHECK(std::isnan(f.first_raised_s()));
  LONGS_EQUAL(0, f.times_raised());
}
