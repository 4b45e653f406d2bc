#include "app/app_settings.hpp"

#include <string_view>

#include "app/config/autopilot_config.hpp"

namespace divepilot::app {
namespace {

// A window inside the cycle: lo < value (or lo <= value) and value < period_s.
double window(config::TomlReader& r, std::string_view key, double fallback, bool lo_open, double period_s,
              const std::string& accepted) {
  const double v = r.number_or(key, fallback, 0.0, 1e9, accepted);
  if ((lo_open ? !(v > 0.0) : !(v >= 0.0)) || !(v < period_s)) {
    if (r.has(key)) r.fail(key, "out of range", accepted);
    // A default that no longer fits a faster cycle: the file must set it.
    throw config::ConfigError(r.file() + ": key '" + r.full_key(key) + "' = " + config::TomlReader::number_text(v) +
                              " (the default) is not shorter than cycle.period_s = " + config::TomlReader::number_text(period_s) +
                              "; set it below the period");
  }
  return v;
}

}  // namespace

void read_app_settings(config::TomlReader& root, double period_s, AppSettings& out) {
  AppSettings s = out;
  const std::string p = config::TomlReader::number_text(period_s);
  // Without [app] the same reads run on an empty table: the defaults must still fit the period.
  const toml::table none;  // the reader keeps a pointer: the table must outlive it
  config::TomlReader r = root.has("app") ? root.table("app") : config::TomlReader(none, root.file(), "app");
  if (const toml::node* n = r.node("can_interface"); n != nullptr) {
    const auto* name = n->as_string();
    // IFNAMSIZ is 16 including the terminator.
    if (name == nullptr || name->get().empty() || name->get().size() > 15 ||
        name->get().find_first_of(" /\t") != std::string::npos) {
      r.fail("can_interface", "not an interface name",
             "1 .. 15 characters without spaces or '/' (e.g. \"can0\", \"vcan0\")");
    }
    s.can_interface = name->get();
  }
  s.collect_window_s = window(r, "collect_window_s", s.collect_window_s, true, period_s,
                              "seconds after the cycle start, 0 < value < cycle.period_s (" + p + ")");
  s.overrun_tolerance_s = window(r, "overrun_tolerance_s", s.overrun_tolerance_s, false, period_s,
                                 "seconds, 0 <= value < cycle.period_s (" + p + ")");
  s.lockstep_wait_s = r.number_or("lockstep_wait_s", s.lockstep_wait_s, 0.001, 60.0, "seconds of wall time, 0.001 .. 60");
  s.realtime_priority = static_cast<int>(r.integer_or("realtime_priority", s.realtime_priority, 1, 99));
  r.finish();
  out = s;
}

SettingsResult parse_app_settings(const std::string& toml_text, const std::string& source_name, double period_s,
                                  AppSettings& out) {
  try {
    const toml::table root = config::TomlReader::parse_text(toml_text, source_name);
    config::TomlReader r(root, source_name);
    read_app_settings(r, period_s, out);
  } catch (const config::ConfigError& e) {
    return {false, e.what()};
  }
  return {};
}

SettingsResult load_app_settings(const std::string& path, double period_s, AppSettings& out) {
  try {
    const toml::table root = config::parse_autopilot_file(path);  // [app] may come from a base
    config::TomlReader r(root, path);
    read_app_settings(r, period_s, out);
  } catch (const config::ConfigError& e) {
    return {false, e.what()};
  }
  return {};
}

FlightTiming flight_timing(double period_s, const AppSettings& settings, bool lockstep) noexcept {
  FlightTiming t;
  t.period = hal::from_seconds(period_s);
  t.collect_window = hal::from_seconds(settings.collect_window_s);
  t.overrun_tolerance = hal::from_seconds(settings.overrun_tolerance_s);
  t.lockstep = lockstep;
  t.lockstep_wait = hal::from_seconds(settings.lockstep_wait_s);
  return t;
}

}  // namespace divepilot::app
