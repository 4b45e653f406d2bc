// Health monitor, measured signals: depth (stale, frame errors, range, NaN, jump, stuck), the
// depth rate, attitude, and the envelope (max depth now and predicted). Every test states the
// cycle at which the fault must be raised and cleared, derived from the default config:
//   stale     sensor_stale_s 0.1 s = 5 cycles; bad once the last frame is older than that, i.e.
//             from the 6th cycle after it; raise count 2 => raised on the 7th; clear 25 cycles;
//   frame errors: raise 3 (three bad cycles in a row), clear 50;
//   range, NaN, jump, stuck: raise 1, clear 50; stuck after depth_stuck_s 10 s (strictly more);
//   max depth: raise 1, clear 125 (2.5 s).
#include <cmath>
#include <limits>

#include "health_monitor_bench.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::safety;
using namespace divepilot::safety::test;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

// The table is a constant expression: HealthConfig's default member initialiser computes it.
static_assert(HealthConfig{}.latch[static_cast<std::size_t>(FaultId::servo_jammed)].raise_cycles == 25);
static_assert(HealthConfig{}.latch[static_cast<std::size_t>(FaultId::max_depth)].clear_cycles == 125);

TEST_GROUP(HealthMonitorConfig){};

TEST(HealthMonitorConfig, DefaultConfigIsTheDefaultMemberInitialiser) {
  const HealthConfig a = HealthMonitor::default_config();
  const HealthConfig b{};
  for (std::size_t i = 0; i < kFaultCount; ++i) {
    LONGS_EQUAL(b.latch[i].raise_cycles, a.latch[i].raise_cycles);
    LONGS_EQUAL(b.latch[i].clear_cycles, a.latch[i].clear_cycles);
  }
  DOUBLES_EQUAL(0.1, a.sensor_stale_s, 0.0);
}

TEST(HealthMonitorConfig, DefaultLatchTable) {
  const auto& l = HealthMonitor::default_config().latch;
  const auto at = [&l](FaultId f) { return l[static_cast<std::size_t>(f)]; };
  LONGS_EQUAL(2, at(FaultId::depth_stale).raise_cycles);
  LONGS_EQUAL(25, at(FaultId::depth_stale).clear_cycles);
  LONGS_EQUAL(3, at(FaultId::depth_frame_errors).raise_cycles);
  LONGS_EQUAL(1, at(FaultId::depth_jump).raise_cycles);
  LONGS_EQUAL(50, at(FaultId::depth_jump).clear_cycles);
  LONGS_EQUAL(25, at(FaultId::servo_jammed).raise_cycles);   // servo_jam_s 0.5 / 0.02
  LONGS_EQUAL(50, at(FaultId::servo_slow).raise_cycles);     // servo_slow_s 1.0 / 0.02
  LONGS_EQUAL(50, at(FaultId::thruster_lost).raise_cycles);  // thruster_lost_s 1.0 / 0.02
  LONGS_EQUAL(25, at(FaultId::altitude_invalid).raise_cycles);
  LONGS_EQUAL(1, at(FaultId::device_emergency).clear_cycles);
  LONGS_EQUAL(1, at(FaultId::max_depth).raise_cycles);
  LONGS_EQUAL(125, at(FaultId::max_depth).clear_cycles);    // 2.5 s
}

TEST(HealthMonitorConfig, DurationFaultsTakeTheirRaiseCountFromTheirSeconds) {
  HealthConfig c;
  c.servo_jam_s = 0.3;
  c.servo_slow_s = 2.0;
  c.thruster_lost_s = 0.1;
  HealthMonitor m;
  m.init(c, kRho, kSurfacePa, kGravity);
  LONGS_EQUAL(15, m.config().latch[static_cast<std::size_t>(FaultId::servo_jammed)].raise_cycles);
  LONGS_EQUAL(100, m.config().latch[static_cast<std::size_t>(FaultId::servo_slow)].raise_cycles);
  LONGS_EQUAL(5, m.config().latch[static_cast<std::size_t>(FaultId::thruster_lost)].raise_cycles);
}

TEST(HealthMonitorConfig, DefaultLatchesScaleWithThePeriod) {
  const auto l = default_latches(0.01, 0.5, 1.0, 1.0);  // 100 Hz
  LONGS_EQUAL(50, l[static_cast<std::size_t>(FaultId::servo_jammed)].raise_cycles);
  LONGS_EQUAL(250, l[static_cast<std::size_t>(FaultId::max_depth)].clear_cycles);
  LONGS_EQUAL(2, l[static_cast<std::size_t>(FaultId::depth_stale)].raise_cycles);  // cycles, not s
}

