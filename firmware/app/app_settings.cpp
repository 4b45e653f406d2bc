#include "app/app_settings.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

#include <toml++/toml.h>

namespace divepilot::app {
namespace {

std::string where(const std::string& source, const toml::node& n) {
  return source + ":" + std::to_string(n.source().begin.line);
}

std::string shown(const toml::node& n) {
  std::ostringstream os;
  if (const auto* s = n.as_string()) {
    os << '"' << s->get() << '"';
  } else if (const auto* d = n.as_floating_point()) {
    os << d->get();  // 6 significant digits: 0.03, not 0.029999999999999999
  } else if (n.is_table()) {
    os << "a table";
  } else if (n.is_array()) {
    os << "an array";
  } else {
    n.visit([&os](const auto& v) { os << v; });
  }
  return os.str();
}

class Reader {
 public:
  Reader(const toml::table& app, std::string source) : app_{app}, source_{std::move(source)} {}

  [[nodiscard]] const std::string& error() const { return error_; }

  void fail(const toml::node& n, std::string_view key, std::string_view allowed) {
    if (!error_.empty()) return;
    error_ = where(source_, n) + ": app." + std::string(key) + " = " + shown(n) + ": allowed " + std::string(allowed);
  }

  void number(std::string_view key, double& value, double lo, bool lo_open, double hi, bool hi_open,
              const std::string& allowed) {
    const toml::node* n = app_.get(key);
    if (n == nullptr) return;
    const std::optional<double> v = n->value<double>();  // integers convert too
    const bool in_range = v && std::isfinite(*v) && (lo_open ? *v > lo : *v >= lo) && (hi_open ? *v < hi : *v <= hi);
    if (!in_range || n->is_boolean()) {
      fail(*n, key, allowed);
      return;
    }
    value = *v;
  }

  void integer(std::string_view key, int& value, int lo, int hi) {
    const toml::node* n = app_.get(key);
    if (n == nullptr) return;
    const auto* i = n->as_integer();
    if (i == nullptr || i->get() < lo || i->get() > hi) {
      fail(*n, key, "an integer " + std::to_string(lo) + " .. " + std::to_string(hi));
      return;
    }
    value = static_cast<int>(i->get());
  }

  void interface_name(std::string_view key, std::string& value) {
    const toml::node* n = app_.get(key);
    if (n == nullptr) return;
    const auto* s = n->as_string();
    // IFNAMSIZ is 16 including the terminator.
    if (s == nullptr || s->get().empty() || s->get().size() > 15 || s->get().find_first_of(" /\t") != std::string::npos) {
      fail(*n, key, "an interface name of 1 .. 15 characters without spaces or '/' (e.g. \"can0\", \"vcan0\")");
      return;
    }
    value = s->get();
  }

 private:
  const toml::table& app_;
  std::string source_;
  std::string error_;
};

constexpr std::string_view kKeys[] = {"can_interface", "collect_window_s", "overrun_tolerance_s", "lockstep_wait_s",
                                      "realtime_priority"};

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// The defaults are for a 50 Hz cycle: a faster cycle must set the windows that no longer fit.
SettingsResult check_against_period(const std::string& source_name, double period_s, const AppSettings& s) {
  const auto too_long = [&](const char* key, double value) {
    return SettingsResult{false, source_name + ": app." + key + " = " + fmt(value) +
                                     " is not shorter than cycle.period_s = " + fmt(period_s) +
                                     ": set app." + key + " below the period"};
  };
  if (!(s.collect_window_s < period_s)) return too_long("collect_window_s", s.collect_window_s);
  if (!(s.overrun_tolerance_s < period_s)) return too_long("overrun_tolerance_s", s.overrun_tolerance_s);
  return {};
}

}  // namespace

SettingsResult parse_app_settings(const std::string& toml_text, const std::string& source_name, double period_s,
                                  AppSettings& out) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    return {false, source_name + ":" + std::to_string(e.source().begin.line) + ": TOML syntax error: " +
                       std::string(e.description())};
  }
  const toml::node* app_node = root.get("app");
  if (app_node == nullptr) return check_against_period(source_name, period_s, out);  // all defaults
  const toml::table* app = app_node->as_table();
  if (app == nullptr) return {false, where(source_name, *app_node) + ": app = " + shown(*app_node) + ": allowed a table [app]"};

  for (const auto& [key, node] : *app) {
    bool known = false;
    for (std::string_view k : kKeys) known = known || key.str() == k;
    if (!known) {
      std::string list;
      for (std::string_view k : kKeys) list += (list.empty() ? "" : ", ") + std::string(k);
      return {false, where(source_name, node) + ": app." + std::string(key.str()) + " = " + shown(node) +
                         ": unknown key (allowed keys: " + list + ")"};
    }
  }

  AppSettings s = out;
  Reader r{*app, source_name};
  r.interface_name("can_interface", s.can_interface);
  const std::string p = fmt(period_s);
  r.number("collect_window_s", s.collect_window_s, 0.0, true, period_s, true,
           "seconds after the cycle start, 0 < value < cycle.period_s (" + p + ")");
  r.number("overrun_tolerance_s", s.overrun_tolerance_s, 0.0, false, period_s, true,
           "seconds, 0 <= value < cycle.period_s (" + p + ")");
  r.number("lockstep_wait_s", s.lockstep_wait_s, 0.001, false, 60.0, false, "seconds of wall time, 0.001 .. 60");
  r.integer("realtime_priority", s.realtime_priority, 1, 99);
  if (!r.error().empty()) return {false, r.error()};
  if (auto c = check_against_period(source_name, period_s, s); !c.ok) return c;
  out = s;
  return {};
}

SettingsResult load_app_settings(const std::string& path, double period_s, AppSettings& out) {
  std::ifstream in(path);
  if (!in) return {false, path + ": cannot open the configuration file"};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_app_settings(text.str(), path, period_s, out);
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
