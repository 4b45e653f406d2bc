#include "app/config/autopilot_config.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

#include <toml++/toml.h>

#include "model/arx_model.hpp"
#include "safety/failsafe_policy.hpp"
#include "cycle/fault_id.hpp"

namespace divepilot::app::config {

namespace {

struct Reader {
  const toml::table& root;
  std::string source;
  std::string error;
  std::set<std::string, std::less<>> known{};  // every key this loader reads
  // Every key read, with the file's value or the default: what `divepilot --check --json` prints
  // (the tools take limits and laws from it instead of re-reading the TOML with copied defaults).
  toml::table resolved{};

  // Records `v` at a dotted path ("a.b.c", "mission.leg[2].depth_m").
  template <class V>
  void put(std::string_view key, V v) {
    toml::table* t = &resolved;
    for (;;) {
      const std::size_t dot = key.find('.');
      std::string_view seg = key.substr(0, dot);
      const std::size_t bracket = seg.find('[');
      if (dot == std::string_view::npos) {
        if (bracket == std::string_view::npos) t->insert_or_assign(seg, std::move(v));
        return;
      }
      if (bracket == std::string_view::npos) {
        t = t->emplace<toml::table>(seg).first->second.as_table();
      } else {
        const std::size_t index = static_cast<std::size_t>(std::stoul(std::string(seg.substr(bracket + 1))));
        toml::array* a = t->emplace<toml::array>(seg.substr(0, bracket)).first->second.as_array();
        while (a->size() <= index) a->push_back(toml::table{});
        t = a->get(index)->as_table();
      }
      key.remove_prefix(dot + 1);
    }
  }

  // Looks a key up and records it as known (so that unknown_keys() can name the rest).
  [[nodiscard]] toml::node_view<const toml::node> at(std::string_view key) {
    known.emplace(key);
    return root.at_path(key);
  }

  // One of `names` (a string key); absent keeps `value`.
  template <class Enum, std::size_t N>
  void choice(std::string_view key, Enum& value, const std::array<std::pair<const char*, Enum>, N>& names) {
    const auto node = at(key);
    const auto record = [&] {
      for (const auto& [name, e] : names) {
        if (e == value) put(key, std::string(name));
      }
    };
    if (!node) return record();
    std::string accepted;
    for (const auto& [name, e] : names) accepted += (accepted.empty() ? "\"" : ", \"") + std::string(name) + "\"";
    const auto v = node.value<std::string>();
    for (const auto& [name, e] : names) {
      if (v && *v == name) {
        value = e;
        return record();
      }
    }
    fail(key, "value " + (v ? ("\"" + *v + "\"") : std::string("non-string")), accepted);
  }

  // The name of a law of the table (autopilot/law_table.hpp); absent keeps `value`.
  void law(std::string_view key, autopilot::Law& value) {
    const auto node = at(key);
    if (!node) return put(key, std::string(autopilot::to_string(value)));
    std::string accepted;
    for (const auto& e : autopilot::kLaws) accepted += (accepted.empty() ? "\"" : ", \"") + std::string(e.name) + "\"";
    const auto v = node.value<std::string>();
    if (const autopilot::LawEntry* e = v ? autopilot::find_law(*v) : nullptr; e != nullptr) {
      value = e->id;
      return put(key, std::string(e->name));
    }
    fail(key, "value " + (v ? ("\"" + *v + "\"") : std::string("non-string")), accepted);
  }

  // The first key in the file that this loader does not read (outside `ignored` tables).
  void unknown_keys(const toml::table& t, const std::string& prefix, std::string_view ignored) {
    for (const auto& [k, node] : t) {
      const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (prefix.empty() && k.str() == ignored) continue;
      if (const toml::table* sub = node.as_table()) {
        unknown_keys(*sub, path, ignored);
      } else if (known.find(path) == known.end()) {
        fail(path, "unknown key", "the keys listed in firmware/app/config/example_autopilot.toml");
      }
      if (failed()) return;
    }
  }

  [[nodiscard]] bool failed() const { return !error.empty(); }

  // "file:line: key: what (accepted: ...)"; the line is the key's own when it is in the file.
  void fail(std::string_view key, const std::string& what, std::string_view accepted) {
    if (failed()) return;
    std::string where = source;
    if (const auto node = root.at_path(key); node && node.node()->source().begin.line > 0) {
      where += ":" + std::to_string(node.node()->source().begin.line);
    }
    error = where + ": " + std::string(key) + ": " + what + " (accepted: " + std::string(accepted) + ")";
  }

  // A number (integer or float) at a dotted path; absent keeps `value`.
  void number(std::string_view key, double& value, double lo, double hi, std::string_view accepted) {
    const toml::node_view<const toml::node> node = at(key);
    if (!node) return put(key, value);
    const std::optional<double> v = node.value<double>();
    if (!v) {
      fail(key, "not a number", accepted);
      return;
    }
    if (!std::isfinite(*v) || *v < lo || *v > hi) {
      std::ostringstream os;
      os << "value " << *v << " out of range";
      fail(key, os.str(), accepted);
      return;
    }
    value = *v;
    put(key, value);
  }

