// Health monitor: actuators against their models, echo sounders, the mission computer, node
// heartbeats / NMT / EMCY, the bus, overruns and the core's own statements. Raise and clear
// cycles are derived from the default config (see health_monitor_test.cpp for the stale rule):
//   servo_jam_s 0.5 s = 25 cycles, servo_slow_s 1 s = 50, thruster_lost_s 1 s = 50 (raise counts);
//   altitude_invalid raise 25 / clear 25; timeouts raise 1 / clear 50; EMCY clear 1.
#include <cmath>
#include <limits>

#include "health_monitor_bench.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::safety;
using namespace divepilot::safety::test;
using divepilot::autopilot::NodeSlot;

namespace {
constexpr std::size_t slot(NodeSlot s) { return static_cast<std::size_t>(s); }
}  // namespace

TEST_GROUP(HealthMonitorServo){};

TEST(HealthMonitorServo, StaleOnTheSeventhCycleAfterTheLastFrame) {
  Bench b;
  b.start();
  b.run_to(100);
  b.servo_on = false;
  LONGS_EQUAL(106, b.until(FaultId::servo_stale, kRaised, 50));
  CHECK_RAISED_ONCE(b, FaultId::servo_stale, 106);
  b.run_to(120);
  b.servo_on = true;
  LONGS_EQUAL(144, b.until(FaultId::servo_stale, kCleared, 100));
  LONGS_EQUAL(bit(FaultId::servo_stale), b.ever_raised);
}

TEST(HealthMonitorServo, NaNFeedbackIsStale) {
  Bench b;
  b.start();
  b.run_to(100);
  b.plane_rad = std::numeric_limits<double>::quiet_NaN();
  LONGS_EQUAL(101, b.until(FaultId::servo_stale, kRaised, 50));  // bad from 100, raise 2
}

// The model expects 0.2 rad from cycle 100, the plane stays at 0: error 0.2 > 0.05 and no motion
// (< 0.002 rad per cycle) from cycle 100, raised on the 25th such cycle.
TEST(HealthMonitorServo, JammedAfterHalfASecondOfErrorWithoutMotion) {
  Bench b;
  b.start();
  b.run_to(100);
  b.obs.plane_expected_rad = 0.2;
  LONGS_EQUAL(124, b.until(FaultId::servo_jammed, kRaised, 100));
  CHECK_RAISED_ONCE(b, FaultId::servo_jammed, 124);
  b.run_to(200);
  b.plane_rad = 0.2;  // freed: tracking from cycle 200
  LONGS_EQUAL(249, b.until(FaultId::servo_jammed, kCleared, 100));
  LONGS_EQUAL(100, b.latch(FaultId::servo_jammed).bad_cycles());
  LONGS_EQUAL(bit(FaultId::servo_jammed), b.ever_raised);
}

// The model expects 0.3 rad from cycle 100; the plane moves 0.003 rad per cycle (above the
// 0.002 rad jam motion) and lags by more than 0.05 rad: slow from cycle 100, raised on the 50th.
TEST(HealthMonitorServo, SlowAfterOneSecondOfErrorWhileMoving) {
  Bench b;
  b.start();
  b.run_to(100);
  b.obs.plane_expected_rad = 0.3;
  const auto lag = [](Bench& x) { x.plane_rad = 0.003 * (x.k - 99); };
  LONGS_EQUAL(149, b.until(FaultId::servo_slow, kRaised, 100, lag));
  CHECK_RAISED_ONCE(b, FaultId::servo_slow, 149);
  DOUBLES_EQUAL(0.15, b.in.servo.angle_rad, 1e-12);
  b.plane_rad = 0.3;  // caught up on cycle 150
  LONGS_EQUAL(199, b.until(FaultId::servo_slow, kCleared, 100));
  LONGS_EQUAL(0, b.latch(FaultId::servo_jammed).bad_cycles());
  LONGS_EQUAL(bit(FaultId::servo_slow), b.ever_raised);
}

