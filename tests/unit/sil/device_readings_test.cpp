#include <cmath>

#include "devices/device_readings.hpp"
#include "divepilot/hal/can/message_set.hpp"
#include "physics/scenario.hpp"
#include "physics/simulation.hpp"
#include "remus100_fixture.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot;
using namespace divepilot::sil;
using namespace divepilot::sil::test;
using devices::DeviceReadings;

TEST_GROUP(DeviceReadings){};

TEST(DeviceReadings, PressureIsTheTransducerPressureOfTheDepthSensor) {
  Scenario s = load_scenario(sil_path("scenarios/remus100-5-to-15m.toml"));
  s.sensors.depth.channel.noise_sd = 0.0;
  s.sensors.depth.channel.quantum = 0.0;
  Simulation sim(s);
  DeviceReadings r(s);
  r.sample(sim);
  // 5 m of sea water: 101325 + 1025 · 9.80665 · 5 = 151584.1 Pa.
  DOUBLES_EQUAL(151584.08, r.pressure().pressure_pa, 0.01);
  LONGS_EQUAL(0, r.pressure().device_status);
  DOUBLES_EQUAL(DeviceReadings::kWaterTemperatureDegC, r.pressure().temperature_degc, 0.0);
}

TEST(DeviceReadings, ADropoutIsSentAsAnInvalidMeasurement) {
  Scenario s = load_scenario(sil_path("scenarios/remus100-5-to-15m.toml"));
  s.sensors.pitch.dropouts.push_back({0.0, 1.0});
  Simulation sim(s);
  DeviceReadings r(s);
  r.sample(sim);
  LONGS_EQUAL(hal::can::kStatusInvalid, r.attitude().device_status);
  for (int k = 0; k < 60; ++k) sim.step(Commands{0.0, 1500.0});
  r.sample(sim);
  LONGS_EQUAL(0, r.attitude().device_status);
}

TEST(DeviceReadings, NoBottomWithinRangeIsAValidFrameWithoutLock) {
  Scenario s = load_scenario(sil_path("scenarios/remus100-5-to-15m.toml"));
  s.sensors.echo[kEchoDown].max_range_m = 10.0;  // seabed 35 m below: out of range
  Simulation sim(s);
  DeviceReadings r(s);
  r.sample(sim);
  LONGS_EQUAL(0, r.echo(kEchoDown).device_status);
  DOUBLES_EQUAL(0.0, r.echo(kEchoDown).quality_percent, 0.0);
  CHECK(r.echo(kEchoAhead).quality_percent > 0.0);  // the other one (60 m) has the bottom
}

TEST(DeviceReadings, TheSpeedLogSendsTheSpeedSensorAndFlagsItsDropouts) {
  Scenario s = load_scenario(sil_path("scenarios/remus100-5-to-15m.toml"));
  s.sensors.speed.noise_sd = 0.0;
  s.sensors.speed.dropouts.push_back({1.0, 2.0});
  Simulation sim(s);
  DeviceReadings r(s);
  r.sample(sim);
  // Still water: the speed through the water is the surge the scenario starts with.
  DOUBLES_EQUAL(s.initial_state[state_index::u], r.speed_log().speed_m_s, 1e-12);
  CHECK(r.speed_log().speed_m_s > 1.0);  // it starts at cruise speed
  LONGS_EQUAL(0, r.speed_log().device_status);
  for (int k = 0; k < 60; ++k) sim.step(Commands{0.0, 1500.0});  // t = 1.2 s: inside the dropout
  r.sample(sim);
  LONGS_EQUAL(hal::can::kStatusInvalid, r.speed_log().device_status);
}

TEST(DeviceReadings, MotorCurrents) {
  DOUBLES_EQUAL(0.3, DeviceReadings::servo_current_a(0.0, 1.0), 1e-12);
  DOUBLES_EQUAL(2.3, DeviceReadings::servo_current_a(-2.0, 1.0), 1e-12);  // beyond the rate: capped
  DOUBLES_EQUAL(0.5, DeviceReadings::thruster_current_a(0.0, 1525.0), 1e-12);
  DOUBLES_EQUAL(8.5, DeviceReadings::thruster_current_a(-1525.0, 1525.0), 1e-12);
}