TEST_GROUP(HealthMonitorDepth){};

TEST(HealthMonitorDepth, NominalBenchRaisesNothingAndReportsTheDepth) {
  Bench b;
  b.start();
  b.run_to(1000);
  LONGS_EQUAL(0, b.ever_raised);
  CHECK(b.report().depth_valid);
  CHECK(b.report().attitude_valid);
  DOUBLES_EQUAL(10.0005, b.report().depth_m, 1e-9);  // cycle 999 is odd: dithered
  CHECK(b.report().altitude_valid);
  DOUBLES_EQUAL(20.0, b.report().altitude_m, 0.0);  // the down beam first
}

TEST(HealthMonitorDepth, StaleOnTheSeventhCycleAfterTheLastFrame) {
  Bench b;
  b.start();
  b.run_to(100);  // the last frame is cycle 99's
  b.pressure_on = false;
  b.run_to(104);
  CHECK(b.report().depth_valid);  // cycle 103: 4 cycles old
  b.run_to(105);
  CHECK(b.report().depth_valid);  // cycle 104: 0.1 s old, not more
  b.step();
  CHECK_FALSE(b.report().depth_valid);  // cycle 105: older than 0.1 s, not yet raised
  CHECK_FALSE(has(b.report().active, FaultId::depth_stale));
  LONGS_EQUAL(106, b.until(FaultId::depth_stale, kRaised, 50));
  CHECK_RAISED_ONCE(b, FaultId::depth_stale, 106);
  LONGS_EQUAL(bit(FaultId::depth_stale), b.report().active);
  b.run_to(120);
  b.pressure_on = true;  // good again from cycle 120: cleared on its 25th good cycle
  LONGS_EQUAL(144, b.until(FaultId::depth_stale, kCleared, 100));
  CHECK(b.report().depth_valid);
  LONGS_EQUAL(bit(FaultId::depth_stale), b.ever_raised);
}

TEST(HealthMonitorDepth, NeverReceivedIsStaleFromTheSecondCycle) {
  Bench b;
  b.pressure_on = false;
  b.start();
  LONGS_EQUAL(1, b.until(FaultId::depth_stale, kRaised, 10));  // bad from cycle 0, raise 2
  CHECK_FALSE(b.report().depth_valid);
}

TEST(HealthMonitorDepth, FrameErrorsOnThreeCyclesInARow) {
  Bench b;
  b.start();
  b.run_to(100);
  const auto one_error_per_cycle = [](Bench& x) { ++x.in.frame_errors.pressure; };
  LONGS_EQUAL(102, b.until(FaultId::depth_frame_errors, kRaised, 50, one_error_per_cycle));
  CHECK_RAISED_ONCE(b, FaultId::depth_frame_errors, 102);
  CHECK(b.report().depth_valid);  // the frames that got through are good
  for (int i = 0; i < 7; ++i) one_error_per_cycle(b), b.step();  // the last error on cycle 109
  LONGS_EQUAL(159, b.until(FaultId::depth_frame_errors, kCleared, 100));  // 50 good: 110..159
}

TEST(HealthMonitorDepth, TwoErrorCyclesAreNotAFault) {
  Bench b;
  b.start();
  for (int burst = 0; burst < 20; ++burst) {
    b.run_to(100 + 10 * burst);
    for (int i = 0; i < 2; ++i) ++b.in.frame_errors.pressure, b.step();
  }
  LONGS_EQUAL(0, b.ever_raised);
  LONGS_EQUAL(40, b.latch(FaultId::depth_frame_errors).bad_cycles());
}

TEST(HealthMonitorDepth, AboveTheSurfaceIsOutOfRange) {
  Bench b;
  b.depth_m = -0.505;
  b.start();
  b.run_to(100);
  // Rising at 0.5 m/s: -0.505 - 0.01 n is below depth_min_m -1.0 from n = 50 (-1.005).
  const auto rise = [](Bench& x) { x.depth_m = -0.505 - 0.01 * (x.k - 100); };
  LONGS_EQUAL(150, b.until(FaultId::depth_out_of_range, kRaised, 100, rise));
  CHECK_RAISED_ONCE(b, FaultId::depth_out_of_range, 150);
  CHECK_FALSE(b.report().depth_valid);
  DOUBLES_EQUAL(-0.995, b.report().depth_m, 1e-3);  // the last valid depth holds (cycle 149)
  while (b.k <= 160) rise(b), b.step();
  b.depth_m = -0.9;  // back in range on cycle 161 (0.2 m: within the jump allowance)
  LONGS_EQUAL(210, b.until(FaultId::depth_out_of_range, kCleared, 100));
  CHECK(b.report().depth_valid);
  LONGS_EQUAL(bit(FaultId::depth_out_of_range), b.ever_raised);
}