TEST(HealthMonitorServo, FollowingTheModelWithinToleranceIsHealthy) {
  Bench b;
  b.start();
  for (int i = 0; i < 2000; ++i) {
    b.obs.plane_expected_rad = 0.2 * std::sin(0.5 * t_of(b.k));
    b.plane_rad = b.obs.plane_expected_rad - 0.04;  // a constant 0.04 rad lag: inside 0.05
    b.step();
  }
  LONGS_EQUAL(0, b.ever_raised);
}

TEST_GROUP(HealthMonitorThruster){};

TEST(HealthMonitorThruster, StaleOnTheSeventhCycleAfterTheLastFrame) {
  Bench b;
  b.start();
  b.run_to(100);
  b.thruster_on = false;
  LONGS_EQUAL(106, b.until(FaultId::thruster_stale, kRaised, 50));
  CHECK_RAISED_ONCE(b, FaultId::thruster_stale, 106);
  b.run_to(120);
  b.thruster_on = true;
  LONGS_EQUAL(144, b.until(FaultId::thruster_stale, kCleared, 100));
  LONGS_EQUAL(bit(FaultId::thruster_stale), b.ever_raised);
}

// 100 rpm against 1500 expected is below half of it: lost from cycle 100, raised on the 50th.
TEST(HealthMonitorThruster, LostAfterOneSecondBelowHalfTheExpectedSpeed) {
  Bench b;
  b.start();
  b.run_to(100);
  b.rpm = 100.0;
  LONGS_EQUAL(149, b.until(FaultId::thruster_lost, kRaised, 100));
  CHECK_RAISED_ONCE(b, FaultId::thruster_lost, 149);
  b.run_to(200);
  b.rpm = 1500.0;
  LONGS_EQUAL(249, b.until(FaultId::thruster_lost, kCleared, 100));
  LONGS_EQUAL(bit(FaultId::thruster_lost), b.ever_raised);
}

TEST(HealthMonitorThruster, NotJudgedBelowTheMinimumExpectedSpeed) {
  Bench b;
  b.obs.thruster_expected_rpm = 200.0;  // < thruster_min_expected_rpm 300: spin-up, idle
  b.rpm = 0.0;
  b.start();
  b.run_to(1000);
  LONGS_EQUAL(0, b.ever_raised);
}

TEST(HealthMonitorThruster, AsternIsJudgedOnMagnitude) {
  Bench b;
  b.obs.thruster_expected_rpm = -800.0;
  b.rpm = -790.0;
  b.start();
  b.run_to(200);
  LONGS_EQUAL(0, b.ever_raised);
  b.rpm = -300.0;  // < 400
  LONGS_EQUAL(249, b.until(FaultId::thruster_lost, kRaised, 100));
}

TEST_GROUP(HealthMonitorAltitude){};

// Both usable: the down beam's range as it is. Without it: the beam ahead's 23.094 m x cos 30 deg
// (pitch 0) = 20.000 m, not its raw range (15 % high).
TEST(HealthMonitorAltitude, DownBeamFirstThenTheBeamAhead) {
  Bench b;
  b.dither = false;  // pitch exactly 0
  b.range_down_m = 19.5;  // a little apart from the beam ahead's 20.000 m, to tell which was used
  b.start();
  b.step();
  CHECK(b.report().altitude_valid);
  DOUBLES_EQUAL(19.5, b.report().altitude_m, 0.0);
  b.quality_down = 0.0;  // no bottom lock below
  b.step();
  CHECK(b.report().altitude_valid);
  DOUBLES_EQUAL(20.0, b.report().altitude_m, 5e-4);
  b.quality_down = 100.0;
  b.range_down_m = std::numeric_limits<double>::quiet_NaN();
  b.step();
  CHECK(b.report().altitude_valid);
  DOUBLES_EQUAL(20.0, b.report().altitude_m, 5e-4);
  b.range_down_m = 19.5;
  b.step();
  DOUBLES_EQUAL(19.5, b.report().altitude_m, 0.0);  // back to the down beam at once
}

