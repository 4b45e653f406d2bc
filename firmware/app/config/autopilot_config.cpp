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

#include "safety/failsafe_policy.hpp"
#include "cycle/fault_id.hpp"
#include "app/config/base_files.hpp"
#include "app/config/law_names.hpp"
#include "app/config/law_section_reader.hpp"
#include "app/config/toml_reader.hpp"
#include "autopilot/law_table.hpp"

namespace divepilot::app::config {

namespace {

constexpr double kDegPerRad = 57.29577951308232;

// The loader's view of the shared reader (app/config/toml_reader.hpp): dotted keys from the top of
// the file, each value read over the default in the struct it goes to, every value used recorded
// for --check --json. Failures throw config::ConfigError in the one message format.
struct Reader {
  TomlReader top;

  [[nodiscard]] toml::node_view<const toml::node> at(std::string_view key) {
    return toml::node_view<const toml::node>(top.node(key));
  }
  [[nodiscard]] bool present(std::string_view key) const { return top.has(key); }

  template <class V>
  void put(std::string_view key, V v) {
    top.record(key, std::move(v));
  }

  [[noreturn]] void fail(std::string_view key, std::string_view reason, std::string_view accepted) const {
    top.fail(key, reason, accepted);
  }

  // One of `names` (a string key); absent keeps `value`.
  template <class Enum, std::size_t N>
  void choice(std::string_view key, Enum& value, const std::array<std::pair<const char*, Enum>, N>& names) {
    std::vector<std::string> allowed;
    std::string current;
    for (const auto& [name, e] : names) {
      allowed.emplace_back(name);
      if (e == value) current = name;
    }
    const std::string v = top.choice_or(key, current, allowed);
    for (const auto& [name, e] : names) {
      if (v == name) value = e;
    }
  }

  // The name of a law of the table (autopilot/law_table.hpp); absent keeps `value`.
  void law(std::string_view key, autopilot::Law& value) {
    value = autopilot::find_law(top.choice_or(key, autopilot::to_string(value), law_names(), "not a law of this build"))->id;
  }

  // A number (integer or float) at a dotted path; absent keeps `value`.
  void number(std::string_view key, double& value, double lo, double hi, std::string_view accepted) {
    value = top.number_or(key, value, lo, hi, accepted);
  }

  // An array of exactly N numbers, each in [lo, hi]; absent keeps `value` (law_section_reader.hpp).
  template <int N, class Vec>
  void numbers(std::string_view key, Vec& value, double lo, double hi, std::string_view accepted) {
    read_numbers(top, key, value.data(), N, lo, hi, accepted);
  }

  void boolean(std::string_view key, bool& value) { value = top.boolean_or(key, value); }

  // An angle given in degrees (the key ends in _deg), stored in radians.
  void degrees(std::string_view key, double& value_rad, double lo_deg, double hi_deg, std::string_view accepted) {
    double deg = value_rad * kDegPerRad;
    const double before = deg;
    number(key, deg, lo_deg, hi_deg, accepted);
    if (deg != before) value_rad = deg / kDegPerRad;
  }

  void integer(std::string_view key, int& value, int lo, int hi, std::string_view accepted) {
    value = static_cast<int>(top.integer_or(key, value, lo, hi, accepted));
  }

