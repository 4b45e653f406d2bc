// The controller of the redefined-output laws (control/nmp/redefined_output_law.hpp): a reset and a
// change of style fly the plane flown, and the observer's plane offset is fed forward.
#include "control/nmp/inverse_servo.hpp"
#include "control/nmp/redefined_output_law.hpp"
#include "remus100_jacobian.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::control;
using divepilot::test::remus100_jacobian_154;

namespace {

constexpr double kDt = 0.02;

RedefinedOutputLaw<InverseServo> make(double feedforward) {
  InverseServo depth;
  CHECK(depth.init(remus100_jacobian_154(), InverseServoParams{}, kDt).ok());
  PitchHold pitch;
  CHECK(pitch.init(remus100_jacobian_154(), PitchHoldParams{}, kDt).ok());
  return {depth, pitch, feedforward};
}

LawInput input() {
  LawInput in;
  in.heave_pitch_state << 0.02, 0.01, 0.04, 11.0;
  in.reference = {11.5, 0.2, 0.0, 0.0};
  in.plane_offset_rad = -0.03;
  in.dt_s = kDt;
  return in;
}

}  // namespace

TEST_GROUP(RedefinedOutputLaw){};

TEST(RedefinedOutputLaw, AResetAndAChangeOfStyleFlyThePlaneFlown) {
  RedefinedOutputLaw<InverseServo> law = make(1.0);
  LawInput in = input();
  law.reset(in, 0.06);
  DOUBLES_EQUAL(0.06, law.step(in), 1e-12);
  in.depth_style = false;  // the min-altitude climb's way back: no mode change, no reset
  in.pitch_target_rad = 0.1;
  in.previous_plane_rad = -0.04;
  DOUBLES_EQUAL(-0.04, law.step(in), 1e-12);
  DOUBLES_EQUAL(0.0, law.diagnostic(), 0.0);
  in.depth_style = true;
  in.previous_plane_rad = 0.02;
  DOUBLES_EQUAL(0.02, law.step(in), 1e-12);
}

// Both laws start from the same plane; a change of the observer's offset by +0.01 rad then moves
// the plane by −0.01 rad with the feed-forward, not at all without it.
TEST(RedefinedOutputLaw, TheObserversPlaneOffsetIsFedForward) {
  RedefinedOutputLaw<InverseServo> with = make(1.0);
  RedefinedOutputLaw<InverseServo> without = make(0.0);
  LawInput in = input();
  with.reset(in, 0.05);
  without.reset(in, 0.05);
  DOUBLES_EQUAL(with.step(in), without.step(in), 1e-12);
  in.plane_offset_rad += 0.01;
  DOUBLES_EQUAL(-0.01, with.step(in) - without.step(in), 1e-12);
}