// The beam ahead alone, 10 m over a flat seabed (the simulator's geometry, sil/physics/echo_sounder.hpp:
// range = altitude / cos(beam angle + pitch), pitch nose up positive): each range below comes back
// as 10.000 m (+-0.5 mm, the ranges are rounded to the millimetre).
TEST(HealthMonitorAltitude, TheBeamAheadAloneIsRangeTimesCosOfBeamAngleAndPitch) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  struct Case {
    double beam_deg;
    double pitch_deg;
    double range_m;
  };
  const Case cases[] = {
      {30.0, 0.0, 11.547},    // 10 / cos 30: the raw range would be 15 % high
      {30.0, 10.0, 13.054},   // nose up 10: the beam 40 deg off the vertical, 10 / cos 40
      {30.0, -10.0, 10.642},  // nose down 10: 20 deg, 10 / cos 20
      {30.0, 45.0, 38.637},   // 75 deg: still below the 80 deg limit
      {20.0, 0.0, 10.642},    // another mounting (sensors.echo_ahead.beam_angle_deg = 20)
      {0.0, 10.0, 10.154},    // a beam ahead mounted straight down: 10 / cos 10
  };
  for (const Case& c : cases) {
    Bench b;
    b.cfg.echo_ahead_beam_angle_rad = c.beam_deg * kDeg;
    b.dither = false;
    b.pitch_rad = c.pitch_deg * kDeg;
    b.quality_down = 0.0;  // the down beam has no bottom throughout
    b.range_ahead_m = c.range_m;
    b.start();
    b.run_to(10);
    CHECK_TEXT(b.report().attitude_valid, "the pitch is valid");
    CHECK_TRUE(b.report().altitude_valid);
    DOUBLES_EQUAL(10.0, b.report().altitude_m, 5e-4);
  }
}

// The seabed point the beam ahead sees (the min-altitude guard's preview): depth z + r cos(a + theta),
// r sin(a + theta) ahead. At 10 m, pitch 10 deg nose up, the 30 deg beam's 8 m lands 6.128 m
// deeper and 5.142 m ahead; nose down 10 deg: 7.518 m deeper, 2.736 m ahead. It needs the depth and
// the pitch valid; the down beam's altitude is unaffected by it.
TEST(HealthMonitorAltitude, TheBeamAheadGivesTheSeabedPointAhead) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  for (const double pitch_deg : {10.0, -10.0}) {
    Bench b;
    b.dither = false;
    b.pitch_rad = pitch_deg * kDeg;
    b.range_ahead_m = 8.0;
    b.start();
    b.run_to(10);
    const double tilt = (30.0 + pitch_deg) * kDeg;
    CHECK_TRUE(b.report().ahead_seabed_valid);
    DOUBLES_EQUAL(10.0 + 8.0 * std::cos(tilt), b.report().ahead_seabed_depth_m, 1e-9);
    DOUBLES_EQUAL(8.0 * std::sin(tilt), b.report().ahead_seabed_distance_m, 1e-9);
    DOUBLES_EQUAL(20.0, b.report().altitude_m, 1e-9);  // the down beam's, as before
  }
  DOUBLES_EQUAL(16.128, 10.0 + 8.0 * std::cos(40.0 * kDeg), 1e-3);  // the figures above
  DOUBLES_EQUAL(5.142, 8.0 * std::sin(40.0 * kDeg), 1e-3);
  Bench b;
  b.dither = false;
  b.range_ahead_m = 8.0;
  b.start();
  b.run_to(10);
  CHECK_TRUE(b.report().ahead_seabed_valid);
  b.pitch_rad = std::numeric_limits<double>::quiet_NaN();  // no valid pitch: no point
  b.step();
  CHECK_FALSE(b.report().ahead_seabed_valid);
  Bench level;
  level.dither = false;
  level.pitch_rad = 55.0 * kDeg;  // 85 deg off the vertical: no point
  level.range_ahead_m = 8.0;
  level.start();
  level.run_to(10);
  CHECK_FALSE(level.report().ahead_seabed_valid);
}

