#include "safety/jump_gate.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::safety::JumpGate;

TEST_GROUP(JumpGate){};

TEST(JumpGate, FirstSampleIsNeverAJump) {
  const JumpGate g(3.0, 0.5);
  CHECK_FALSE(g.is_jump(1000.0, 0.0));
}

// 3 m/s over 0.02 s plus 0.5 m: 0.56 m allowed one cycle after the reference.
TEST(JumpGate, AllowanceIsRateTimesAgePlusNoise) {
  JumpGate g(3.0, 0.5);
  g.accept(10.0, 1.0);
  CHECK_FALSE(g.is_jump(10.55, 1.02));
  CHECK(g.is_jump(10.57, 1.02));
  CHECK(g.is_jump(9.43, 1.02));
  CHECK_FALSE(g.is_jump(13.4, 2.0));  // 1 s later: 3.5 m allowed
}

TEST(JumpGate, RejectedSampleLeavesTheReference) {
  JumpGate g(3.0, 0.5);
  g.accept(10.0, 1.0);
  CHECK(g.is_jump(15.0, 1.02));  // not accepted by the caller
  CHECK_FALSE(g.is_jump(10.01, 1.04));
  DOUBLES_EQUAL(10.0, g.reference(), 0.0);
}

TEST(JumpGate, NoRateLimitNoJumps) {
  JumpGate g(0.0, 0.5);
  g.accept(0.0, 0.0);
  CHECK_FALSE(g.is_jump(1e6, 0.02));
}

TEST(JumpGate, OlderStampAllowsOnlyTheNoise) {
  JumpGate g(3.0, 0.5);
  g.accept(10.0, 5.0);
  CHECK(g.is_jump(10.6, 4.0));
  CHECK_FALSE(g.is_jump(10.4, 4.0));
}