TEST(HealthMonitorDepth, BelowTheRatingIsOutOfRange) {
  Bench b;
  b.cfg.depth_max_m = 10.2;
  b.depth_m = 10.005;
  b.dither = false;
  b.start();
  b.run_to(100);
  const auto dive = [](Bench& x) { x.depth_m = 10.005 + 0.01 * (x.k - 100); };  // > 10.2 from n = 20
  LONGS_EQUAL(120, b.until(FaultId::depth_out_of_range, kRaised, 100, dive));
}

TEST(HealthMonitorDepth, NaNPayloadIsOutOfRangeForOneCycleThenClearsAfterFifty) {
  Bench b;
  b.start();
  b.run_to(100);
  b.depth_m = kNaN;
  LONGS_EQUAL(100, b.until(FaultId::depth_out_of_range, kRaised, 1));
  CHECK_FALSE(b.report().depth_valid);
  CHECK(std::isfinite(b.report().depth_m));
  b.depth_m = 10.0;
  LONGS_EQUAL(150, b.until(FaultId::depth_out_of_range, kCleared, 100));  // good 101..150
  LONGS_EQUAL(1, b.latch(FaultId::depth_out_of_range).bad_cycles());
}

// The 5 m spike: SignalMonitor alone would compare the sample after the spike with the spike and
// call it a second jump; the gate compares with the last accepted sample, so only the spike is.
TEST(HealthMonitorDepth, FiveMetreSpikeIsOneJumpAndTheNextGenuineSampleIsNot) {
  Bench b;
  b.start();
  b.run_to(100);
  const double before = b.report().depth_m;
  b.depth_m = 15.0;
  LONGS_EQUAL(100, b.until(FaultId::depth_jump, kRaised, 1));
  CHECK_RAISED_ONCE(b, FaultId::depth_jump, 100);
  CHECK_FALSE(b.report().depth_valid);
  DOUBLES_EQUAL(before, b.report().depth_m, 0.0);  // the spike never reaches the core
  b.depth_m = 10.0;
  b.step();  // cycle 101: genuine
  LONGS_EQUAL(1, b.latch(FaultId::depth_jump).bad_cycles());
  CHECK_FALSE(b.report().depth_valid);  // until the fault clears
  LONGS_EQUAL(150, b.until(FaultId::depth_jump, kCleared, 100));  // 50 good: 101..150
  CHECK(b.report().depth_valid);
  DOUBLES_EQUAL(10.0, b.report().depth_m, 1e-9);  // cycle 150 is even: not dithered
  LONGS_EQUAL(1, b.latch(FaultId::depth_jump).times_raised());
  LONGS_EQUAL(1, b.latch(FaultId::depth_jump).bad_cycles());
  CHECK(std::fabs(b.report().depth_rate_m_s) < 0.01);  // the spike is not in the rate
  LONGS_EQUAL(bit(FaultId::depth_jump), b.ever_raised);
}

TEST(HealthMonitorDepth, SpikeHeldForFiveFramesIsRejectedOnEveryFrame) {
  Bench b;  // a 10 Hz sensor read at 50 Hz repeats its spike for five frames
  b.start();
  b.run_to(100);
  b.depth_m = 15.0;
  LONGS_EQUAL(100, b.until(FaultId::depth_jump, kRaised, 1));
  b.run_to(105);
  b.depth_m = 10.0;
  LONGS_EQUAL(154, b.until(FaultId::depth_jump, kCleared, 100));  // good 105..154
  LONGS_EQUAL(5, b.latch(FaultId::depth_jump).bad_cycles());
}

