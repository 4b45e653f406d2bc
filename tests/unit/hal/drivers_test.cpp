#include <cmath>
#include <cstdint>

#include "divepilot/hal/drivers/autopilot_devices.hpp"
#include "divepilot/hal/drivers/attitude_sensor.hpp"
#include "divepilot/hal/drivers/echo_sounder.hpp"
#include "divepilot/hal/drivers/mission_link.hpp"
#include "divepilot/hal/drivers/pressure_sensor.hpp"
#include "divepilot/hal/drivers/stern_plane_servo.hpp"
#include "divepilot/hal/drivers/sync_producer.hpp"
#include "divepilot/hal/drivers/thruster.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::hal;
using namespace divepilot::hal::drivers;
using namespace std::chrono_literals;

namespace {
template <typename Frame>
Frame stamped(Frame f, Nanoseconds t) {
  f.stamp = t;
  return f;
}
}  // namespace

TEST_GROUP(SensorDrivers){};

TEST(SensorDrivers, PressureFrameBecomesAStampedReading) {
  PressureSensorDevice device;
  PressureSensorDriver driver;
  CanFrame f{};
  CHECK(device.encode(PressureReading{{}, 201'325.0, 12.34, 0x02}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kValid, driver.handle(stamped(f, 5ms)));
  CHECK(driver.has_value());
  DOUBLES_EQUAL(201'325.0, driver.latest().pressure_pa, 0.5);
  DOUBLES_EQUAL(12.34, driver.latest().temperature_degc, 0.005);
  UNSIGNED_LONGS_EQUAL(0x02, driver.latest().device_status);  // degraded is passed on, not rejected
  CHECK(driver.latest().stamp == 5ms);
}

TEST(SensorDrivers, DeviceInvalidFlagRejectsAndKeepsTheLastGoodReading) {
  PressureSensorDevice device;
  PressureSensorDriver driver;
  CanFrame f{};
  CHECK(device.encode(PressureReading{{}, 150'000.0, 10.0, 0}, f).ok());
  (void)driver.handle(stamped(f, 1ms));
  CHECK(device.encode(PressureReading{{}, 999'999.0, 10.0, can::kStatusInvalid}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kDeviceInvalid, driver.handle(stamped(f, 2ms)));
  DOUBLES_EQUAL(150'000.0, driver.latest().pressure_pa, 0.5);
  CHECK(driver.latest().stamp == 1ms);
  UNSIGNED_LONGS_EQUAL(1, driver.statistics().device_invalid);
  ENUMS_EQUAL_INT(FrameStatus::kDeviceInvalid, driver.last_status());
}

TEST(SensorDrivers, OutOfRangeRawValueIsRejectedAndCounted) {
  AttitudeSensorDriver driver;
  CanFrame f{};
  f.id = can::kAttitude.cob_id();
  f.dlc = can::kAttitude.dlc;
  can::Payload d{};
  can::insert_raw(d, can::kAttitude.signals[0], 32000);  // 3.2 rad/s > 3 rad/s
  f.data = d;
  ENUMS_EQUAL_INT(FrameStatus::kOutOfRange, driver.handle(f));
  UNSIGNED_LONGS_EQUAL(1, driver.statistics().out_of_range);
  CHECK_FALSE(driver.has_value());
}

TEST(SensorDrivers, WrongDlcIsMalformedAndOtherIdsAreNotMine) {
  AttitudeSensorDriver driver;
  AttitudeSensorDevice device;
  CanFrame f{};
  CHECK(device.encode(AttitudeReading{{}, 0.1, -0.2, 0.3, 0}, f).ok());
  f.dlc = 8;
  ENUMS_EQUAL_INT(FrameStatus::kMalformed, driver.handle(f));
  f.id = 0x190;
  ENUMS_EQUAL_INT(FrameStatus::kNotMine, driver.handle(f));
  UNSIGNED_LONGS_EQUAL(1, driver.statistics().rejected());
}

TEST(SensorDrivers, AttitudeAndBothEchoSoundersRoundTrip) {
  AttitudeSensorDevice att_dev;
  AttitudeSensorDriver att;
  CanFrame f{};
  CHECK(att_dev.encode(AttitudeReading{{}, -0.0123, 0.2345, 2.9999, 0}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kValid, att.handle(f));
  DOUBLES_EQUAL(-0.0123, att.latest().pitch_rate_rad_s, 5e-5);
  DOUBLES_EQUAL(0.2345, att.latest().pitch_rad, 5e-5);
  DOUBLES_EQUAL(2.9999, att.latest().roll_rate_rad_s, 5e-5);

  DownEchoSounderDevice down_dev;
  AheadEchoSounderDevice ahead_dev;
  DownEchoSounderDriver down;
  AheadEchoSounderDriver ahead;
  CHECK(down_dev.encode(EchoSounderReading{{}, 12.34, 87, 0}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kNotMine, ahead.handle(f));
  ENUMS_EQUAL_INT(FrameStatus::kValid, down.handle(f));
  CHECK(ahead_dev.encode(EchoSounderReading{{}, 199.99, 0, 0}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kValid, ahead.handle(f));
  DOUBLES_EQUAL(12.34, down.latest().range_m, 0.005);
  DOUBLES_EQUAL(87, down.latest().quality_percent, 0);
  DOUBLES_EQUAL(199.99, ahead.latest().range_m, 0.005);
}

TEST_GROUP(ActuatorDrivers){};

TEST(ActuatorDrivers, ServoCommandCarriesCounterAndCrcAndTheDeviceSideChecksThem) {
  SternPlaneServoDriver autopilot;
  SternPlaneServoCommandReceiver servo;
  CanFrame f{};
  for (int k = 0; k < 20; ++k) {  // across the counter wrap
    const double angle = 0.03 * (k - 10);
    CHECK(autopilot.encode(SternServoCommand{{}, angle}, f).ok());
    UNSIGNED_LONGS_EQUAL(0x220, f.id);
    ENUMS_EQUAL_INT(FrameStatus::kValid, servo.handle(f));
    DOUBLES_EQUAL(angle, servo.latest().angle_rad, 5e-5);
  }
  ENUMS_EQUAL_INT(FrameStatus::kRepeatedCounter, servo.handle(f));  // the same frame again
  UNSIGNED_LONGS_EQUAL(1, servo.statistics().repeated_counter);
  UNSIGNED_LONGS_EQUAL(20, servo.statistics().valid);
}

TEST(ActuatorDrivers, LostCommandIsASkipAndTheStreamRecovers) {
  ThrusterDriver autopilot;
  ThrusterCommandReceiver thruster;
  CanFrame f{};
  CHECK(autopilot.encode(ThrusterCommand{{}, 1200}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kValid, thruster.handle(f));
  CHECK(autopilot.encode(ThrusterCommand{{}, 1300}, f).ok());  // lost on the bus
  CHECK(autopilot.encode(ThrusterCommand{{}, 1400}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kSkippedCounter, thruster.handle(f));
  DOUBLES_EQUAL(1200, thruster.latest().speed_rpm, 0);  // the skipped frame is not used
  CHECK(autopilot.encode(ThrusterCommand{{}, 1500}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kValid, thruster.handle(f));
  DOUBLES_EQUAL(1500, thruster.latest().speed_rpm, 0);
  UNSIGNED_LONGS_EQUAL(1, thruster.statistics().skipped_counter);
}

TEST(ActuatorDrivers, CorruptedCommandIsABadCrcAndDoesNotDisturbTheCounter) {
  SternPlaneServoDriver autopilot;
  SternPlaneServoCommandReceiver servo;
  CanFrame f{};
  CHECK(autopilot.encode(SternServoCommand{{}, 0.1}, f).ok());
  (void)servo.handle(f);
  CHECK(autopilot.encode(SternServoCommand{{}, 0.2}, f).ok());
  CanFrame bad = f;
  bad.data[0] ^= 0x10;
  ENUMS_EQUAL_INT(FrameStatus::kBadCrc, servo.handle(bad));
  ENUMS_EQUAL_INT(FrameStatus::kValid, servo.handle(f));  // the good copy is still in sequence
  UNSIGNED_LONGS_EQUAL(1, servo.statistics().bad_crc);
}

TEST(ActuatorDrivers, OutOfRangeCommandIsNotSentAndDoesNotAdvanceTheCounter) {
  SternPlaneServoDriver autopilot;
  SternPlaneServoCommandReceiver servo;
  CanFrame f{};
  CHECK(autopilot.encode(SternServoCommand{{}, 0.0}, f).ok());
  (void)servo.handle(f);
  const auto r = autopilot.encode(SternServoCommand{{}, 0.9}, f);
  ENUMS_EQUAL_INT(can::CodecStatus::kValueRejected, r.status);
  ENUMS_EQUAL_INT(can::CodecStatus::kValueRejected, autopilot.encode(SternServoCommand{{}, std::nan("")}, f).status);
  CHECK(autopilot.encode(SternServoCommand{{}, 0.6}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kValid, servo.handle(f));  // no skip seen by the servo
}

TEST(ActuatorDrivers, FeedbackFramesRoundTrip) {
  SternPlaneServoDevice servo_dev;
  SternPlaneServoDriver servo;
  ThrusterDevice thr_dev;
  ThrusterDriver thr;
  CanFrame f{};
  CHECK(servo_dev.encode(SternServoFeedback{{}, -0.6, 19.999, 0}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kValid, servo.handle(stamped(f, 3ms)));
  DOUBLES_EQUAL(-0.6, servo.feedback().angle_rad, 5e-5);
  DOUBLES_EQUAL(19.999, servo.feedback().current_a, 5e-4);
  CHECK(servo.feedback().stamp == 3ms);
  CHECK(thr_dev.encode(ThrusterFeedback{{}, -3000, 99.99, 0}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kValid, thr.handle(f));
  DOUBLES_EQUAL(-3000, thr.feedback().speed_rpm, 0);
  DOUBLES_EQUAL(99.99, thr.feedback().current_a, 0.005);
}

TEST_GROUP(MissionLink){};

TEST(MissionLink, SetpointsAndModeRequestsAreCheckedAndDecoded) {
  MissionSetpointSender setpoints;
  MissionModeSender modes;
  MissionLinkDriver link;
  CanFrame f{};
  CHECK(setpoints.encode(MissionSetpoints{{}, 15.0, 10.0, 2.0}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kValid, link.handle(f));
  DOUBLES_EQUAL(15.0, link.setpoints().depth_m, 0.005);
  DOUBLES_EQUAL(10.0, link.setpoints().altitude_m, 0.005);
  DOUBLES_EQUAL(2.0, link.setpoints().speed_m_s, 0.01);
  ENUMS_EQUAL_INT(FrameStatus::kRepeatedCounter, link.handle(f));
  CHECK(modes.encode(MissionModeRequest{{}, ModeRequestCode::kAltitude, -0.1}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kValid, link.handle(f));
  ENUMS_EQUAL_INT(ModeRequestCode::kAltitude, link.mode_request().mode);
  DOUBLES_EQUAL(-0.1, link.mode_request().pitch_rad, 5e-5);
  UNSIGNED_LONGS_EQUAL(1, link.setpoint_statistics().repeated_counter);
}

TEST(MissionLink, UnknownModeNumberIsOutOfRange) {
  MissionLinkDriver link;
  CanFrame f{};
  MissionModeSender modes;
  CHECK(modes.encode(MissionModeRequest{{}, ModeRequestCode::kDepth, 0}, f).ok());
  can::Payload d = f.data;
  can::insert_raw(d, can::kMissionMode.signals[0], 9);
  f.data = d;
  can::insert_raw(d, can::kMissionMode.signals[3], can::frame_crc(f.id, d, f.dlc));
  f.data = d;
  ENUMS_EQUAL_INT(FrameStatus::kOutOfRange, link.handle(f));
}

TEST(MissionLink, StatusRoundTrip) {
  MissionLinkDriver link;
  AutopilotStatusReceiver monitor;
  CanFrame f{};
  const AutopilotStatus s{{}, AutopilotMode::kAbort, 0x0ABC, 201, 654.32, -3.1416, 127.5};
  CHECK(link.encode(s, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kValid, monitor.handle(f));
  ENUMS_EQUAL_INT(AutopilotMode::kAbort, monitor.latest().mode);
  UNSIGNED_LONGS_EQUAL(0x0ABC, monitor.latest().faults);
  UNSIGNED_LONGS_EQUAL(201, monitor.latest().cycle_counter);
  DOUBLES_EQUAL(654.32, monitor.latest().depth_m, 0.005);
  DOUBLES_EQUAL(-3.1416, monitor.latest().pitch_rad, 5e-5);
  DOUBLES_EQUAL(127.5, monitor.latest().altitude_m, 0);
}

TEST_GROUP(AutopilotDevices){};

TEST(AutopilotDevices, SyncCounterRuns1To240AndWraps) {
  SyncProducer sync;
  for (unsigned k = 1; k <= 240; ++k) {
    const CanFrame f = sync.next();
    UNSIGNED_LONGS_EQUAL(0x080, f.id);
    UNSIGNED_LONGS_EQUAL(k, *sync_counter(f));
  }
  UNSIGNED_LONGS_EQUAL(1, *sync_counter(sync.next()));
  CanFrame zero{};
  zero.id = 0x080;
  zero.dlc = 1;
  CHECK_FALSE(sync_counter(zero).has_value());
}

TEST(AutopilotDevices, CycleCompletesWhenEverySensorAndActuatorAnswered) {
  AutopilotDevices devices;
  devices.begin_cycle();
  UNSIGNED_LONGS_EQUAL(AutopilotDevices::kAllDevices, devices.missing_this_cycle());
  CanFrame f{};
  PressureSensorDevice p;
  AttitudeSensorDevice a;
  SternPlaneServoDevice s;
  ThrusterDevice t;
  DownEchoSounderDevice echo_down;
  AheadEchoSounderDevice echo_ahead;
  SpeedLogDevice u;
  CHECK(p.encode({{}, 101'325.0, 10, 0}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kValid, devices.handle(f));
  CHECK(a.encode({{}, 0, 0, 0, 0}, f).ok());
  (void)devices.handle(f);
  CHECK(s.encode({{}, 0, 0, 0}, f).ok());
  (void)devices.handle(f);
  CHECK(t.encode({{}, 0, 0, 0}, f).ok());
  (void)devices.handle(f);
  CHECK(echo_down.encode({{}, 10, 90, 0}, f).ok());
  (void)devices.handle(f);
  CHECK(u.encode({{}, 1.5, 0}, f).ok());
  ENUMS_EQUAL_INT(FrameStatus::kValid, devices.handle(f));
  CHECK_FALSE(devices.cycle_complete());
  UNSIGNED_LONGS_EQUAL(1U << static_cast<unsigned>(AutopilotDevices::Device::kEchoAhead), devices.missing_this_cycle());
  CHECK(echo_ahead.encode({{}, 10, 90, 1}, f).ok());  // invalid, but it answered
  ENUMS_EQUAL_INT(FrameStatus::kDeviceInvalid, devices.handle(f));
  CHECK(devices.cycle_complete());
  devices.begin_cycle();
  CHECK_FALSE(devices.cycle_complete());
  f.id = 0x555;
  ENUMS_EQUAL_INT(FrameStatus::kNotMine, devices.handle(f));
  UNSIGNED_LONGS_EQUAL(1, devices.unknown_frames());
}

TEST(AutopilotDevices, FiltersAreExactlyTheConsumedIds) {
  const auto filters = AutopilotDevices::filters();
  // Seven device frames, two mission frames, then the heartbeats (0x700 + id) and EMCYs
  // (0x080 + id) of the eight watched nodes (0x10, 0x11, 0x20, 0x21, 0x30, 0x31, 0x12, 0x40), and
  // the SIL harness's lockstep marker 0x7F0.
  const std::uint32_t expected[] = {0x190, 0x191, 0x1A0, 0x1A1, 0x1B0, 0x1B1, 0x192, 0x201, 0x301,
                                    0x710, 0x711, 0x720, 0x721, 0x730, 0x731, 0x712, 0x740,
                                    0x090, 0x091, 0x0A0, 0x0A1, 0x0B0, 0x0B1, 0x092, 0x0C0, 0x7F0};
  UNSIGNED_LONGS_EQUAL(26, filters.size());
  UNSIGNED_LONGS_EQUAL(sizeof expected / sizeof expected[0], filters.size());
  for (std::size_t i = 0; i < filters.size(); ++i) {
    UNSIGNED_LONGS_EQUAL(expected[i], filters[i].id);
    UNSIGNED_LONGS_EQUAL(0x7FF, filters[i].mask);
  }
}