  // Poles: an array of N entries, each a number or a [re, im] pair (law_section_reader.hpp).
  template <int N = 3>
  void poles(std::string_view key, core::Poles<N>& value, PoleHalfPlane half_plane = PoleHalfPlane::closed_left) {
    read_poles(top, key, value.data(), N, half_plane);
  }
};

// [envelope] beyond depth, and [safety] (the health monitor's thresholds, HealthConfig).
void read_envelope_and_safety(Reader& r, AutopilotConfig& c) {
  r.degrees("envelope.max_pitch_deg", c.envelope.max_pitch_rad, 1.0, 89.0, "1 .. 89 deg");
  r.number("envelope.min_altitude_m", c.envelope.min_altitude_m, 0.0, 1000.0, "0 .. 1000 m (0: not checked)");
  r.number("envelope.min_altitude_margin_m", c.envelope.min_altitude_margin_m, 0.0, 100.0, "0 .. 100 m");
  r.number("envelope.min_altitude_preview_s", c.envelope.min_altitude_preview_s, 0.0, 60.0,
           "0 .. 60 s (0: the seabed under the vehicle alone)");
  safety::HealthConfig& h = c.health;
  // timeouts.sensor_stale_s is the key's former name; both at once would be two answers.
  if (r.present("timeouts.sensor_stale_s") && r.present("safety.sensor_stale_s")) {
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
  if (in_window > window) {
    r.fail("safety.overruns.in_window", "more than safety.overruns.window_cycles", "<= safety.overruns.window_cycles");
  }
  h.overrun_window_cycles = static_cast<std::uint16_t>(window);
  h.overruns_in_window = static_cast<std::uint16_t>(in_window);
  // The speed log: fitted or not, and what a plausible speed is (health_monitor.hpp).
  r.boolean("safety.speed_log.fitted", h.speed_log_fitted);
  r.number("safety.speed_log.min_m_s", h.speed_min_m_s, -10.0, 0.0, "-10 .. 0 m/s (astern)");
  r.number("safety.speed_log.max_m_s", h.speed_max_m_s, 0.1, 10.0, "0.1 .. 10 m/s");
  r.number("safety.speed_log.stuck_s", h.speed_stuck_s, 0.0, 3600.0, "0 .. 3600 s (0: not checked)");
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
    if ((v(0) != std::floor(v(0)) || v(1) != std::floor(v(1)))) {
      r.fail(key, "not whole cycles", "[raise_cycles, clear_cycles], integers 1 .. 65535");
    }
    h.latch[i] = {static_cast<std::uint16_t>(v(0)), static_cast<std::uint16_t>(v(1))};
  }
}

// [sensors]: the mounting the health monitor needs. The sounder ahead's beam angle (forward of
// body-down): its range alone gives the altitude range cos(angle + pitch); at the monitor's tilt
// limit (safety::kMaxEchoBeamTilt_rad, 80 deg) the beam is nearly level and says little of the seabed.
void read_sensors(Reader& r, AutopilotConfig& c) {
  constexpr std::string_view kKey = "sensors.echo_ahead.beam_angle_deg";
  constexpr std::string_view kAccepted = "0 .. 80 deg, 80 excluded (forward of body-down)";
  double& angle = c.health.echo_ahead_beam_angle_rad;
  r.degrees(kKey, angle, 0.0, safety::kMaxEchoBeamTilt_rad * kDegPerRad, kAccepted);
  if (angle >= safety::kMaxEchoBeamTilt_rad) r.fail(kKey, "out of range", kAccepted);
}

// [failsafe]: one reaction per rule (safety/failsafe_policy.hpp), from that rule's accepted set.
void read_failsafe(Reader& r, AutopilotConfig& c) {
  using safety::Reaction;
  static constexpr std::array<Reaction, 6> kAll{Reaction::log,     Reaction::degrade, Reaction::climb,
                                                Reaction::surface, Reaction::abort,   Reaction::continue_then_surface};
  for (std::size_t i = 0; i < safety::kFailsafeRuleCount; ++i) {
    const safety::FailsafeRuleInfo& rule = safety::kFailsafeRules[i];
    std::vector<std::string> accepted;
    for (Reaction x : kAll) {
      if ((rule.accepted & safety::reaction_bit(x)) != 0U) accepted.emplace_back(safety::to_string(x));
    }
    const std::string v = r.top.choice_or(std::string("failsafe.") + rule.key,
                                          safety::to_string(c.failsafe.reaction[i]), accepted,
                                          "not a reaction this rule accepts");
    for (Reaction x : kAll) {
      if (v == safety::to_string(x)) c.failsafe.reaction[i] = x;
    }
  }
  r.number("failsafe.mission_silent_continue_s", c.failsafe.mission_silent_continue_s, 0.0, 86400.0,
           "0 .. 86400 s");
}

// [speed]: the thruster on a speed loop needs the steady speed per rpm (its feedforward).
void read_speed(Reader& r, AutopilotConfig& c) {
  r.choice("speed.control", c.speed.pi, std::array<std::pair<const char*, bool>, 2>{{{"rpm", false}, {"pi", true}}});
  r.number("speed.kp_rpm_s_per_m", c.speed.kp_rpm_s_per_m, 0.0, 1e5, "0 .. 1e5 rpm per m/s");
  r.number("speed.ki_rpm_per_m", c.speed.ki_rpm_per_m, 0.0, 1e5, "0 .. 1e5 rpm per m");
  r.number("speed.setpoint_weight", c.speed.setpoint_weight, 0.0, 1.0, "0 .. 1 (b of kp (b u_d - u))");
  if (c.speed.pi && !(c.guidance.speed_per_rpm_m_s > 0.0)) {
    r.fail("speed.control", "\"pi\" needs guidance.speed_per_rpm_m_s > 0 (the feedforward u / k)",
           "\"rpm\", or \"pi\" with guidance.speed_per_rpm_m_s > 0");
  }
}

// Each law's own table, read by the law (its descriptor's read(), control/law_context.hpp).
void read_law_tables(Reader& r, AutopilotConfig& c) {
  for (const autopilot::LawEntry& e : autopilot::kLaws) {
    LawSectionReader section(r.top, e.config_section);
    e.read(section, c);
    section.rethrow();
  }
}

void read_abort_and_surface(Reader& r, AutopilotConfig& c) {
  r.degrees("abort.rise_pitch_deg", c.abort.rise_pitch_rad, 1.0, 45.0, "1 .. 45 deg nose up, <= envelope.max_pitch_deg");
  if (c.abort.rise_pitch_rad > c.envelope.max_pitch_rad + 1e-12) {
    r.fail("abort.rise_pitch_deg", "above envelope.max_pitch_deg", "<= envelope.max_pitch_deg");
  }
  const double rpm_max = c.thruster.rpm_max;
  const std::string rpm_range = "0 .. actuators.thruster.rpm_max (" + TomlReader::number_text(rpm_max) + ") rpm";
  if (r.at("abort.rpm")) {
    double rpm = 0.0;
    r.number("abort.rpm", rpm, 0.0, std::fmax(0.0, rpm_max), rpm_range);
    c.abort.rpm = rpm;
  }
  r.number("abort.jammed_rpm", c.abort.jammed_rpm, 0.0, std::fmax(0.0, rpm_max), rpm_range);
  const double limit_deg = c.plane_limit_rad() * kDegPerRad;
  r.degrees("abort.fallback_plane_deg", c.abort.fallback_plane_rad, 0.1, 90.0,
            "0.1 .. smc.plane_limit_rad in deg, a magnitude (applied nose up)");
  if (c.abort.fallback_plane_rad > c.plane_limit_rad() + 1e-12) {
    r.fail("abort.fallback_plane_deg", "beyond smc.plane_limit_rad (" + TomlReader::number_text(limit_deg) + " deg)",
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
           std::array<std::pair<const char*, autopilot::ObserverModel>, 3>{{{"auto", autopilot::ObserverModel::automatic},
                                                                            {"3state", autopilot::ObserverModel::three_state},
                                                                            {"4state", autopilot::ObserverModel::four_state}}});
  r.poles<4>("observer.poles_4state_per_s", c.observer_poles_4, PoleHalfPlane::open_left);
  r.number("observer.plane_offset_pole_per_s", c.observer_offset_pole, -20.0, -0.01,
           "-20 .. -0.01 1/s (the 4-state observer's plane offset: its learning rate)");
  enum class DepthOnlyGain : std::uint8_t { poles, kalman, kalman_without_gyro };
  DepthOnlyGain gain = !c.observer_kalman.enabled          ? DepthOnlyGain::poles
                       : c.observer_kalman.gyro_lost_only ? DepthOnlyGain::kalman_without_gyro
                                                          : DepthOnlyGain::kalman;
  r.choice("observer.depth_only_gain", gain,
           std::array<std::pair<const char*, DepthOnlyGain>, 3>{{{"poles", DepthOnlyGain::poles},
                                                                 {"kalman", DepthOnlyGain::kalman},
                                                                 {"kalman_without_gyro", DepthOnlyGain::kalman_without_gyro}}});
  c.observer_kalman.enabled = gain != DepthOnlyGain::poles;
  c.observer_kalman.gyro_lost_only = gain == DepthOnlyGain::kalman_without_gyro;
  control::DepthOnlyKalman& k = c.observer_kalman;
  r.number("observer.kalman.depth_sd_m", k.depth_sd_m, 1e-6, 10.0,
           "1e-6 .. 10 m (the depth's noise per observer cycle; a sample held k cycles: sd sqrt(k))");
  r.number("observer.kalman.heave_accel_m_s2", k.heave_accel_m_s2, 0.0, 100.0, "0 .. 100 m/s^2 per sqrt(Hz)");
  r.number("observer.kalman.pitch_accel_rad_s2", k.pitch_accel_rad_s2, 0.0, 100.0, "0 .. 100 rad/s^2 per sqrt(Hz)");
  r.number("observer.kalman.offset_drift_rad", k.offset_drift_rad, 1e-6, 10.0,
           "1e-6 .. 10 rad per sqrt(s) (the plane offset's random walk)");
  r.number("observer.max_coast_s", c.observer_max_coast_s, 0.0, 60.0,
           "0 .. 60 s of prediction without measurements, then the 4-state estimate is held");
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
  const autopilot::LawEntry& law = autopilot::law_entry(c.law);
  const autopilot::LawEntry& fallback = autopilot::law_entry(c.fallback_law);
  if (c.observer_model == autopilot::ObserverModel::three_state &&
      (law.needs_heave_pitch_state || fallback.needs_heave_pitch_state)) {
    r.fail("observer.model",
           "\"" + std::string(law.needs_heave_pitch_state ? law.name : fallback.name) +
               "\" flies on the 4-state estimate",
           "\"auto\" or \"4state\" with that law");
  }
  if (!autopilot::runs_four_state_observer(c)) return;
  if (m.b.isZero(0.0)) {
    if (c.observer_model == autopilot::ObserverModel::four_state) {
      r.fail("observer.model", "needs [vehicle.heave_pitch_model] b",
             "\"4state\" with [vehicle.heave_pitch_model] a, b and its speed range");
    } else {
      const bool main_needs = law.needs_heave_pitch_state;
      r.fail(main_needs ? "autopilot.law" : "failsafe.fallback_law",
             "\"" + std::string(main_needs ? law.name : fallback.name) +
                 "\" flies on the 4-state estimate and needs [vehicle.heave_pitch_model] b",
             "[vehicle.heave_pitch_model] a, b and its speed range (divepilot-design --vehicle FILE --speed U --emit-config)");
    }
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
    r.fail("mission.leg", "has " + std::to_string(arr->size()) + " legs", "at most " + std::to_string(guidance::kMaxMissionLegs));
    return;
  }
  static constexpr std::array<std::string_view, 9> kKeys{"depth_m", "altitude_m",    "pitch_deg", "rpm",      "duration_s",
                                                         "tolerance_m", "tolerance_deg", "hold_s",    "timeout_s"};
  constexpr std::string_view kKeyList =
      "depth_m | altitude_m | pitch_deg, rpm, duration_s | (tolerance_m | tolerance_deg, hold_s, timeout_s)";
  guidance::Mission m;
  for (std::size_t i = 0; i < arr->size(); ++i) {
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
      // A leg deeper than the envelope allows would only ever be clipped in flight.
      const double deepest = c.envelope.max_depth_m - c.envelope.setpoint_margin_m;
      r.number(path + ".depth_m", l.target, 0.0, deepest,
               "0 .. envelope.max_depth_m - setpoint_margin_m (" + TomlReader::number_text(deepest) + " m)");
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
      if (!(l.timeout_s > l.hold_s)) {
        r.fail(path + ".timeout_s", "not above hold_s", "> hold_s");
      }
    }
    m.legs[i] = l;
    m.count = static_cast<std::uint8_t>(i + 1);
  }
  c.mission = m;
}

}  // namespace

std::string read_autopilot_config(const toml::table& root, const std::string& source_name, AutopilotConfig& out,
                                  std::string_view law_override) {
  toml::table resolved;
  AutopilotConfig c = out;
  Reader r{TomlReader(root, source_name, {}, &resolved)};
  constexpr double kBig = 1e6;
  r.number("cycle.period_s", c.cycle_period_s, 1e-4, 1.0, "0.0001 .. 1 s");
  r.number("vehicle.linear_model.a1_per_s", c.model.a1, -kBig, kBig, "finite, 1/s");
  r.number("vehicle.linear_model.a2_per_s2", c.model.a2, -kBig, kBig, "finite, 1/s^2");
  r.number("vehicle.linear_model.b_per_s2_rad", c.model.b, -kBig, kBig, "finite, non-zero, 1/(s^2 rad)");
  if (c.model.b == 0.0) {
    r.fail("vehicle.linear_model.b_per_s2_rad", "zero: the plane would have no effect",
           "finite, non-zero, 1/(s^2 rad)");
  }
  r.number("vehicle.linear_model.u0_length_per_s", c.model.u0, 1e-3, 1e3, "0.001 .. 1000 length unit/s");
  read_law_tables(r, c);
  r.choice("smc.state_source", c.state_source,
           std::array<std::pair<const char*, StateSource>, 2>{{{"measured", StateSource::measured},
                                                               {"observed", StateSource::observed}}});
  r.law("autopilot.law", c.law);
  if (!law_override.empty()) {
    const autopilot::LawEntry* e = autopilot::find_law(law_override);
    if (e == nullptr) {
      throw ConfigError("--law = \"" + std::string(law_override) + "\": not a law of this build; accepted " +
                        TomlReader::quoted(law_names()));
    }
    c.law = e->id;
    r.put("autopilot.law", std::string(e->name));
  }
  r.law("failsafe.fallback_law", c.fallback_law);
  r.poles("observer.poles_per_s", c.observer_poles, PoleHalfPlane::open_left);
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
          r.fail("observer.measured", "element " + (name ? ("\"" + *name + "\"") : std::string("non-string")) + " is not a channel",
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
  if (!(c.thruster.rpm_max > c.thruster.rpm_min)) {
    r.fail("actuators.thruster.rpm_max", "not above rpm_min", "> actuators.thruster.rpm_min");
  }
  r.number("water.density_kg_m3", c.water.density_kg_m3, 900.0, 1100.0, "900 .. 1100 kg/m^3");
  r.number("water.surface_pressure_pa", c.water.surface_pressure_pa, 5e4, 1.5e5, "50000 .. 150000 Pa");
  r.number("water.gravity_m_s2", c.water.gravity_m_s2, 9.7, 9.9, "9.7 .. 9.9 m/s^2");
  r.number("envelope.max_depth_m", c.envelope.max_depth_m, 0.0, 11000.0, "0 .. 11000 m");
  r.number("envelope.min_depth_m", c.envelope.min_depth_m, 0.0, 11000.0, "0 .. 11000 m, < max_depth_m");
  r.number("envelope.setpoint_margin_m", c.envelope.setpoint_margin_m, 0.0, 11000.0,
           "0 .. 11000 m, max_depth_m - margin > min_depth_m");
  if (!(c.envelope.min_depth_m < c.envelope.max_depth_m - c.envelope.setpoint_margin_m)) {
    r.fail("envelope.setpoint_margin_m", "leaves no depth between envelope.min_depth_m and max_depth_m - margin",
           "max_depth_m - setpoint_margin_m > min_depth_m");
  }
  if (!(c.envelope.min_depth_m < c.envelope.max_depth_m)) {
    r.fail("envelope.min_depth_m", "not below envelope.max_depth_m", "< envelope.max_depth_m");
  }
  r.boolean("guidance.enabled", c.guidance.enabled);
  r.number("guidance.lambda_rad_s", c.guidance.lambda_rad_s, 1e-3, 10.0, "0.001 .. 10 rad/s");
  r.number("guidance.max_depth_rate_m_s", c.guidance.max_depth_rate_m_s, 0.0, 10.0, "0 .. 10 m/s (0: no rate limit)");
  r.degrees("guidance.max_pitch_deg", c.guidance.max_pitch_rad, 1.0, 89.0, "1 .. 89 deg, <= envelope.max_pitch_deg");
  r.degrees("guidance.degraded_max_pitch_deg", c.guidance.degraded_max_pitch_rad, 1.0, 89.0,
            "1 .. 89 deg, <= guidance.max_pitch_deg (absent: max_pitch_deg)");
  r.number("guidance.speed_per_rpm_m_s", c.guidance.speed_per_rpm_m_s, 0.0, 1.0,
           "0 .. 1 m/s per rpm (0: the fixed max_depth_rate_m_s alone)");
  r.number("timeouts.setpoint_stale_s", c.timeouts.setpoint_stale_s, 0.0, 3600.0, "0 .. 3600 s");
  read_envelope_and_safety(r, c);
  // A limit deeper than the pressure sensor can measure cannot be watched.
  if (c.envelope.max_depth_m > c.health.depth_max_m) {
    r.fail("envelope.max_depth_m", "beyond the pressure sensor's rating safety.depth.max_m (" +
                                       TomlReader::number_text(c.health.depth_max_m) + " m)",
           "<= safety.depth.max_m");
  }
  read_sensors(r, c);
  if (r.present("guidance.max_pitch_deg") && c.guidance.max_pitch_rad > c.envelope.max_pitch_rad + 1e-12) {
    r.fail("guidance.max_pitch_deg", "above envelope.max_pitch_deg", "<= envelope.max_pitch_deg");
  }
  if (r.present("guidance.degraded_max_pitch_deg") &&
      c.guidance.degraded_max_pitch_rad > c.depth_loop_max_pitch_rad() + 1e-12) {
    r.fail("guidance.degraded_max_pitch_deg", "above guidance.max_pitch_deg", "<= guidance.max_pitch_deg");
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
  // The cruise rpm within the thruster's limits: outside them it would be clamped at run time
  // (-1500 became 0: the vehicle stalled).
  {
    const std::string range = "actuators.thruster.rpm_min .. rpm_max (" + TomlReader::number_text(c.thruster.rpm_min) +
                              " .. " + TomlReader::number_text(c.thruster.rpm_max) + " rpm)";
    r.number("start.cruise_rpm", c.start.cruise_rpm, c.thruster.rpm_min, c.thruster.rpm_max, range);
  }
  read_speed(r, c);
  read_abort_and_surface(r, c);
  read_mission(r, c);
  if (c.start.fly_mission && c.mission.empty()) {
    r.fail("start.mode", "needs at least one [[mission.leg]]", "\"mission\" only with at least one [[mission.leg]]");
  }
  r.top.skip("app");  // app_settings reads it
  r.top.finish();
  out = c;
  std::ostringstream json;
  json << toml::json_formatter{resolved} << "\n";
  return json.str();
}

namespace {
constexpr BaseChain kConfigBase{
    "", "an autopilot configuration (TOML), its path relative to the folder of the file that names it"};
}  // namespace

toml::table parse_autopilot_file(const std::string& path) {
  return with_bases(TomlReader::parse_file(path), path, kConfigBase).table;
}

toml::table parse_autopilot_text(const std::string& toml_text, const std::string& source_name) {
  return with_bases(TomlReader::parse_text(toml_text, source_name), source_name, kConfigBase).table;
}

LoadResult parse_autopilot_config(const std::string& toml_text, const std::string& source_name,
                                  AutopilotConfig& out, std::string_view law_override) {
  try {
    const toml::table root = parse_autopilot_text(toml_text, source_name);
    return {true, {}, read_autopilot_config(root, source_name, out, law_override)};
  } catch (const ConfigError& e) {
    return {false, e.what(), {}};
  }
}

LoadResult load_autopilot_config(const std::string& path, AutopilotConfig& out, std::string_view law_override) {
  try {
    const toml::table root = parse_autopilot_file(path);
    return {true, {}, read_autopilot_config(root, path, out, law_override)};
  } catch (const ConfigError& e) {
    return {false, e.what(), {}};
  }
}

}  // namespace divepilot::app::config