// Without a valid pitch that cycle the beam ahead gives no altitude (the last one holds, and
// altitude_invalid counts when ALTITUDE needs it): cos(30 deg) alone would be 22 % high at 15 deg
// nose up. Likewise with the beam within 10 deg of level (30 + 55 deg), where the range says
// little about the seabed below.
TEST(HealthMonitorAltitude, TheBeamAheadNeedsAValidPitchAndABeamBelowEightyDegrees) {
  Bench b;
  b.dither = false;
  b.quality_down = 0.0;
  b.range_ahead_m = 11.547;
  b.start();
  b.run_to(10);
  CHECK(b.report().altitude_valid);
  DOUBLES_EQUAL(10.0, b.report().altitude_m, 5e-4);
  b.pitch_rad = std::numeric_limits<double>::quiet_NaN();  // attitude_jump: the pitch is not valid
  b.step();
  CHECK_FALSE(b.report().attitude_valid);
  CHECK_FALSE(b.report().altitude_valid);
  DOUBLES_EQUAL(10.0, b.report().altitude_m, 5e-4);  // held
  b.pitch_rad = 0.0;
  b.attitude_on = false;  // no attitude frames: stale after sensor_stale_s
  b.run_to(100);
  CHECK_FALSE(b.report().attitude_valid);
  CHECK_FALSE(b.report().altitude_valid);
  b.quality_down = 100.0;  // the down beam does not need the pitch
  b.range_down_m = 9.0;
  b.step();
  CHECK(b.report().altitude_valid);
  DOUBLES_EQUAL(9.0, b.report().altitude_m, 0.0);

  Bench level;
  level.dither = false;
  level.pitch_rad = 55.0 * 3.14159265358979323846 / 180.0;  // the beam 85 deg off the vertical
  level.quality_down = 0.0;
  level.range_ahead_m = 60.0;
  level.start();
  level.run_to(10);
  CHECK(level.report().attitude_valid);
  CHECK_FALSE(level.report().altitude_valid);
}

TEST(HealthMonitorAltitude, NeitherBeamUsableIsNoAltitude) {
  Bench b;
  b.obs.altitude_needed = true;
  b.start();
  b.run_to(100);
  CHECK(b.report().altitude_valid);
  b.quality_down = 0.0;                                          // no lock below
  b.range_ahead_m = std::numeric_limits<double>::quiet_NaN();    // a NaN range ahead
  b.step();
  CHECK_FALSE(b.report().altitude_valid);
  DOUBLES_EQUAL(20.0, b.report().altitude_m, 0.0);  // the down beam's last, held
  b.range_ahead_m = -1.0;  // a negative range is no range either
  b.run_to(200);
  CHECK_FALSE(b.report().altitude_valid);
  CHECK(has(b.report().active, FaultId::altitude_invalid));  // needed: raised after 25 cycles
}

TEST(HealthMonitorAltitude, StaleSounderIsNoAltitude) {
  Bench b;
  b.start();
  b.run_to(100);
  b.echo_on = false;  // last frames on cycle 99; echo_stale_s 0.1
  b.run_to(105);
  CHECK(b.report().altitude_valid);  // cycle 104: 0.1 s old, not more
  b.step();
  CHECK_FALSE(b.report().altitude_valid);
}

TEST(HealthMonitorAltitude, InvalidOnlyMattersWhenNeeded) {
  Bench b;
  b.start();
  b.run_to(100);
  b.quality_down = 0.0;
  b.quality_ahead = 0.0;
  b.run_to(1000);
  CHECK_FALSE(b.report().altitude_valid);
  DOUBLES_EQUAL(20.0, b.report().altitude_m, 0.0);  // held
  LONGS_EQUAL(0, b.ever_raised);
}

TEST(HealthMonitorAltitude, InvalidAfterHalfASecondWhenNeeded) {
  Bench b;
  b.obs.altitude_needed = true;
  b.start();
  b.run_to(100);
  b.quality_down = 0.0;
  b.quality_ahead = 0.0;
  LONGS_EQUAL(124, b.until(FaultId::altitude_invalid, kRaised, 100));  // bad from 100
  CHECK_RAISED_ONCE(b, FaultId::altitude_invalid, 124);
  b.run_to(200);
  b.quality_ahead = 50.0;
  LONGS_EQUAL(224, b.until(FaultId::altitude_invalid, kCleared, 100));
  LONGS_EQUAL(bit(FaultId::altitude_invalid), b.ever_raised);
}

