// Health monitor, the speed log (safety.speed_log): one fault, speed_invalid, for a fitted log that
// is stale, sends rejected frames, reads outside [-1, 5] m/s or NaN, is stuck, or whose node is
// silent. Raise 3 cycles, clear 50 (1 s); the stale and timeout rules are those of the other
// devices (health_monitor_test.cpp, health_monitor_links_test.cpp): with the last frame on cycle
// 99, bad from cycle 105, raised on 107. A log that is not fitted is never judged.
#include <cmath>
#include <limits>

#include "health_monitor_bench.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::safety;
using namespace divepilot::safety::test;
using divepilot::autopilot::NodeSlot;

namespace {
Bench fitted() {
  Bench b;
  b.cfg.speed_log_fitted = true;
  b.start();
  return b;
}
}  // namespace

TEST_GROUP(HealthMonitorSpeedLog){};

TEST(HealthMonitorSpeedLog, NotFittedIsNeverJudgedAndNeverValid) {
  Bench b;
  b.speed_log_on = false;  // no frame at all, and a NaN would not matter either
  b.in.speed_log = {std::numeric_limits<double>::quiet_NaN(), -1.0};
  b.start();
  b.run_to(500);
  LONGS_EQUAL(0, b.ever_raised & bit(FaultId::speed_invalid));
  CHECK_FALSE(b.report().speed_valid);
}

TEST(HealthMonitorSpeedLog, AFittedLogThatAnswersIsValidWithItsSpeed) {
  Bench b = fitted();
  b.speed_m_s = 1.25;
  b.run_to(11);  // cycle 10 is even: no dither
  CHECK(b.report().speed_valid);
  DOUBLES_EQUAL(1.25, b.report().speed_m_s, 1e-12);
  LONGS_EQUAL(0, b.ever_raised);
}

TEST(HealthMonitorSpeedLog, StaleOnTheEighthCycleAfterTheLastFrameAndBackAfterOneSecond) {
  Bench b = fitted();
  b.run_to(100);
  b.speed_log_on = false;
  LONGS_EQUAL(107, b.until(FaultId::speed_invalid, kRaised, 50));
  CHECK_RAISED_ONCE(b, FaultId::speed_invalid, 107);
  CHECK_FALSE(b.report().speed_valid);
  DOUBLES_EQUAL(1.501, b.report().speed_m_s, 1e-12);  // held: cycle 99's (odd, dithered) value
  b.run_to(120);
  b.speed_log_on = true;
  LONGS_EQUAL(169, b.until(FaultId::speed_invalid, kCleared, 100));
  CHECK(b.report().speed_valid);
  LONGS_EQUAL(bit(FaultId::speed_invalid), b.ever_raised);
}

TEST(HealthMonitorSpeedLog, OutOfRangeOrNotANumberAfterThreeCycles) {
  const double bad[] = {5.1, -1.1, std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity()};
  for (double v : bad) {
    Bench b = fitted();
    b.run_to(100);
    b.speed_m_s = v;
    LONGS_EQUAL(102, b.until(FaultId::speed_invalid, kRaised, 50));
    CHECK_FALSE(b.report().speed_valid);
    CHECK(std::isfinite(b.report().speed_m_s));  // never hands a NaN on
  }
}

TEST(HealthMonitorSpeedLog, TheEdgesOfTheRangeArePlausible) {
  for (double v : {4.999, -0.999}) {
    Bench b = fitted();
    b.speed_m_s = v;
    b.run_to(200);
    LONGS_EQUAL(0, b.ever_raised);
  }
}

TEST(HealthMonitorSpeedLog, RejectedFramesThreeCyclesInARowButNotOne) {
  Bench b = fitted();
  b.run_to(100);
  b.in.frame_errors.speed_log = 1;  // one rejected frame
  b.run_to(200);
  LONGS_EQUAL(0, b.ever_raised);
  const auto reject_every_cycle = [](Bench& x) { ++x.in.frame_errors.speed_log; };
  LONGS_EQUAL(202, b.until(FaultId::speed_invalid, kRaised, 50, reject_every_cycle));
}

TEST(HealthMonitorSpeedLog, StuckTenSecondsAfterItsValueFroze) {
  Bench b = fitted();
  b.run_to(100);
  b.speed_dither = false;  // frozen from cycle 100 (t = 2.0 s): stuck once a sample is > 10 s later
  LONGS_EQUAL(603, b.until(FaultId::speed_invalid, kRaised, 1000));  // bad from 601 (12.02 s)
}

TEST(HealthMonitorSpeedLog, ItsNodeSilentThreeSecondsAfterTheLastHeartbeat) {
  Bench b = fitted();
  b.run_to(101);
  b.heartbeat_on[static_cast<std::size_t>(NodeSlot::speed_log)] = false;
  // Last heartbeat on cycle 100: timed out from 251 (3.02 s), raise 3: 253; no other fault.
  LONGS_EQUAL(253, b.until(FaultId::speed_invalid, kRaised, 500));
  LONGS_EQUAL(bit(FaultId::speed_invalid), b.report().active);
  CHECK_FALSE(b.report().speed_valid);
}
