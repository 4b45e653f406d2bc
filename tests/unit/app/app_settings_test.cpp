// The [app] table: defaults, every key, and error messages that name file:line, key, value and
// the allowed range; unknown keys are refused, other tables are not this loader's business.
#include <string>

#include "app/app_settings.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::app::AppSettings;
using divepilot::app::parse_app_settings;

namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_GROUP(AppSettings){};

TEST(AppSettings, NoAppTableKeepsTheDefaults) {
  AppSettings s;
  const auto r = parse_app_settings("[cycle]\nperiod_s = 0.02\n[smc]\nkn_rad = 4.0\n", "f.toml", 0.02, s);
  CHECK_TEXT(r.ok, r.message.c_str());
  STRCMP_EQUAL("can0", s.can_interface.c_str());
  DOUBLES_EQUAL(0.010, s.collect_window_s, 0.0);
  DOUBLES_EQUAL(2.0, s.lockstep_wait_s, 0.0);
  LONGS_EQUAL(80, s.realtime_priority);
}

TEST(AppSettings, EveryKeyIsRead) {
  AppSettings s;
  const auto r = parse_app_settings(
      "[app]\ncan_interface = \"vcan0\"\ncollect_window_s = 0.015\noverrun_tolerance_s = 0\n"
      "lockstep_wait_s = 5\nrealtime_priority = 42\n",
      "f.toml", 0.02, s);
  CHECK_TEXT(r.ok, r.message.c_str());
  STRCMP_EQUAL("vcan0", s.can_interface.c_str());
  DOUBLES_EQUAL(0.015, s.collect_window_s, 0.0);
  DOUBLES_EQUAL(0.0, s.overrun_tolerance_s, 0.0);
  DOUBLES_EQUAL(5.0, s.lockstep_wait_s, 0.0);
  LONGS_EQUAL(42, s.realtime_priority);
}

TEST(AppSettings, ACollectWindowBeyondThePeriodNamesFileLineKeyValueAndRange) {
  AppSettings s;
  const auto r = parse_app_settings("# comment\n[app]\ncollect_window_s = 0.03\n", "vehicle.toml", 0.02, s);
  CHECK_FALSE(r.ok);
  CHECK_TEXT(contains(r.message, "vehicle.toml:3"), r.message.c_str());
  CHECK_TEXT(contains(r.message, "app.collect_window_s"), r.message.c_str());
  CHECK_TEXT(contains(r.message, "0.03"), r.message.c_str());
  CHECK_TEXT(contains(r.message, "0 < value < cycle.period_s (0.02)"), r.message.c_str());
  DOUBLES_EQUAL(0.010, s.collect_window_s, 0.0);  // unchanged
}

TEST(AppSettings, AnUnknownKeyIsRefusedWithTheListOfKnownOnes) {
  AppSettings s;
  const auto r = parse_app_settings("[app]\ncan_iface = \"can1\"\n", "f.toml", 0.02, s);
  CHECK_FALSE(r.ok);
  CHECK_TEXT(contains(r.message, "f.toml:2: app.can_iface = \"can1\": unknown key"), r.message.c_str());
  CHECK_TEXT(contains(r.message, "can_interface"), r.message.c_str());
}

TEST(AppSettings, WrongTypesAndRangesAreRefused) {
  AppSettings s;
  CHECK_FALSE(parse_app_settings("[app]\nrealtime_priority = 0\n", "f", 0.02, s).ok);
  CHECK_FALSE(parse_app_settings("[app]\nrealtime_priority = 12.5\n", "f", 0.02, s).ok);
  CHECK_FALSE(parse_app_settings("[app]\nlockstep_wait_s = \"2\"\n", "f", 0.02, s).ok);
  CHECK_FALSE(parse_app_settings("[app]\nlockstep_wait_s = 100\n", "f", 0.02, s).ok);
  CHECK_FALSE(parse_app_settings("[app]\ncollect_window_s = 0\n", "f", 0.02, s).ok);
  CHECK_FALSE(parse_app_settings("[app]\ncan_interface = \"\"\n", "f", 0.02, s).ok);
  CHECK_FALSE(parse_app_settings("app = 3\n", "f", 0.02, s).ok);
  const auto r = parse_app_settings("[app]\nrealtime_priority = 120\n", "f", 0.02, s);
  CHECK_TEXT(contains(r.message, "f:2: app.realtime_priority = 120: allowed an integer 1 .. 99"), r.message.c_str());
}

TEST(AppSettings, ASyntaxErrorNamesTheLine) {
  AppSettings s;
  const auto r = parse_app_settings("[app]\n\ncollect_window_s = = 1\n", "f.toml", 0.02, s);
  CHECK_FALSE(r.ok);
  CHECK_TEXT(contains(r.message, "f.toml:3"), r.message.c_str());
}
