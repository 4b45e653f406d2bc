// The mission runner alone: the cycle on which each end condition fires.
#include <cmath>

#include "guidance/mission.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::guidance;

namespace {
constexpr double kT = 0.02;
Mission two_legs(const MissionLeg& first) {
  Mission m;
  m.legs[0] = first;
  m.legs[1].kind = LegKind::pitch;
  m.legs[1].target = 0.1;
  m.legs[1].duration_s = 1.0;
  m.count = 2;
  return m;
}
// Cycle index (from the start cycle 0) of the first event, -1 if none within `cycles`.
int first_event(MissionRunner& r, int cycles, double (*error)(int)) {
  for (int k = 1; k < cycles; ++k) {
    if (r.step(k * kT, error(k)) != MissionRunner::Event::none) return k;
  }
  return -1;
}
}  // namespace

TEST_GROUP(Mission){};

TEST(Mission, AnEmptyMissionDoesNotStart) {
  Mission m;
  MissionRunner r;
  r.start(m, 0.0);
  CHECK(!r.active());
  LONGS_EQUAL(0, r.leg_number());
  CHECK(r.step(1.0, 0.0) == MissionRunner::Event::none);
}

// 2.5 s at 50 Hz: 125 cycles after the start cycle, even though 125 x 0.02 is a few ulps off.
TEST(Mission, DurationLegEndsOnCycleDurationOverPeriod) {
  MissionLeg l;
  l.duration_s = 2.5;
  const Mission m = two_legs(l);
  MissionRunner r;
  r.start(m, 0.0);
  LONGS_EQUAL(1, r.leg_number());
  LONGS_EQUAL(125, first_event(r, 1000, [](int) { return 99.0; }));
  LONGS_EQUAL(2, r.leg_number());
  CHECK(r.leg().kind == LegKind::pitch);
  // The last leg (1 s) ends 50 cycles later and stops the runner.
  int k = 126;
  while (r.step(k * kT, 0.0) == MissionRunner::Event::none) ++k;
  LONGS_EQUAL(175, k);
  CHECK(!r.active());
}

// Tolerance 0.2, hold 1 s: inside from cycle 10; a not-measured cycle (NaN) at 30 breaks the
// hold; inside again from 31, so settled at 31 + 50 = 81.
TEST(Mission, UntilSettledNeedsAnUnbrokenHold) {
  MissionLeg l;
  l.end = LegEnd::until_settled;
  l.tolerance = 0.2;
  l.hold_s = 1.0;
  const Mission m = two_legs(l);
  MissionRunner r;
  r.start(m, 0.0);
  LONGS_EQUAL(81, first_event(r, 1000, [](int k) { return k < 10 ? 1.0 : k == 30 ? std::nan("") : -0.19; }));
}

TEST(Mission, ZeroHoldSettlesOnTheFirstCycleInside) {
  MissionLeg l;
  l.end = LegEnd::until_settled;
  l.tolerance = 0.2;
  l.hold_s = 0.0;
  const Mission m = two_legs(l);
  MissionRunner r;
  r.start(m, 0.0);
  LONGS_EQUAL(42, first_event(r, 1000, [](int k) { return k < 42 ? 0.21 : 0.2; }));
}

TEST(Mission, UntilSettledTimesOutAndNoTimeoutWaitsForEver) {
  MissionLeg l;
  l.end = LegEnd::until_settled;
  l.timeout_s = 4.0;
  Mission m = two_legs(l);
  MissionRunner r;
  r.start(m, 0.0);
  LONGS_EQUAL(200, first_event(r, 1000, [](int) { return 5.0; }));
  m.legs[0].timeout_s = 0.0;
  r.start(m, 0.0);
  LONGS_EQUAL(-1, first_event(r, 100000, [](int) { return 5.0; }));
}