  // An array of exactly N numbers, each in [lo, hi].
  template <int N, class Vec>
  void numbers(std::string_view key, Vec& value, double lo, double hi, std::string_view accepted) {
    const toml::node_view<const toml::node> node = at(key);
    const auto record = [&] {
      toml::array a;
      for (int i = 0; i < N; ++i) a.push_back(static_cast<double>(value(i)));
      put(key, std::move(a));
    };
    if (!node) return record();
    const toml::array* arr = node.as_array();
    if (arr == nullptr || arr->size() != static_cast<std::size_t>(N)) {
      fail(key, "not an array of " + std::to_string(N) + " numbers", accepted);
      return;
    }
    Vec v = value;
    for (int i = 0; i < N; ++i) {
      const auto x = arr->get(static_cast<std::size_t>(i))->value<double>();
      if (!x || !std::isfinite(*x) || *x < lo || *x > hi) {
        fail(key, "entry " + std::to_string(i) + " not a number in range", accepted);
        return;
      }
      v(i) = *x;
    }
    value = v;
    record();
  }

  void boolean(std::string_view key, bool& value) {
    const auto node = at(key);
    if (!node) return put(key, value);
    if (const auto v = node.value<bool>(); v && node.is_boolean()) {
      value = *v;
      put(key, value);
    } else {
      fail(key, "not a boolean", "true or false");
    }
  }

  // An angle given in degrees (the key ends in _deg), stored in radians.
  void degrees(std::string_view key, double& value_rad, double lo_deg, double hi_deg, std::string_view accepted) {
    constexpr double kDegPerRad = 57.29577951308232;
    double deg = value_rad * kDegPerRad;
    const double before = deg;
    number(key, deg, lo_deg, hi_deg, accepted);
    if (deg != before) value_rad = deg / kDegPerRad;
  }

  void integer(std::string_view key, int& value, int lo, int hi, std::string_view accepted) {
    const toml::node_view<const toml::node> node = at(key);
    if (!node) return put(key, static_cast<std::int64_t>(value));
    const std::optional<std::int64_t> v = node.value<std::int64_t>();
    if (!v || *v < lo || *v > hi) {
      fail(key, v ? "value " + std::to_string(*v) + " out of range" : std::string("not an integer"), accepted);
      return;
    }
    value = static_cast<int>(*v);
    put(key, static_cast<std::int64_t>(value));
  }