TEST(HealthMonitorAltitude, MinAltitudeAtOnceAndHeldWhileTheSounderIsBlind) {
  Bench b;
  b.start();
  b.run_to(100);
  b.range_down_m = 2.9;  // < min_altitude_m 3
  LONGS_EQUAL(100, b.until(FaultId::min_altitude, kRaised, 1));
  CHECK_RAISED_ONCE(b, FaultId::min_altitude, 100);
  b.quality_down = 0.0;
  b.quality_ahead = 0.0;
  b.run_to(400);  // blind for 300 cycles: no evidence of clearance, the fault holds
  CHECK(has(b.report().active, FaultId::min_altitude));
  b.quality_down = 100.0;
  b.range_down_m = 3.5;
  LONGS_EQUAL(524, b.until(FaultId::min_altitude, kCleared, 200));  // good 400..524
  LONGS_EQUAL(bit(FaultId::min_altitude), b.ever_raised);
}

TEST(HealthMonitorAltitude, MinAltitudeOff) {
  Bench b;
  b.cfg.min_altitude_m = 0.0;
  b.range_down_m = 0.5;
  b.start();
  b.run_to(200);
  LONGS_EQUAL(0, b.ever_raised);
}

TEST_GROUP(HealthMonitorMission){};

// The last mission frame is cycle 100's (10 Hz: k % 5 == 0); silent once it is more than 5 s old,
// i.e. from 251 cycles later (5.02 s), raised at once.
TEST(HealthMonitorMission, SilentFiveSecondsAfterTheLastFrame) {
  Bench b;
  b.start();
  b.run_to(101);
  b.mission_on = false;
  LONGS_EQUAL(351, b.until(FaultId::mission_silent, kRaised, 500));
  CHECK_RAISED_ONCE(b, FaultId::mission_silent, 351);
  b.run_to(400);
  b.mission_on = true;  // a frame on cycle 400
  LONGS_EQUAL(449, b.until(FaultId::mission_silent, kCleared, 100));
  LONGS_EQUAL(bit(FaultId::mission_silent), b.ever_raised);
}

TEST(HealthMonitorMission, NeverHeardIsNotSilent) {
  Bench b;  // a vehicle running its mission from its own config
  b.mission_on = false;
  b.start();
  b.run_to(2000);
  LONGS_EQUAL(0, b.ever_raised);
}

TEST(HealthMonitorMission, ModeRequestsAloneKeepItHeard) {
  Bench b;
  b.mission_on = false;
  b.start();
  const auto request_each_second = [](Bench& x) {
    if (x.k % 50 == 0 && x.k <= 1000) x.in.mode_request.stamp_s = t_of(x.k);
  };
  // The last request on cycle 1000: silent from cycle 1251.
  LONGS_EQUAL(1251, b.until(FaultId::mission_silent, kRaised, 2000, request_each_second));
}

TEST_GROUP(HealthMonitorNodes){};

// Heartbeats once a second; the last on cycle 100. Timeout 3 s: silent from 151 cycles later
// (3.02 s), raised at once; back with the heartbeat of cycle 300, cleared 50 cycles later. The
// speed log's silence is part of speed_invalid (health_monitor_speed_test.cpp).
TEST(HealthMonitorNodes, EachNodeSilentThreeSecondsAfterItsLastHeartbeat) {
  const FaultId expected[] = {FaultId::pressure_node_silent, FaultId::attitude_node_silent,
                              FaultId::servo_node_silent,    FaultId::thruster_node_silent,
                              FaultId::echo_node_silent,     FaultId::echo_node_silent,
                              FaultId::count,                FaultId::mission_node_silent};
  static_assert(sizeof expected / sizeof expected[0] == divepilot::autopilot::kNodeSlots);
  for (std::size_t i = 0; i < divepilot::autopilot::kNodeSlots; ++i) {
    if (expected[i] == FaultId::count) continue;
    Bench b;
    b.start();
    b.run_to(101);
    b.heartbeat_on[i] = false;
    LONGS_EQUAL(251, b.until(expected[i], kRaised, 500));
    CHECK_RAISED_ONCE(b, expected[i], 251);
    LONGS_EQUAL(bit(expected[i]), b.report().active);
    b.run_to(300);
    b.heartbeat_on[i] = true;
    LONGS_EQUAL(349, b.until(expected[i], kCleared, 100));
    LONGS_EQUAL(bit(expected[i]), b.ever_raised);
  }
}