// A persistent 5.03 m step (a bias change) is accepted once the vehicle could have got there:
// the reference is cycle 99's sample; at cycle 99 + n the gate allows 3 m/s * 0.02 n + 0.5 m,
// which exceeds 5.03 m from n = 76 (5.06 m): jumps on cycles 100..174, accepted on 175.
TEST(HealthMonitorDepth, PersistentStepIsAcceptedOnceReachable) {
  Bench b;
  b.dither = false;
  b.start();
  b.run_to(100);
  b.depth_m = 15.03;
  LONGS_EQUAL(224, b.until(FaultId::depth_jump, kCleared, 300));  // 50 good: 175..224
  LONGS_EQUAL(75, b.latch(FaultId::depth_jump).bad_cycles());
  CHECK(b.report().depth_valid);
  DOUBLES_EQUAL(15.03, b.report().depth_m, 1e-9);
}

TEST(HealthMonitorDepth, FrozenValueIsStuckAfterTenSeconds) {
  Bench b;
  b.start();
  b.run_to(100);
  b.depth_m = 10.2;  // frozen from cycle 100 (t = 2.0 s): stuck once a sample is > 10 s later
  b.dither = false;
  const auto dither_attitude = [](Bench& x) { x.q_rad_s = (x.k & 1) != 0 ? 1e-4 : 0.0; x.pitch_rad = x.q_rad_s; };
  LONGS_EQUAL(601, b.until(FaultId::depth_stuck, kRaised, 1000, dither_attitude));  // t = 12.02 s
  CHECK_RAISED_ONCE(b, FaultId::depth_stuck, 601);
  CHECK_FALSE(b.report().depth_valid);
  b.run_to(700);
  b.dither = true;  // alive again from cycle 700
  b.depth_m = 10.0;
  LONGS_EQUAL(749, b.until(FaultId::depth_stuck, kCleared, 100));
  LONGS_EQUAL(bit(FaultId::depth_stuck), b.ever_raised);
}

TEST(HealthMonitorDepth, StuckCheckOffForNoiselessSimulations) {
  Bench b;
  b.cfg.depth_stuck_s = 0.0;
  b.cfg.attitude_stuck_s = 0.0;
  b.dither = false;
  b.start();
  b.run_to(90000);  // 30 min of an exactly constant signal
  LONGS_EQUAL(0, b.ever_raised);
}

TEST_GROUP(HealthMonitorDepthRate){};

// First valid sample at cycle 0, then one slope of exactly 0.5 m/s per cycle: the exact
// first-order step gives rate_k = 0.5 (1 - e^(-0.02 k / tau)); after 5 tau (k = 250) that is
// 0.49663, within 1 % of 0.5.
TEST(HealthMonitorDepthRate, RampReachesItsSlopeWithinOnePercentAfterFiveTimeConstants) {
  Bench b;
  b.dither = false;
  b.start();
  const auto ramp = [](Bench& x) { x.depth_m = 5.0 + 0.01 * x.k; };
  while (b.k <= 250) ramp(b), b.step();
  const double tau = b.cfg.depth_rate_time_constant_s;
  DOUBLES_EQUAL(0.5 * (1.0 - std::exp(-0.02 * 250 / tau)), b.report().depth_rate_m_s, 1e-9);
  DOUBLES_EQUAL(0.5, b.report().depth_rate_m_s, 0.005);
}

// The default scenario's depth sensor: 10 Hz samples held for five 50 Hz frames. Each new sample
// is one 2.5 m/s slope among four zeros: the filter jumps by alpha * 2 m/s = 0.04 m/s and decays
// between, so the rate stays within 0.05 m/s of the ramp's 0.5 m/s.
TEST(HealthMonitorDepthRate, TenHertzStaircaseStaysWithinRipple) {
  Bench b;
  b.dither = false;
  b.start();
  const auto staircase = [](Bench& x) { x.depth_m = 5.0 + 0.05 * (x.k / 5); };
  double worst = 0.0;
  while (b.k <= 1000) {
    staircase(b);
    b.step();
    if (b.k > 300) worst = std::fmax(worst, std::fabs(b.report().depth_rate_m_s - 0.5));
  }
  CHECK(worst < 0.05);
}

TEST(HealthMonitorDepthRate, HeldWhileTheDepthIsInvalid) {
  Bench b;
  b.dither = false;
  b.start();
  const auto ramp = [](Bench& x) { x.depth_m = 5.0 + 0.01 * x.k; };
  while (b.k < 300) ramp(b), b.step();
  const double rate = b.report().depth_rate_m_s;
  b.depth_m = kNaN;
  b.run_to(400);
  DOUBLES_EQUAL(rate, b.report().depth_rate_m_s, 0.0);
  DOUBLES_EQUAL(5.0 + 0.01 * 299, b.report().depth_m, 1e-9);
}