  // Poles: an array of N entries, each a number or a [re, im] pair.
  template <int N = 3>
  void poles(std::string_view key, core::Poles<N>& value) {
    const toml::node_view<const toml::node> node = at(key);
    const auto record = [&] {
      toml::array a;
      for (const auto& pole : value) {
        if (pole.imag() == 0.0) {
          a.push_back(pole.real());
        } else {
          a.push_back(toml::array{pole.real(), pole.imag()});
        }
      }
      put(key, std::move(a));
    };
    if (!node) return record();
    const std::string accepted = "array of " + std::to_string(N) + " poles in 1/s, each a number or [re, im]";
    const toml::array* arr = node.as_array();
    if (arr == nullptr || arr->size() != static_cast<std::size_t>(N)) {
      fail(key, "not an array of " + std::to_string(N), accepted);
      return;
    }
    core::Poles<N> p{};
    for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
      const toml::node& e = *arr->get(i);
      if (const auto x = e.value<double>()) {
        p[i] = *x;
      } else if (const toml::array* pair = e.as_array(); pair != nullptr && pair->size() == 2 &&
                                                        pair->get(0)->value<double>() &&
                                                        pair->get(1)->value<double>()) {
        p[i] = {*pair->get(0)->value<double>(), *pair->get(1)->value<double>()};
      } else {
        fail(key, "entry " + std::to_string(i) + " is neither a number nor [re, im]", accepted);
        return;
      }
      if (!std::isfinite(p[i].real()) || !std::isfinite(p[i].imag())) {
        fail(key, "entry " + std::to_string(i) + " is not finite", accepted);
        return;
      }
    }
    value = p;
    record();
  }
};

// [envelope] beyond depth, and [safety] (the health monitor's thresholds, HealthConfig).
void read_envelope_and_safety(Reader& r, AutopilotConfig& c) {
  r.degrees("envelope.max_pitch_deg", c.envelope.max_pitch_rad, 1.0, 89.0, "1 .. 89 deg");
  r.number("envelope.min_altitude_m", c.envelope.min_altitude_m, 0.0, 1000.0, "0 .. 1000 m (0: not checked)");
  r.number("envelope.min_altitude_margin_m", c.envelope.min_altitude_margin_m, 0.0, 100.0, "0 .. 100 m");
  safety::HealthConfig& h = c.health;
  // timeouts.sensor_stale_s is the key's former name; both at once would be two answers.
  if (r.root.at_path("timeouts.sensor_stale_s") && r.root.at_path("safety.sensor_stale_s")) {
    r.fail("timeouts.sensor_stale_s", "given together with safety.sensor_stale_s",
           "one of them (timeouts.sensor_stale_s is the former name of safety.sensor_stale_s)");
    return;
  }
  r.number("timeouts.sensor_stale_s", h.sensor_stale_s, 0.0, 10.0, "0 .. 10 s");
  r.number("safety.sensor_stale_s", h.sensor_stale_s, 0.0, 10.0, "0 .. 10 s");
  // The echo sounders follow sensor_stale_s unless given their own limit (slower sounders).
  h.echo_stale_s = h.sensor_stale_s;
  r.number("safety.echo_stale_s", h.echo_stale_s, 0.0, 10.0, "0 .. 10 s");
  r.number("safety.depth.min_m", h.depth_min_m, -100.0, 0.0, "-100 .. 0 m (above the surface)");
  r.number("safety.depth.max_m", h.depth_max_m, 1.0, 11000.0, "1 .. 11000 m (the sensor's rating)");
  r.number("safety.depth.max_rate_m_s", h.depth_max_rate_m_s, 0.0, 100.0, "0 .. 100 m/s (0: not checked)");
  r.number("safety.depth.jump_allowance_m", h.depth_jump_allowance_m, 0.0, 100.0, "0 .. 100 m");
  r.number("safety.depth.stuck_s", h.depth_stuck_s, 0.0, 3600.0, "0 .. 3600 s (0: not checked)");
  r.number("safety.attitude.max_rate_rad_s", h.pitch_max_rate_rad_s, 0.0, 100.0, "0 .. 100 rad/s (0: not checked)");
  r.number("safety.attitude.jump_allowance_rad", h.pitch_jump_allowance_rad, 0.0, 3.2, "0 .. 3.2 rad");
  r.number("safety.attitude.stuck_s", h.attitude_stuck_s, 0.0, 3600.0, "0 .. 3600 s (0: not checked)");
  r.number("safety.servo.error_rad", h.servo_error_rad, 0.0, 1.6, "0 .. 1.6 rad");
  r.number("safety.servo.jam_motion_rad", h.servo_jam_motion_rad, 0.0, 1.6, "0 .. 1.6 rad per cycle");
  r.number("safety.servo.jam_s", h.servo_jam_s, 0.0, 600.0, "0 .. 600 s");
  r.number("safety.servo.slow_s", h.servo_slow_s, 0.0, 600.0, "0 .. 600 s");
  r.number("safety.thruster.lost_fraction", h.thruster_lost_fraction, 0.0, 1.0, "0 .. 1");
  r.number("safety.thruster.min_expected_rpm", h.thruster_min_expected_rpm, 0.0, 1e5, "0 .. 1e5 rpm");
  r.number("safety.thruster.lost_s", h.thruster_lost_s, 0.0, 600.0, "0 .. 600 s");
  r.number("safety.mission_silent_s", h.mission_silent_s, 0.0, 3600.0, "0 .. 3600 s");
  r.number("safety.heartbeat_timeout_s", h.heartbeat_timeout_s, 0.0, 600.0, "0 .. 600 s");
  int window = h.overrun_window_cycles;
  int in_window = h.overruns_in_window;
  r.integer("safety.overruns.window_cycles", window, 1, 65535, "1 .. 65535 cycles");
  r.integer("safety.overruns.in_window", in_window, 1, 65535, "1 .. 65535, <= safety.overruns.window_cycles");
  if (!r.failed() && in_window > window) {
    r.fail("safety.overruns.in_window", "more than safety.overruns.window_cycles", "<= safety.overruns.window_cycles");
  }
  h.overrun_window_cycles = static_cast<std::uint16_t>(window);
  h.overruns_in_window = static_cast<std::uint16_t>(in_window);
  r.number("safety.max_depth_horizon_s", h.max_depth_horizon_s, 0.0, 600.0, "0 .. 600 s (0: the depth now only)");
  r.number("safety.depth_rate_time_constant_s", h.depth_rate_time_constant_s, 0.0, 60.0, "0 .. 60 s");
  // The default hysteresis is counted in cycles of the configured period (health_monitor.hpp).
  h.period_s = c.cycle_period_s;
  h.latch = safety::default_latches(h.period_s, h.servo_jam_s, h.servo_slow_s, h.thruster_lost_s);
  // Hysteresis per fault: safety.latch.<fault name> = [raise_cycles, clear_cycles].
  for (std::size_t i = 0; i < safety::kFaultCount; ++i) {
    const std::string key = std::string("safety.latch.") + safety::kFaultInfo[i].name;
    Eigen::Vector2d v(h.latch[i].raise_cycles, h.latch[i].clear_cycles);
    r.numbers<2>(key, v, 1.0, 65535.0, "[raise_cycles, clear_cycles], each 1 .. 65535");
    if (!r.failed() && (v(0) != std::floor(v(0)) || v(1) != std::floor(v(1)))) {
      r.fail(key, "not whole cycles", "[raise_cycles, clear_cycles], integers 1 .. 65535");
    }
    h.latch[i] = {static_cast<std::uint16_t>(v(0)), static_cast<std::uint16_t>(v(1))};
  }
}

// [failsafe]: one reaction per rule (safety/failsafe_policy.hpp), from that rule's accepted set.
void read_failsafe(Reader& r, AutopilotConfig& c) {
  using safety::Reaction;
  static constexpr std::array<Reaction, 6> kAll{Reaction::log,     Reaction::degrade, Reaction::climb,
                                                Reaction::surface, Reaction::abort,   Reaction::continue_then_surface};
  for (std::size_t i = 0; i < safety::kFailsafeRuleCount; ++i) {
    const safety::FailsafeRuleInfo& rule = safety::kFailsafeRules[i];
    const std::string key = std::string("failsafe.") + rule.key;
    const auto node = r.at(key);
    if (!node) continue;
    std::string accepted;
    for (Reaction x : kAll) {
      if ((rule.accepted & safety::reaction_bit(x)) == 0U) continue;
      accepted += (accepted.empty() ? "\"" : ", \"") + std::string(safety::to_string(x)) + "\"";
    }
    const auto v = node.value<std::string>();
    bool found = false;
    for (Reaction x : kAll) {
      if (v && *v == safety::to_string(x) && (rule.accepted & safety::reaction_bit(x)) != 0U) {
        c.failsafe.reaction[i] = x;
        found = true;
      }
    }
    if (!found) r.fail(key, "value " + (v ? ("\"" + *v + "\"") : std::string("non-string")), accepted);
  }
  r.number("failsafe.mission_silent_continue_s", c.failsafe.mission_silent_continue_s, 0.0, 86400.0,
           "0 .. 86400 s");
}

// [pid_cascade]: the baseline's gains (control/pid_cascade/pid_cascade.hpp); all >= 0, the signs
// come from the design model.
void read_pid_cascade(Reader& r, AutopilotConfig& c) {
  control::PidCascadeGains& g = c.pid_cascade;
  r.number("pid_cascade.depth_kp_rad_per_m", g.depth.kp, 0.0, 100.0, "0 .. 100 rad/m");
  r.number("pid_cascade.depth_ki_rad_per_m_s", g.depth.ki, 0.0, 100.0, "0 .. 100 rad/(m s)");
  r.number("pid_cascade.depth_kd_rad_s_per_m", g.depth.kd, 0.0, 100.0, "0 .. 100 rad s/m");
  r.number("pid_cascade.pitch_kp", g.pitch.kp, 0.0, 100.0, "0 .. 100 rad/rad");
  r.number("pid_cascade.pitch_ki_per_s", g.pitch.ki, 0.0, 100.0, "0 .. 100 1/s");
  r.number("pid_cascade.pitch_kd_s", g.pitch.kd, 0.0, 100.0, "0 .. 100 s");
}

void read_abort_and_surface(Reader& r, AutopilotConfig& c) {
  constexpr double kDegPerRad = 57.29577951308232;
  r.degrees("abort.rise_pitch_deg", c.abort.rise_pitch_rad, 1.0, 45.0, "1 .. 45 deg nose up, <= envelope.max_pitch_deg");
  if (!r.failed() && c.abort.rise_pitch_rad > c.envelope.max_pitch_rad + 1e-12) {
    r.fail("abort.rise_pitch_deg", "above envelope.max_pitch_deg", "<= envelope.max_pitch_deg");
  }
  const double rpm_max = c.thruster.rpm_max;
  const std::string rpm_range = "0 .. actuators.thruster.rpm_max (" + std::to_string(rpm_max) + ") rpm";
  if (r.at("abort.rpm")) {
    double rpm = 0.0;
    r.number("abort.rpm", rpm, 0.0, std::fmax(0.0, rpm_max), rpm_range);
    c.abort.rpm = rpm;
  }
  r.number("abort.jammed_rpm", c.abort.jammed_rpm, 0.0, std::fmax(0.0, rpm_max), rpm_range);
  const double limit_deg = c.smc.plane_limit_rad * kDegPerRad;
  r.degrees("abort.fallback_plane_deg", c.abort.fallback_plane_rad, 0.1, 90.0,
            "0.1 .. smc.plane_limit_rad in deg, a magnitude (applied nose up)");
  if (!r.failed() && c.abort.fallback_plane_rad > c.smc.plane_limit_rad + 1e-12) {
    r.fail("abort.fallback_plane_deg", "beyond smc.plane_limit_rad (" + std::to_string(limit_deg) + " deg)",
           "0.1 .. smc.plane_limit_rad in deg");
  }
  r.choice("abort.plane_without_gyro", c.failsafe.fixed_plane_without_gyro,
           std::array<std::pair<const char*, bool>, 2>{{{"observer", false}, {"fixed", true}}});
  r.number("surface.depth_m", c.surface.depth_m, 0.01, 100.0, "0.01 .. 100 m");
  r.number("surface.hold_s", c.surface.hold_s, 0.0, 3600.0, "0 .. 3600 s");
  r.boolean("surface.then_idle", c.surface.then_idle);
}

// [[mission.leg]]: exactly one of depth_m / altitude_m / pitch_deg; rpm (absent: start.cruise_rpm);
// either duration_s, or until settled: tolerance_m (tolerance_deg for pitch), hold_s, timeout_s.
// observer.model and the 4-state heave-pitch model it needs ([vehicle.heave_pitch_model]: the
// Jacobian `divepilot-design --vehicle` prints, x = [w, q, theta, z], with its speed range).
void read_four_state_observer(Reader& r, AutopilotConfig& c) {
  r.choice("observer.model", c.observer_model,
           std::array<std::pair<const char*, autopilot::ObserverModel>, 2>{
               {{"3state", autopilot::ObserverModel::three_state}, {"4state", autopilot::ObserverModel::four_state}}});
  r.poles<4>("observer.poles_4state_per_s", c.observer_poles_4);
  model::HeavePitchModel& m = c.heave_pitch_model;
  constexpr double kBig = 1e6;
  constexpr std::string_view kRows = "array of 4 rows of 4 finite numbers, x = [w, q, theta, z]";
  if (const auto node = r.at("vehicle.heave_pitch_model.a"); node) {
    const toml::array* rows = node.as_array();
    bool ok = rows != nullptr && rows->size() == 4;
    for (std::size_t i = 0; ok && i < 4; ++i) {
      const toml::array* row = rows->get(i)->as_array();
      ok = row != nullptr && row->size() == 4;
      for (std::size_t j = 0; ok && j < 4; ++j) {
        const auto x = row->get(j)->value<double>();
        ok = x && std::isfinite(*x) && std::abs(*x) <= kBig;
        if (ok) m.a(static_cast<int>(i), static_cast<int>(j)) = *x;
      }
    }
    if (!ok) r.fail("vehicle.heave_pitch_model.a", "not 4 rows of 4 numbers within 1e6", kRows);
  }
  {
    toml::array rows;
    for (int i = 0; i < 4; ++i) rows.push_back(toml::array{m.a(i, 0), m.a(i, 1), m.a(i, 2), m.a(i, 3)});
    r.put("vehicle.heave_pitch_model.a", std::move(rows));
  }
  r.numbers<4>("vehicle.heave_pitch_model.b", m.b, -kBig, kBig, "array of 4 finite numbers, per rad");
  r.number("vehicle.heave_pitch_model.speed_m_s", m.speed_m_s, 0.0, 100.0, "0 .. 100 m/s");
  r.number("vehicle.heave_pitch_model.min_speed_m_s", m.min_speed_m_s, 0.0, 100.0, "0 .. 100 m/s");
  r.number("vehicle.heave_pitch_model.max_speed_m_s", m.max_speed_m_s, 0.0, 100.0,
           "0 .. 100 m/s, >= min_speed_m_s");
  if (r.failed() || c.observer_model != autopilot::ObserverModel::four_state) return;
  if (m.b.isZero(0.0)) {
    r.fail("observer.model", "value \"4state\" without [vehicle.heave_pitch_model] b",
           "\"4state\" with [vehicle.heave_pitch_model] a, b and its speed range");
  } else if (!(m.min_speed_m_s <= m.speed_m_s && m.speed_m_s <= m.max_speed_m_s)) {
    r.fail("vehicle.heave_pitch_model.speed_m_s", "outside [min_speed_m_s, max_speed_m_s]",
           "min_speed_m_s <= speed_m_s <= max_speed_m_s");
  }
}

void read_mission(Reader& r, AutopilotConfig& c) {
  const auto node = r.at("mission.leg");
  if (!node) return;
  const toml::array* arr = node.as_array();
  if (arr == nullptr || !arr->is_array_of_tables() || arr->empty()) {
    r.fail("mission.leg", "not an array of tables", "[[mission.leg]] tables");
    return;
  }
  if (arr->size() > guidance::kMaxMissionLegs) {
    r.fail("mission.leg", std::to_string(arr->size()) + " legs", "at most " + std::to_string(guidance::kMaxMissionLegs));
    return;
  }
  static constexpr std::array<std::string_view, 9> kKeys{"depth_m", "altitude_m",    "pitch_deg", "rpm",      "duration_s",
                                                         "tolerance_m", "tolerance_deg", "hold_s",    "timeout_s"};
  constexpr std::string_view kKeyList =
      "depth_m | altitude_m | pitch_deg, rpm, duration_s | (tolerance_m | tolerance_deg, hold_s, timeout_s)";
  guidance::Mission m;
  for (std::size_t i = 0; i < arr->size() && !r.failed(); ++i) {
    const toml::table& t = *arr->get(i)->as_table();
    const std::string path = "mission.leg[" + std::to_string(i) + "]";
    for (const auto& [k, v] : t) {
      bool ok = false;
      for (std::string_view known : kKeys) ok = ok || k.str() == known;
      if (!ok) {
        r.fail(path + "." + std::string(k.str()), "unknown key", kKeyList);
        return;
      }
    }
    guidance::MissionLeg l;
    const int kinds = static_cast<int>(t.contains("depth_m")) + static_cast<int>(t.contains("altitude_m")) +
                      static_cast<int>(t.contains("pitch_deg"));
    if (kinds != 1) {
      r.fail(path, "needs exactly one of depth_m, altitude_m, pitch_deg", kKeyList);
      return;
    }
    if (t.contains("depth_m")) {
      l.kind = guidance::LegKind::depth;
      r.number(path + ".depth_m", l.target, 0.0, 11000.0, "0 .. 11000 m");
    } else if (t.contains("altitude_m")) {
      l.kind = guidance::LegKind::altitude;
      r.number(path + ".altitude_m", l.target, 0.0, 1000.0, "0 .. 1000 m");
    } else {
      l.kind = guidance::LegKind::pitch;
      r.degrees(path + ".pitch_deg", l.target, -89.0, 89.0, "-89 .. 89 deg (nose up positive)");
    }
    if (t.contains("rpm")) {
      l.cruise = false;
      r.number(path + ".rpm", l.rpm, 0.0, std::fmax(0.0, c.thruster.rpm_max), "0 .. actuators.thruster.rpm_max rpm");
    }
    const bool settled = t.contains("tolerance_m") || t.contains("tolerance_deg") || t.contains("hold_s") ||
                         t.contains("timeout_s");
    if (t.contains("duration_s") == settled) {
      r.fail(path, "needs either duration_s or an until-settled end (tolerance, hold_s, timeout_s)", kKeyList);
      return;
    }
    if (!settled) {
      l.end = guidance::LegEnd::duration;
      r.number(path + ".duration_s", l.duration_s, 0.0, 1e6, "0 .. 1e6 s");
    } else {
      l.end = guidance::LegEnd::until_settled;
      const bool pitch = l.kind == guidance::LegKind::pitch;
      const char* tol_key = pitch ? ".tolerance_deg" : ".tolerance_m";
      if (!t.contains(tol_key + 1) || !t.contains("timeout_s")) {
        // A leg that waits for ever for a vehicle that cannot settle is a mission that never ends.
        r.fail(path, std::string("until settled needs ") + (tol_key + 1) + " and timeout_s", kKeyList);
        return;
      }
      if (pitch) {
        r.degrees(path + tol_key, l.tolerance, 0.0, 90.0, "0 .. 90 deg");
      } else {
        r.number(path + tol_key, l.tolerance, 0.0, 1000.0, "0 .. 1000 m");
      }
      r.number(path + ".hold_s", l.hold_s, 0.0, 1e5, "0 .. 1e5 s");
      r.number(path + ".timeout_s", l.timeout_s, 0.0, 1e6, "0 .. 1e6 s, > hold_s");
      if (!r.failed() && !(l.timeout_s > l.hold_s)) {
        r.fail(path + ".timeout_s", "not above hold_s", "> hold_s");
      }
    }
    m.legs[i] = l;
    m.count = static_cast<std::uint8_t>(i + 1);
  }
  if (!r.failed()) c.mission = m;
}

}  // namespace

