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
