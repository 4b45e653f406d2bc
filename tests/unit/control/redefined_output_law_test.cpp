// The controller of the redefined-output laws (control/nmp/redefined_output_law.hpp): a reset and a
// change of style fly the plane flown, and the observer's plane offset is fed forward.
#include <cmath>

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

// plane_filter_s: fed the same inputs, the filtered law follows y <- y + (1 - e^(-T/tau)) (u - y) of
// the unfiltered one's command u (the cores do not see the filter), starting at the plane flown.
TEST(RedefinedOutputLaw, ThePlaneFilterIsAFirstOrderLagOnTheCommand) {
  InverseServo depth;
  CHECK(depth.init(remus100_jacobian_154(), InverseServoParams{}, kDt).ok());
  PitchHold pitch;
  CHECK(pitch.init(remus100_jacobian_154(), PitchHoldParams{}, kDt).ok());
  RedefinedOutputLaw<InverseServo> plain{depth, pitch, 1.0};
  RedefinedOutputLaw<InverseServo> filtered{depth, pitch, 1.0, 0.1, kDt};
  LawInput in = input();
  plain.reset(in, 0.05);
  filtered.reset(in, 0.05);
  const double a = 1.0 - std::exp(-kDt / 0.1);
  double y = 0.05;
  for (int k = 0; k < 50; ++k) {
    in.heave_pitch_state(model::kHpDepth) = 11.0 + 0.01 * k;
    in.heave_pitch_state(model::kHpPitchRate) = 0.01 * ((k % 3) - 1);  // a noisy gyro
    const double u = plain.step(in);
    y += a * (u - y);
    DOUBLES_EQUAL(y, filtered.step(in), 1e-12);
  }
}