LoadResult parse_autopilot_config(const std::string& toml_text, const std::string& source_name,
                                  AutopilotConfig& out, std::string_view law_override) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source_name << ":" << e.source().begin.line << ": TOML syntax error: " << e.description();
    return {false, os.str(), {}};
  }
  AutopilotConfig c = out;
  Reader r{root, source_name, {}};
  constexpr double kBig = 1e6;
  r.number("cycle.period_s", c.cycle_period_s, 1e-4, 1.0, "0.0001 .. 1 s");
  r.number("vehicle.linear_model.a1_per_s", c.model.a1, -kBig, kBig, "finite, 1/s");
  r.number("vehicle.linear_model.a2_per_s2", c.model.a2, -kBig, kBig, "finite, 1/s^2");
  r.number("vehicle.linear_model.b_per_s2_rad", c.model.b, -kBig, kBig, "finite, non-zero, 1/(s^2 rad)");
  if (!r.failed() && c.model.b == 0.0) {
    r.fail("vehicle.linear_model.b_per_s2_rad", "value 0: the plane has no effect",
           "finite, non-zero, 1/(s^2 rad)");
  }
  r.number("vehicle.linear_model.u0_length_per_s", c.model.u0, 1e-3, 1e3, "0.001 .. 1000 length unit/s");
  r.poles("smc.poles_per_s", c.smc_poles);
  r.number("smc.kn_rad", c.smc.kn, 0.0, 100.0, "0 .. 100 rad");
  r.number("smc.phi", c.smc.phi, 0.0, kBig, ">= 0 (0: pure sign)");
  r.number("smc.plane_limit_rad", c.smc.plane_limit_rad, 0.0, 1.6, "0 .. 1.6 rad");
  r.choice("smc.state_source", c.state_source,
           std::array<std::pair<const char*, StateSource>, 2>{{{"measured", StateSource::measured},
                                                               {"observed", StateSource::observed}}});
  r.law("autopilot.law", c.law);
  if (!law_override.empty()) {
    const autopilot::LawEntry* e = autopilot::find_law(law_override);
    if (e == nullptr) {
      std::string accepted;
      for (const auto& l : autopilot::kLaws) accepted += (accepted.empty() ? "" : ", ") + std::string(l.name);
      return {false, "--law: value \"" + std::string(law_override) + "\" (accepted: " + accepted + ")", {}};
    }
    c.law = e->id;
    r.put("autopilot.law", std::string(e->name));
  }
  r.law("failsafe.fallback_law", c.fallback_law);
  r.poles("observer.poles_per_s", c.observer_poles);
  if (const auto m = r.at("observer.measured"); m) {
    const toml::array* arr = m.as_array();
    control::MeasuredChannels ch = c.measured;
    ch.pitch_rate = ch.pitch = ch.depth = false;
    constexpr std::string_view accepted = "array of \"q\", \"theta\", \"z\"";
    if (arr == nullptr || arr->empty()) {
      r.fail("observer.measured", "not a non-empty array", accepted);
    } else {
      for (const toml::node& e : *arr) {
        const auto name = e.value<std::string>();
        if (name && *name == "q") {
          ch.pitch_rate = true;
        } else if (name && *name == "theta") {
          ch.pitch = true;
        } else if (name && *name == "z") {
          ch.depth = true;
        } else {
          r.fail("observer.measured", "entry " + (name ? ("\"" + *name + "\"") : std::string("non-string")),
                 accepted);
        }
      }
    }
    c.measured = ch;
  }
  {
    toml::array names;
    if (c.measured.pitch_rate) names.push_back("q");
    if (c.measured.pitch) names.push_back("theta");
    if (c.measured.depth) names.push_back("z");
    r.put("observer.measured", std::move(names));
  }
  read_four_state_observer(r, c);
  r.number("observer.weight_q", c.measured.weights(0), 0.0, kBig, ">= 0");
  r.number("observer.weight_theta", c.measured.weights(1), 0.0, kBig, ">= 0");
  r.number("observer.weight_z", c.measured.weights(2), 0.0, kBig, ">= 0");
  r.poles("adaptive_smc.poles_per_s", c.adaptive_poles);
  r.number("adaptive_smc.kn_rad", c.adaptive.kn, 0.0, 100.0, "0 .. 100 rad");
  r.number("adaptive_smc.phi", c.adaptive.phi, 0.0, kBig, ">= 0");
  r.number("adaptive_smc.mu", c.adaptive.mu, 0.0, kBig, ">= 0");
  r.numbers<3>("adaptive_smc.k_lower", c.adaptive.k_lower, -kBig, kBig, "array of 3 numbers [q, theta, z]");
  r.numbers<3>("adaptive_smc.k_upper", c.adaptive.k_upper, -kBig, kBig, "array of 3 numbers, >= k_lower");
  if (!r.failed() && (c.adaptive.k_upper.array() < c.adaptive.k_lower.array()).any()) {
    r.fail("adaptive_smc.k_upper", "below k_lower", "k_upper >= k_lower per entry");
  }
  c.adaptive.plane_limit_rad = c.smc.plane_limit_rad;
  auto& id = c.identification;
  r.integer("identification.decimation", id.decimation, 1, 10000, "1 .. 10000 cycles");
  r.number("identification.forgetting", id.rls.forgetting, 0.5, 1.0, "0.5 .. 1");
  r.number("identification.initial_covariance", id.rls.initial_covariance, 1e-12, 1e15, "1e-12 .. 1e15");
  r.number("identification.trace_ceiling", id.rls.trace_ceiling, 1e-12, 1e16, "1e-12 .. 1e16");
  r.number("identification.excitation_forgetting", id.rls.excitation_forgetting, 0.0, 0.999999, "0 .. 0.999999");
  r.number("identification.excitation_threshold", id.rls.excitation_threshold, 0.0, kBig, ">= 0");
  r.numbers<4>("identification.arx_lower", id.rls.lower, -kBig, kBig, "array of 4 numbers [a1, a2, b1, b2]");
  r.numbers<4>("identification.arx_upper", id.rls.upper, -kBig, kBig, "array of 4 numbers, >= arx_lower");
  r.integer("identification.min_samples", id.min_samples, 0, 100000000, "0 .. 1e8");
  double residual_rms = std::sqrt(id.residual_ms_max);
  r.number("identification.residual_rms_max_rad_per_s", residual_rms, 0.0, 10.0, "0 .. 10 rad/s");
  id.residual_ms_max = residual_rms * residual_rms;
  Eigen::Vector2d range_a1(id.continuous_lower.a1, id.continuous_upper.a1);
  Eigen::Vector2d range_a2(id.continuous_lower.a2, id.continuous_upper.a2);
  Eigen::Vector2d range_b(id.continuous_lower.b, id.continuous_upper.b);
  r.numbers<2>("identification.a1_range_per_s", range_a1, -kBig, kBig, "[lo, hi], 1/s");
  r.numbers<2>("identification.a2_range_per_s2", range_a2, -kBig, kBig, "[lo, hi], 1/s^2");
  r.numbers<2>("identification.b_range_per_s2_rad", range_b, -kBig, kBig, "[lo, hi], 1/(s^2 rad)");
  id.continuous_lower.a1 = range_a1(0);
  id.continuous_upper.a1 = range_a1(1);
  id.continuous_lower.a2 = range_a2(0);
  id.continuous_upper.a2 = range_a2(1);
  id.continuous_lower.b = range_b(0);
  id.continuous_upper.b = range_b(1);
  id.period_s = c.cycle_period_s;
  id.u0 = c.model.u0;
  id.poles = c.smc_poles;
  // RLS starts from the design model's ZOH equivalent at the identification period.
  if (!r.failed() && !model::continuous_to_arx(c.model, id.period_s * id.decimation, id.initial).ok()) {
    r.fail("vehicle.linear_model", "has no ARX equivalent at the identification period", "finite model");
  }
  r.number("actuators.stern_plane.limit_rad", c.stern_plane.limit_rad, 0.0, 1.6, "0 .. 1.6 rad");
  r.number("actuators.stern_plane.rate_limit_rad_per_s", c.stern_plane.rate_limit_rad_per_s, 0.0, 100.0,
           "0 .. 100 rad/s (0: no rate limit)");
  r.number("actuators.stern_plane.time_constant_s", c.stern_plane.time_constant_s, 0.0, 10.0, "0 .. 10 s");
  r.number("actuators.stern_plane.gain", c.stern_plane.gain, 0.0, 10.0, "0 .. 10");
  r.number("actuators.stern_plane.deadband_rad", c.stern_plane.deadband_rad, 0.0, 0.2, "0 .. 0.2 rad");
  r.number("actuators.thruster.time_constant_s", c.thruster.time_constant_s, 0.0, 60.0, "0 .. 60 s");
  r.number("actuators.thruster.gain", c.thruster.gain, 0.0, 10.0, "0 .. 10");
  r.number("actuators.thruster.rpm_min", c.thruster.rpm_min, -1e5, 1e5, "-1e5 .. 1e5 rpm");
  r.number("actuators.thruster.rpm_max", c.thruster.rpm_max, -1e5, 1e5, "-1e5 .. 1e5 rpm, > rpm_min");
  if (!r.failed() && !(c.thruster.rpm_max > c.thruster.rpm_min)) {
    r.fail("actuators.thruster.rpm_max", "not above rpm_min", "> actuators.thruster.rpm_min");
  }
  r.number("water.density_kg_m3", c.water.density_kg_m3, 900.0, 1100.0, "900 .. 1100 kg/m^3");
  r.number("water.surface_pressure_pa", c.water.surface_pressure_pa, 5e4, 1.5e5, "50000 .. 150000 Pa");
  r.number("water.gravity_m_s2", c.water.gravity_m_s2, 9.7, 9.9, "9.7 .. 9.9 m/s^2");
  r.number("envelope.max_depth_m", c.envelope.max_depth_m, 0.0, 11000.0, "0 .. 11000 m");
  r.number("envelope.min_depth_m", c.envelope.min_depth_m, 0.0, 11000.0, "0 .. 11000 m, < max_depth_m");
  r.number("envelope.setpoint_margin_m", c.envelope.setpoint_margin_m, 0.0, 11000.0,
           "0 .. 11000 m, max_depth_m - margin > min_depth_m");
  if (!r.failed() && !(c.envelope.min_depth_m < c.envelope.max_depth_m - c.envelope.setpoint_margin_m)) {
    r.fail("envelope.setpoint_margin_m", "leaves no depth between envelope.min_depth_m and max_depth_m - margin",
           "max_depth_m - setpoint_margin_m > min_depth_m");
  }
  if (!r.failed() && !(c.envelope.min_depth_m < c.envelope.max_depth_m)) {
    r.fail("envelope.min_depth_m", "not below envelope.max_depth_m", "< envelope.max_depth_m");
  }
  r.boolean("guidance.enabled", c.guidance.enabled);
  r.number("guidance.lambda_rad_s", c.guidance.lambda_rad_s, 1e-3, 10.0, "0.001 .. 10 rad/s");
  r.number("guidance.max_depth_rate_m_s", c.guidance.max_depth_rate_m_s, 0.0, 10.0, "0 .. 10 m/s (0: no rate limit)");
  r.degrees("guidance.max_pitch_deg", c.guidance.max_pitch_rad, 1.0, 89.0, "1 .. 89 deg, <= envelope.max_pitch_deg");
  read_pid_cascade(r, c);
  r.number("timeouts.setpoint_stale_s", c.timeouts.setpoint_stale_s, 0.0, 3600.0, "0 .. 3600 s");
  read_envelope_and_safety(r, c);
  if (!r.failed() && root.at_path("guidance.max_pitch_deg") && c.guidance.max_pitch_rad > c.envelope.max_pitch_rad + 1e-12) {
    r.fail("guidance.max_pitch_deg", "above envelope.max_pitch_deg", "<= envelope.max_pitch_deg");
  }
  read_failsafe(r, c);
  // "mission" is not a mode: it is ARMED's start_mission done at boot.
  enum class Start : std::uint8_t { idle, armed, depth, pitch, mission };
  Start start = c.start.fly_mission ? Start::mission
                : c.start.mode == autopilot::Mode::armed ? Start::armed
                : c.start.mode == autopilot::Mode::depth ? Start::depth
                : c.start.mode == autopilot::Mode::pitch ? Start::pitch
                                                         : Start::idle;
  r.choice("start.mode", start,
           std::array<std::pair<const char*, Start>, 5>{{{"idle", Start::idle},
                                                         {"armed", Start::armed},
                                                         {"depth", Start::depth},
                                                         {"pitch", Start::pitch},
                                                         {"mission", Start::mission}}});
  c.start.fly_mission = start == Start::mission;
  c.start.mode = start == Start::armed   ? autopilot::Mode::armed
                 : start == Start::depth ? autopilot::Mode::depth
                 : start == Start::pitch ? autopilot::Mode::pitch
                 : start == Start::mission ? autopilot::Mode::armed
                                           : autopilot::Mode::idle;
  r.number("start.depth_setpoint_m", c.start.depth_setpoint_m, 0.0, 11000.0, "0 .. 11000 m");
  r.number("start.cruise_rpm", c.start.cruise_rpm, -1e5, 1e5, "-1e5 .. 1e5 rpm");
  read_abort_and_surface(r, c);
  read_mission(r, c);
  if (!r.failed() && c.start.fly_mission && c.mission.empty()) {
    r.fail("start.mode", "value \"mission\" without [[mission.leg]]", "\"mission\" only with at least one [[mission.leg]]");
  }
  if (!r.failed()) r.unknown_keys(root, "", "app");
  if (r.failed()) return {false, r.error, {}};
  out = c;
  std::ostringstream json;
  json << toml::json_formatter{r.resolved} << "\n";
  return {true, {}, json.str()};
}

LoadResult load_autopilot_config(const std::string& path, AutopilotConfig& out, std::string_view law_override) {
  std::ifstream in(path);
  if (!in) return {false, path + ": cannot open file", {}};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_autopilot_config(text.str(), path, out, law_override);
}

}  // namespace divepilot::app::config