TEST(HealthMonitorNodes, NoHeartbeatYetIsNotATimeout) {
  Bench b;  // a node still booting (or not fitted): its data, if missing, goes stale instead
  b.heartbeat_on[slot(NodeSlot::echo_ahead)] = false;
  b.start();
  b.run_to(1000);
  LONGS_EQUAL(0, b.ever_raised);
}

TEST(HealthMonitorNodes, NotOperationalFromTheHeartbeatThatSaysSo) {
  Bench b;
  b.start();
  b.run_to(150);
  b.nmt[slot(NodeSlot::thruster)] = 127;  // pre-operational, in the heartbeat of cycle 150
  LONGS_EQUAL(150, b.until(FaultId::node_not_operational, kRaised, 1));
  CHECK_RAISED_ONCE(b, FaultId::node_not_operational, 150);
  b.run_to(199);
  b.nmt[slot(NodeSlot::thruster)] = 5;  // operational again with the heartbeat of cycle 200
  LONGS_EQUAL(249, b.until(FaultId::node_not_operational, kCleared, 100));
  LONGS_EQUAL(bit(FaultId::node_not_operational), b.ever_raised);
}

TEST(HealthMonitorNodes, ASilentNodesLastStateDoesNotCount) {
  Bench b;
  b.start();
  b.run_to(150);
  b.nmt[slot(NodeSlot::servo)] = 4;  // stopped, and then silent after cycle 150's heartbeat
  b.step();
  b.heartbeat_on[slot(NodeSlot::servo)] = false;
  // Timed out from cycle 301: the heartbeat fault takes over, the NMT state is no longer news.
  LONGS_EQUAL(301, b.until(FaultId::servo_node_silent, kRaised, 500));
  LONGS_EQUAL(350, b.until(FaultId::node_not_operational, kCleared, 100));
}

TEST(HealthMonitorNodes, EmergencyUntilTheErrorReset) {
  Bench b;
  b.start();
  b.run_to(100);
  b.in.nodes[slot(NodeSlot::servo)].emcy_code = 0x5000;
  b.in.nodes[slot(NodeSlot::servo)].emcy_stamp_s = t_of(100);
  LONGS_EQUAL(100, b.until(FaultId::device_emergency, kRaised, 1));
  CHECK_RAISED_ONCE(b, FaultId::device_emergency, 100);
  b.run_to(130);
  b.in.nodes[slot(NodeSlot::servo)].emcy_code = 0x0000;  // error reset
  b.in.nodes[slot(NodeSlot::servo)].emcy_stamp_s = t_of(130);
  LONGS_EQUAL(130, b.until(FaultId::device_emergency, kCleared, 1));
  LONGS_EQUAL(bit(FaultId::device_emergency), b.ever_raised);
}

TEST_GROUP(HealthMonitorBus){};

TEST(HealthMonitorBus, BusOffAtOnceClearedAfterASecond) {
  Bench b;
  b.start();
  b.run_to(100);
  b.in.bus.bus_off = true;
  LONGS_EQUAL(100, b.until(FaultId::bus_off, kRaised, 1));
  CHECK_RAISED_ONCE(b, FaultId::bus_off, 100);
  b.run_to(110);
  b.in.bus.bus_off = false;
  LONGS_EQUAL(159, b.until(FaultId::bus_off, kCleared, 100));
}

TEST(HealthMonitorBus, ErrorPassiveAtOnceClearedAfterASecond) {
  Bench b;
  b.start();
  b.run_to(100);
  b.in.bus.error_passive = true;
  LONGS_EQUAL(100, b.until(FaultId::bus_error_passive, kRaised, 1));
  CHECK_RAISED_ONCE(b, FaultId::bus_error_passive, 100);
  b.run_to(110);
  b.in.bus.error_passive = false;
  LONGS_EQUAL(159, b.until(FaultId::bus_error_passive, kCleared, 100));
  LONGS_EQUAL(bit(FaultId::bus_error_passive), b.ever_raised);
}