TEST_GROUP(HealthMonitorAttitude){};

TEST(HealthMonitorAttitude, StaleOnTheSeventhCycleAfterTheLastFrame) {
  Bench b;
  b.start();
  b.run_to(100);
  b.attitude_on = false;
  LONGS_EQUAL(106, b.until(FaultId::attitude_stale, kRaised, 50));
  CHECK_RAISED_ONCE(b, FaultId::attitude_stale, 106);
  CHECK_FALSE(b.report().attitude_valid);
  b.run_to(120);
  b.attitude_on = true;
  LONGS_EQUAL(144, b.until(FaultId::attitude_stale, kCleared, 100));
  CHECK(b.report().attitude_valid);
  LONGS_EQUAL(bit(FaultId::attitude_stale), b.ever_raised);
}

TEST(HealthMonitorAttitude, FrameErrorsOnThreeCyclesInARow) {
  Bench b;
  b.start();
  b.run_to(100);
  const auto one_error_per_cycle = [](Bench& x) { ++x.in.frame_errors.attitude; };
  LONGS_EQUAL(102, b.until(FaultId::attitude_frame_errors, kRaised, 50, one_error_per_cycle));
  CHECK_RAISED_ONCE(b, FaultId::attitude_frame_errors, 102);
  for (int i = 0; i < 7; ++i) one_error_per_cycle(b), b.step();
  LONGS_EQUAL(159, b.until(FaultId::attitude_frame_errors, kCleared, 100));
}

// pitch_max_rate 2 rad/s * 0.02 s + 0.05 rad allowance = 0.09 rad per cycle.
TEST(HealthMonitorAttitude, PitchSpikeIsOneJump) {
  Bench b;
  b.start();
  b.run_to(100);
  b.pitch_rad = 0.3;
  LONGS_EQUAL(100, b.until(FaultId::attitude_jump, kRaised, 1));
  CHECK_RAISED_ONCE(b, FaultId::attitude_jump, 100);
  CHECK_FALSE(b.report().attitude_valid);
  b.pitch_rad = 0.0;
  LONGS_EQUAL(150, b.until(FaultId::attitude_jump, kCleared, 100));
  LONGS_EQUAL(1, b.latch(FaultId::attitude_jump).bad_cycles());
  CHECK(b.report().attitude_valid);
  LONGS_EQUAL(bit(FaultId::attitude_jump), b.ever_raised);
}

TEST(HealthMonitorAttitude, FastButPhysicalPitchIsNoJump) {
  Bench b;  // pitching up at 1.5 rad/s: 0.03 rad per cycle, inside 0.09
  b.start();
  while (b.k < 25) b.pitch_rad = 1.5 * t_of(b.k), b.step();
  LONGS_EQUAL(0, b.ever_raised);
  CHECK(b.report().attitude_valid);
}

TEST(HealthMonitorAttitude, NaNPitchOrRateIsAnAttitudeJump) {
  Bench b;
  b.start();
  b.run_to(100);
  b.pitch_rad = kNaN;
  LONGS_EQUAL(100, b.until(FaultId::attitude_jump, kRaised, 1));
  CHECK_FALSE(b.report().attitude_valid);
  b.pitch_rad = 0.0;
  b.run_to(200);
  b.q_rad_s = std::numeric_limits<double>::infinity();
  LONGS_EQUAL(200, b.until(FaultId::attitude_jump, kRaised, 1));
  LONGS_EQUAL(2, b.latch(FaultId::attitude_jump).times_raised());
  DOUBLES_EQUAL(t_of(100), b.latch(FaultId::attitude_jump).first_raised_s(), 1e-9);
}

TEST(HealthMonitorAttitude, FrozenGyroIsStuckAfterTenSeconds) {
  Bench b;
  b.start();
  b.run_to(100);
  b.dither = false;  // q frozen at 0.01 from cycle 100 (t = 2 s); keep the depth alive
  b.q_rad_s = 0.01;
  const auto dither_depth = [](Bench& x) { x.depth_m = (x.k & 1) != 0 ? 10.001 : 10.0; };
  LONGS_EQUAL(601, b.until(FaultId::attitude_stuck, kRaised, 1000, dither_depth));
  CHECK_RAISED_ONCE(b, FaultId::attitude_stuck, 601);
  CHECK_FALSE(b.report().attitude_valid);
  b.run_to(700);
  b.dither = true;  // alive again from cycle 700
  b.q_rad_s = 0.0;
  LONGS_EQUAL(749, b.until(FaultId::attitude_stuck, kCleared, 100));
  LONGS_EQUAL(bit(FaultId::attitude_stuck), b.ever_raised);
}

