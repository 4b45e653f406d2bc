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
  STRCMP_EQUAL("vehicle.toml:3: key 'app.collect_window_s' = 0.03: out of range; accepted seconds after the cycle "
               "start, 0 < value < cycle.period_s (0.02)",
               r.message.c_str());
  DOUBLES_EQUAL(0.010, s.collect_window_s, 0.0);  // unchanged
}

TEST(AppSettings, AnUnknownKeyIsRefusedWithTheListOfKnownOnes) {
  AppSettings s;
  const auto r = parse_app_settings("[app]\ncan_iface = \"can1\"\n", "f.toml", 0.02, s);
  CHECK_FALSE(r.ok);
  STRCMP_EQUAL("f.toml:2: key 'app.can_iface' = \"can1\": unknown key; accepted the keys of [app]: can_interface, "
               "collect_window_s, lockstep_wait_s, overrun_tolerance_s, realtime_priority",
               r.message.c_str());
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
  STRCMP_EQUAL("f:2: key 'app.realtime_priority' = 120: out of range; accepted an integer 1 .. 99", r.message.c_str());
  const auto t = parse_app_settings("[app]\nrealtime_priority = 12.5\n", "f", 0.02, s);
  STRCMP_EQUAL("f:2: key 'app.realtime_priority' = 12.5: not an integer; accepted an integer 1 .. 99", t.message.c_str());
  const auto n = parse_app_settings("[app]\nlockstep_wait_s = nan\n", "f", 0.02, s);
  STRCMP_EQUAL("f:2: key 'app.lockstep_wait_s' = nan: not a finite number; accepted seconds of wall time, 0.001 .. 60",
               n.message.c_str());
  const auto a = parse_app_settings("app = 3\n", "f", 0.02, s);
  STRCMP_EQUAL("f:1: key 'app' = 3: not a table; accepted a table [app]", a.message.c_str());
}

TEST(AppSettings, ASyntaxErrorNamesTheLine) {
  AppSettings s;
  const auto r = parse_app_settings("[app]\n\ncollect_window_s = = 1\n", "f.toml", 0.02, s);
  CHECK_FALSE(r.ok);
  CHECK_TEXT(contains(r.message, "f.toml:3"), r.message.c_str());
}