// Window 50 cycles (this one and the 49 before), 5 overruns in it: one overrun every 10 cycles
// from cycle 100 makes the 5th on cycle 140; cycle 100's leaves the window on cycle 150, so good
// from 150 and cleared on the 50th good cycle, 199.
TEST(HealthMonitorBus, FiveOverrunsInFiftyCycles) {
  Bench b;
  b.start();
  b.run_to(100);
  const auto every_ten = [](Bench& x) {
    if (x.k >= 100 && x.k <= 140 && x.k % 10 == 0) ++x.in.bus.overruns;
  };
  LONGS_EQUAL(140, b.until(FaultId::overruns, kRaised, 100, every_ten));
  CHECK_RAISED_ONCE(b, FaultId::overruns, 140);
  LONGS_EQUAL(199, b.until(FaultId::overruns, kCleared, 100));
  LONGS_EQUAL(bit(FaultId::overruns), b.ever_raised);
}

TEST(HealthMonitorBus, FiveOverruns49CyclesApartAreInOneWindow) {
  Bench b;
  b.start();
  b.run_to(100);
  const auto every_twelve = [](Bench& x) {
    if (x.k >= 100 && (x.k - 100) % 12 == 0) ++x.in.bus.overruns;
  };
  LONGS_EQUAL(148, b.until(FaultId::overruns, kRaised, 100, every_twelve));  // 100, 112, ..., 148
}

TEST(HealthMonitorBus, OverrunsSpreadWiderThanTheWindowAreNoFault) {
  Bench b;
  b.start();
  const auto every_thirteen = [](Bench& x) {
    if (x.k % 13 == 0) ++x.in.bus.overruns;  // at most 4 in any 50 cycles
  };
  LONGS_EQUAL(-1, b.until(FaultId::overruns, kRaised, 5000, every_thirteen));
}

TEST(HealthMonitorBus, OneLongStallOfFiveCyclesIsAFault) {
  Bench b;
  b.start();
  b.run_to(100);
  b.in.bus.overruns += 5;
  LONGS_EQUAL(100, b.until(FaultId::overruns, kRaised, 1));
}

TEST_GROUP(HealthMonitorCore){};

TEST(HealthMonitorCore, SetpointClippedStraightFromTheCore) {
  Bench b;
  b.start();
  b.run_to(100);
  b.obs.setpoint_clipped = true;
  LONGS_EQUAL(100, b.until(FaultId::setpoint_clipped, kRaised, 1));
  CHECK_RAISED_ONCE(b, FaultId::setpoint_clipped, 100);
  CHECK(has(b.report().raised, FaultId::setpoint_clipped));
  b.run_to(110);
  CHECK_FALSE(has(b.report().raised, FaultId::setpoint_clipped));  // one raise, not one per cycle
  b.obs.setpoint_clipped = false;
  LONGS_EQUAL(159, b.until(FaultId::setpoint_clipped, kCleared, 100));
  CHECK(has(b.report().cleared, FaultId::setpoint_clipped));
  LONGS_EQUAL(0, b.report().active);
}

TEST(HealthMonitorCore, CommandNotFiniteStraightFromTheCore) {
  Bench b;
  b.start();
  b.run_to(100);
  b.obs.command_not_finite = true;
  LONGS_EQUAL(100, b.until(FaultId::command_not_finite, kRaised, 1));
  CHECK_RAISED_ONCE(b, FaultId::command_not_finite, 100);
  b.step();
  b.obs.command_not_finite = false;  // bad on cycles 100 and 101
  LONGS_EQUAL(151, b.until(FaultId::command_not_finite, kCleared, 100));
  LONGS_EQUAL(bit(FaultId::command_not_finite), b.ever_raised);
}

TEST(HealthMonitorCore, InitResetsEverything) {
  Bench b;
  b.start();
  b.run_to(100);
  b.obs.command_not_finite = true;
  b.step();
  CHECK(b.report().active != 0);
  b.start();
  LONGS_EQUAL(0, b.report().active);
  LONGS_EQUAL(0, b.latch(FaultId::command_not_finite).times_raised());
}