TEST_GROUP(HealthMonitorMaxDepth){};

// A vehicle diving at exactly 0.5 m/s for 73 s (the rate filter has long converged): with a 5 s
// horizon the prediction adds 2.5 m, so max_depth 40.005 is predicted once the depth exceeds
// 37.505 m: depth 1 + 0.01 k > 37.505 from k = 3651 (37.51 m), 2.5 m before the limit.
TEST(HealthMonitorMaxDepth, PredictedFromTheDepthRateWithinTheHorizon) {
  Bench b;
  b.cfg.max_depth_m = 40.005;
  b.dither = false;
  b.start();
  const auto dive = [](Bench& x) { x.depth_m = 1.0 + 0.01 * x.k; };
  const auto attitude_alive = [](Bench& x) { x.q_rad_s = (x.k & 1) != 0 ? 1e-4 : 0.0; };
  LONGS_EQUAL(3651, b.until(FaultId::max_depth, kRaised, 5000, [&](Bench& x) { dive(x), attitude_alive(x); }));
  CHECK_RAISED_ONCE(b, FaultId::max_depth, 3651);
  DOUBLES_EQUAL(37.51, b.report().depth_m, 1e-9);
  DOUBLES_EQUAL(0.5, b.report().depth_rate_m_s, 1e-9);
  LONGS_EQUAL(bit(FaultId::max_depth), b.report().active);
  LONGS_EQUAL(bit(FaultId::max_depth), b.ever_raised);
  // Levelling off at 37.51 m: the first held sample cuts the rate to 0.49 m/s, predicted 39.96 m
  // < 40.005 m, so good from cycle 3652 and cleared on the 125th good cycle.
  LONGS_EQUAL(3776, b.until(FaultId::max_depth, kCleared, 500, attitude_alive));
}

TEST(HealthMonitorMaxDepth, RisingVehicleIsNotPredictedDeeper) {
  Bench b;
  b.cfg.max_depth_m = 40.0;
  b.depth_m = 39.9;
  b.dither = false;
  b.start();
  const auto rise = [](Bench& x) { x.depth_m = 39.9 - 0.01 * x.k; x.q_rad_s = (x.k & 1) != 0 ? 1e-4 : 0.0; };
  while (b.k < 500) rise(b), b.step();
  LONGS_EQUAL(0, b.ever_raised);
  CHECK(b.report().depth_rate_m_s < -0.4);
}

TEST(HealthMonitorMaxDepth, DeeperThanTheLimitIsRaisedOnTheFirstCycle) {
  Bench b;
  b.cfg.max_depth_m = 10.0;
  b.depth_m = 10.01;  // no rate: the depth alone
  b.start();
  LONGS_EQUAL(0, b.until(FaultId::max_depth, kRaised, 1));
  CHECK_RAISED_ONCE(b, FaultId::max_depth, 0);
  DOUBLES_EQUAL(0.0, b.report().depth_rate_m_s, 0.0);
}

// Depth lost while beyond the limit: unknown is neither deep nor safe, so the fault holds far
// beyond its 125-cycle clear count; it clears 125 valid, safe cycles after the sensor is back.
TEST(HealthMonitorMaxDepth, VerdictHoldsWhileTheDepthIsInvalid) {
  Bench b;
  b.cfg.max_depth_m = 10.0;
  b.depth_m = 10.5;
  b.start();
  LONGS_EQUAL(0, b.until(FaultId::max_depth, kRaised, 1));
  b.run_to(100);
  b.pressure_on = false;  // depth invalid from cycle 105
  b.run_to(600);
  CHECK(has(b.report().active, FaultId::max_depth));
  CHECK_FALSE(b.report().depth_valid);
  b.pressure_on = true;  // back at 9 m: depth_stale clears on cycle 624, depth valid from then
  b.depth_m = 9.0;
  LONGS_EQUAL(748, b.until(FaultId::max_depth, kCleared, 500));  // good 624..748
  LONGS_EQUAL(1, b.latch(FaultId::max_depth).times_raised());
}
