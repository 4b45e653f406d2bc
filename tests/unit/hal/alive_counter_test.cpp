#include <cstdint>

#include "divepilot/hal/can/alive_counter.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::hal::can::AliveCounterChecker;
using divepilot::hal::can::AliveCounterGenerator;
using divepilot::hal::can::AliveVerdict;

TEST_GROUP(AliveCounter){};

TEST(AliveCounter, FirstFrameSynchronisesThenEverySuccessorPassesAcrossTheWrap) {
  AliveCounterChecker c;
  ENUMS_EQUAL_INT(AliveVerdict::kFirst, c.check(14));
  ENUMS_EQUAL_INT(AliveVerdict::kAccepted, c.check(15));
  ENUMS_EQUAL_INT(AliveVerdict::kAccepted, c.check(0));
  ENUMS_EQUAL_INT(AliveVerdict::kAccepted, c.check(1));
  UNSIGNED_LONGS_EQUAL(4, c.statistics().accepted);
  UNSIGNED_LONGS_EQUAL(0, c.statistics().repeated + c.statistics().skipped);
}

TEST(AliveCounter, RepeatIsRejectedCountedAndDoesNotMoveTheReference) {
  AliveCounterChecker c;
  (void)c.check(3);
  ENUMS_EQUAL_INT(AliveVerdict::kRepeated, c.check(3));
  ENUMS_EQUAL_INT(AliveVerdict::kRepeated, c.check(3));
  UNSIGNED_LONGS_EQUAL(2, c.statistics().repeated);
  ENUMS_EQUAL_INT(AliveVerdict::kAccepted, c.check(4));
}

TEST(AliveCounter, SkipIsRejectedCountedAndResynchronises) {
  AliveCounterChecker c;
  (void)c.check(3);
  ENUMS_EQUAL_INT(AliveVerdict::kSkipped, c.check(5));  // 4 lost
  UNSIGNED_LONGS_EQUAL(1, c.statistics().skipped);
  ENUMS_EQUAL_INT(AliveVerdict::kAccepted, c.check(6));
  ENUMS_EQUAL_INT(AliveVerdict::kSkipped, c.check(5));  // going back is a skip of 15
  UNSIGNED_LONGS_EQUAL(2, c.statistics().skipped);
}

TEST(AliveCounter, LargerToleranceAcceptsUpToMaxDelta) {
  AliveCounterChecker c{2};
  (void)c.check(0);
  ENUMS_EQUAL_INT(AliveVerdict::kAccepted, c.check(2));
  ENUMS_EQUAL_INT(AliveVerdict::kSkipped, c.check(5));
}

TEST(AliveCounter, ResynchroniseStartsANewSequence) {
  AliveCounterChecker c;
  (void)c.check(1);
  c.resynchronise();
  ENUMS_EQUAL_INT(AliveVerdict::kFirst, c.check(9));
  UNSIGNED_LONGS_EQUAL(0, c.statistics().skipped);
}

TEST(AliveCounter, GeneratorCountsModulo16) {
  AliveCounterGenerator g;
  for (unsigned i = 0; i < 40; ++i) UNSIGNED_LONGS_EQUAL(i % 16, g.next());
}
