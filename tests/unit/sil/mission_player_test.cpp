#include <optional>
#include <vector>

#include "devices/emulated_devices.hpp"
#include "devices/mission_player.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::sil;
using namespace divepilot::sil::devices;

TEST_GROUP(MissionPlayer){};

TEST(MissionPlayer, HoldsTheStartDepthUntilTheFirstEntryThenAppliesOnlyTheNamedFields) {
  std::vector<MissionSetpoint> m(3);
  m[0].t_s = 2.0;
  m[0].depth_m = 10.0;
  m[0].speed_m_s = 1.5;
  m[1].t_s = 4.0;
  m[1].pitch_rad = -0.1;
  m[2].t_s = 6.0;
  m[2].depth_m = 20.0;
  MissionPlayer p(m, 3.0);
  DOUBLES_EQUAL(3.0, p.at(0.0).depth_m, 0.0);
  CHECK(p.current().mode == hal::ModeRequestCode::kDepth);
  DOUBLES_EQUAL(10.0, p.at(2.0).depth_m, 0.0);  // at t_s exactly
  DOUBLES_EQUAL(1.5, p.current().speed_m_s, 0.0);
  p.at(4.5);
  CHECK(p.current().mode == hal::ModeRequestCode::kPitch);
  DOUBLES_EQUAL(-0.1, p.current().pitch_rad, 0.0);
  DOUBLES_EQUAL(10.0, p.current().depth_m, 0.0);  // not named: kept
  p.at(6.0 - 1e-7);  // k·dt just below 6.0 in floating point still counts as 6.0
  CHECK(p.current().mode == hal::ModeRequestCode::kDepth);
  DOUBLES_EQUAL(20.0, p.current().depth_m, 0.0);
  DOUBLES_EQUAL(1.5, p.current().speed_m_s, 0.0);
  LONGS_EQUAL(3, p.applied());
}

TEST(MissionPlayer, PeriodsInControlSteps) {
  LONGS_EQUAL(5, steps_per_period(50.0, 10.0));
  LONGS_EQUAL(50, steps_per_period(50.0, 1.0));
  LONGS_EQUAL(1, steps_per_period(5.0, 10.0));  // slower control than the frame: every step
}

TEST_GROUP(EmulatedDevices){};

TEST(EmulatedDevices, NamesRoundTrip) {
  for (unsigned i = 0; i < static_cast<unsigned>(Device::kCount); ++i) {
    const auto d = static_cast<Device>(i);
    const auto back = device_from_name(device_name(d));
    CHECK(back.has_value());
    CHECK(*back == d);
  }
  CHECK_FALSE(device_from_name("barometer").has_value());
  DeviceSet s = DeviceSet::all();
  s.remove(Device::kPressure);
  CHECK_FALSE(s.has(Device::kPressure));
  CHECK(s.has(Device::kAttitude));
}

TEST_GROUP(MissionComputerArming){};

using hal::AutopilotMode;
using hal::ModeRequestCode;

// BOOT / IDLE / nothing heard yet: ARM. ARMED or flying: the leg's mode, as the legs change.
TEST(MissionComputerArming, ArmsFirstThenAsksForTheLegsMode) {
  std::vector<MissionSetpoint> m(3);
  m[0].t_s = 0.0;
  m[0].depth_m = 10.0;
  m[1].t_s = 10.0;
  m[1].altitude_m = 8.0;  // an altitude and no depth: altitude mode
  m[2].t_s = 20.0;
  m[2].pitch_rad = 0.1;
  MissionPlayer p(m, 2.0);
  p.at(0.0);
  CHECK(p.request(std::nullopt) == ModeRequestCode::kArm);
  CHECK(p.request(AutopilotMode::kBoot) == ModeRequestCode::kArm);
  CHECK(p.request(AutopilotMode::kIdle) == ModeRequestCode::kArm);
  CHECK(p.request(AutopilotMode::kArmed) == ModeRequestCode::kDepth);
  CHECK(p.request(AutopilotMode::kDepth) == ModeRequestCode::kDepth);
  p.at(10.0);
  CHECK(p.request(AutopilotMode::kDepth) == ModeRequestCode::kAltitude);
  CHECK(p.request(AutopilotMode::kAltitude) == ModeRequestCode::kAltitude);
  p.at(20.0);
  CHECK(p.request(AutopilotMode::kAltitude) == ModeRequestCode::kPitch);
  CHECK_FALSE(p.stood_down());
}

// The autopilot aborted on its own: the mission computer sends kNone from then on, even when the
// autopilot later reports IDLE (it never re-arms) or a new leg starts.
TEST(MissionComputerArming, RespectsAnAbortItDidNotAskForForTheRestOfTheRun) {
  std::vector<MissionSetpoint> m(2);
  m[0].t_s = 0.0;
  m[0].depth_m = 10.0;
  m[1].t_s = 50.0;
  m[1].depth_m = 20.0;
  MissionPlayer p(m, 2.0);
  p.at(0.0);
  CHECK(p.request(AutopilotMode::kArmed) == ModeRequestCode::kDepth);
  CHECK(p.request(AutopilotMode::kAbort) == ModeRequestCode::kNone);
  CHECK(p.stood_down());
  CHECK(p.request(AutopilotMode::kIdle) == ModeRequestCode::kNone);
  p.at(50.0);
  CHECK(p.request(AutopilotMode::kArmed) == ModeRequestCode::kNone);
  // Same for a SURFACE it did not ask for (e.g. the mission-silence failsafe).
  MissionPlayer q(m, 2.0);
  q.at(0.0);
  CHECK(q.request(AutopilotMode::kDepth) == ModeRequestCode::kDepth);
  CHECK(q.request(AutopilotMode::kSurface) == ModeRequestCode::kNone);
  CHECK(q.stood_down());
}

// Its own surface / abort legs are asked for whatever the state, and its own SURFACE is no
// reason to stand down: the next leg is asked for.
TEST(MissionComputerArming, ItsOwnSurfaceAndAbortLegsAreNotATakeOver) {
  std::vector<MissionSetpoint> m(4);
  m[0].t_s = 0.0;
  m[0].depth_m = 10.0;
  m[1].t_s = 10.0;
  m[1].mode = MissionMode::surface;
  m[2].t_s = 20.0;
  m[2].depth_m = 5.0;
  m[3].t_s = 30.0;
  m[3].mode = MissionMode::abort;
  MissionPlayer p(m, 2.0);
  p.at(0.0);
  CHECK(p.request(AutopilotMode::kArmed) == ModeRequestCode::kDepth);
  p.at(10.0);
  CHECK(p.request(AutopilotMode::kDepth) == ModeRequestCode::kSurface);
  CHECK(p.request(AutopilotMode::kSurface) == ModeRequestCode::kSurface);
  p.at(20.0);
  CHECK(p.request(AutopilotMode::kSurface) == ModeRequestCode::kDepth);
  CHECK(p.request(AutopilotMode::kDepth) == ModeRequestCode::kDepth);
  p.at(30.0);
  CHECK(p.request(AutopilotMode::kIdle) == ModeRequestCode::kAbort);
  CHECK(p.request(AutopilotMode::kAbort) == ModeRequestCode::kAbort);
  CHECK_FALSE(p.stood_down());
}
