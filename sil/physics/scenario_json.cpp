#include "physics/scenario_json.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string_view>
#include <vector>

namespace divepilot::sil {
namespace {

// A small streaming writer: objects one key per line (indented by two spaces a level), arrays of
// numbers and the objects inside them on one line.
class JsonWriter {
 public:
  [[nodiscard]] std::string take() {
    out_ += '\n';
    return std::move(out_);
  }

  void begin_object() { open('{', false); }
  void end_object() { close('}'); }
  void begin_array(bool one_line) { open('[', one_line); }
  void end_array() { close(']'); }

  void key(std::string_view k) {
    before_value();
    quote(k);
    out_ += ": ";
    after_key_ = true;
  }

  void number(double v) {
    before_value();
    if (!std::isfinite(v)) {
      out_ += "null";
      return;
    }
    char buf[64];
    // Shortest form that reads back to the same double (C++17 to_chars without a precision).
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, r.ptr);
  }
  void integer(long long v) {
    before_value();
    out_ += std::to_string(v);
  }
  void unsigned_integer(std::uint64_t v) {
    before_value();
    out_ += std::to_string(v);
  }
  void boolean(bool v) {
    before_value();
    out_ += v ? "true" : "false";
  }
  void string(std::string_view v) {
    before_value();
    quote(v);
  }
  void null() {
    before_value();
    out_ += "null";
  }

  // Key-value shorthands.
  void field(std::string_view k, double v) { key(k), number(v); }
  void field(std::string_view k, int v) { key(k), integer(v); }
  void field(std::string_view k, long long v) { key(k), integer(v); }
  void field(std::string_view k, std::uint64_t v) { key(k), unsigned_integer(v); }
  void field(std::string_view k, bool v) { key(k), boolean(v); }
  void field(std::string_view k, std::string_view v) { key(k), string(v); }
  void field(std::string_view k, const char* v) { key(k), string(v); }
  void field(std::string_view k, const std::optional<double>& v) {
    key(k);
    v ? number(*v) : null();
  }
  void text_or_null(std::string_view k, const std::string& v) {
    key(k);
    v.empty() ? null() : string(v);
  }

 private:
  struct Level {
    bool one_line;
    bool first = true;
  };

  void open(char c, bool one_line) {
    before_value();
    out_ += c;
    levels_.push_back({one_line || (!levels_.empty() && levels_.back().one_line)});
  }
  void close(char c) {
    const Level l = levels_.back();
    levels_.pop_back();
    if (!l.one_line && !l.first) newline();
    out_ += c;
  }
  void before_value() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (levels_.empty()) return;
    Level& l = levels_.back();
    if (!l.first) out_ += l.one_line ? ", " : ",";
    if (!l.one_line) newline();
    l.first = false;
  }
  void newline() {
    out_ += '\n';
    out_.append(2 * levels_.size(), ' ');
  }
  void quote(std::string_view s) {
    out_ += '"';
    for (const char ch : s) {
      const auto u = static_cast<unsigned char>(ch);
      if (ch == '"' || ch == '\\') {
        out_ += '\\';
        out_ += ch;
      } else if (u < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", u);
        out_ += buf;
      } else {
        out_ += ch;
      }
    }
    out_ += '"';
  }

  std::string out_;
  std::vector<Level> levels_;
  bool after_key_ = false;
};

void remus100(JsonWriter& j, const Remus100Parameters& p) {
  j.key("remus100");
  j.begin_object();
  const std::pair<const char*, double> fields[] = {
      {"mass_kg", p.mass_kg},   {"weight_N", p.weight_N}, {"buoyancy_N", p.buoyancy_N}, {"Iyy_kg_m2", p.Iyy_kg_m2},
      {"xG_m", p.xG_m},         {"zG_m", p.zG_m},         {"xB_m", p.xB_m},             {"zB_m", p.zB_m},
      {"length_m", p.length_m}, {"diameter_m", p.diameter_m},
      {"Xudot", p.Xudot},       {"Zwdot", p.Zwdot},       {"Zqdot", p.Zqdot},           {"Mwdot", p.Mwdot},
      {"Mqdot", p.Mqdot},       {"Xuu", p.Xuu},           {"Zww", p.Zww},               {"Zqq", p.Zqq},
      {"Mww", p.Mww},           {"Mqq", p.Mqq},           {"Xwq", p.Xwq},               {"Xqq", p.Xqq},
      {"Zuw", p.Zuw},           {"Zuq", p.Zuq},           {"Muw", p.Muw},               {"Muq", p.Muq},
      {"Zuuds", p.Zuuds},       {"Muuds", p.Muuds},       {"thrust_coeff", p.thrust_coeff}};
  for (const auto& [k, v] : fields) j.field(k, v);
  j.end_object();
}

void linear(JsonWriter& j, const LinearModelMatrices& m) {
  j.key("linear");
  j.begin_object();
  j.field("speed_m_s", m.speed_m_s);
  j.key("A");  // rows and columns [w, q, theta, z]
  j.begin_array(false);
  for (int i = 0; i < 4; ++i) {
    j.begin_array(true);
    for (int c = 0; c < 4; ++c) j.number(m.A(i, c));
    j.end_array();
  }
  j.end_array();
  j.key("b");
  j.begin_array(true);
  for (int i = 0; i < 4; ++i) j.number(m.b[i]);
  j.end_array();
  j.end_object();
}

void vehicle(JsonWriter& j, std::string_view key, const VehicleDescription& d) {
  j.key(key);
  j.begin_object();
  j.field("kind", d.kind);
  j.field("name", d.name);
  j.field("file", d.file);
  if (d.kind == "remus100") {
    remus100(j, d.remus100);
  } else {
    linear(j, d.linear);
  }
  j.end_object();
}

void channel(JsonWriter& j, const SensorChannelConfig& c) {
  j.field("enabled", c.enabled);
  j.field("rate_hz", c.rate_hz);
  j.field("noise_sd", c.noise_sd);
  j.field("bias", c.bias);
  j.field("quantum", c.quantum);
  j.field("lag_s", c.lag_s);
  j.key("dropouts");
  j.begin_array(true);
  for (const DropoutWindow& w : c.dropouts) {
    j.begin_array(true);
    j.number(w.start_s);
    j.number(w.end_s);
    j.end_array();
  }
  j.end_array();
  j.field("seed", c.seed);
}

void plain_sensor(JsonWriter& j, std::string_view key, const SensorChannelConfig& c) {
  j.key(key);
  j.begin_object();
  channel(j, c);
  j.end_object();
}

void sensors(JsonWriter& j, const SensorSuiteConfig& s) {
  j.key("sensors");
  j.begin_object();
  j.key("depth");
  j.begin_object();
  channel(j, s.depth.channel);
  j.field("water_density_kg_m3", s.depth.water_density_kg_m3);
  j.field("atmosphere_Pa", s.depth.atmosphere_Pa);
  j.field("assumed_density_kg_m3", s.depth.assumed_density_kg_m3);
  j.field("assumed_atmosphere_Pa", s.depth.assumed_atmosphere_Pa);
  j.end_object();
  j.key("pitch_rate");
  j.begin_object();
  channel(j, s.pitch_rate.channel);
  j.field("bias_random_walk_rad_s_per_sqrt_s", s.pitch_rate.bias_random_walk);
  j.end_object();
  plain_sensor(j, "pitch", s.pitch);
  plain_sensor(j, "speed", s.speed);
  const char* echo_keys[2] = {"echo_sounder_down", "echo_sounder_ahead"};  // [kEchoDown], [kEchoAhead]
  for (std::size_t i = 0; i < 2; ++i) {
    j.key(echo_keys[i]);
    j.begin_object();
    channel(j, s.echo[i].channel);
    j.field("beam_angle_rad", s.echo[i].beam_angle_rad);
    j.field("max_range_m", s.echo[i].max_range_m);
    j.end_object();
  }
  plain_sensor(j, "plane_feedback", s.plane);
  plain_sensor(j, "thruster_feedback", s.rpm);
  j.end_object();
}

void environment(JsonWriter& j, const Scenario& s) {
  j.key("environment");
  j.begin_object();
  j.key("waves");
  j.begin_object();
  const WaveConfig& w = s.waves;
  j.field("model", w.kind == WaveConfig::Kind::pierson_moskowitz ? "pierson_moskowitz"
                   : w.kind == WaveConfig::Kind::regular         ? "regular"
                                                                 : "none");
  j.field("significant_height_m", w.significant_height_m);
  j.field("components", w.components);
  j.field("amplitude_m", w.amplitude_m);
  j.field("frequency_rad_s", w.frequency_rad_s);
  j.field("encounter_angle_rad", w.encounter_angle_rad);
  j.field("seed", w.seed);
  j.end_object();
  j.key("current");
  j.begin_object();
  const CurrentConfig& c = s.current;
  j.field("x_m_s", c.x_m_s);
  j.field("z_m_s", c.z_m_s);
  j.field("gauss_markov_time_constant_s", c.gauss_markov_time_constant_s);
  j.field("gauss_markov_sigma_m_s", c.gauss_markov_sigma_m_s);
  j.field("seed", c.seed);
  j.end_object();
  j.key("seabed");
  j.begin_object();
  j.key("points");  // [x_m, depth_m]; [] for no seabed (from points or the CSV file alike)
  j.begin_array(true);
  for (const SeabedPoint& p : s.seabed.points()) {
    j.begin_array(true);
    j.number(p.x_m);
    j.number(p.depth_m);
    j.end_array();
  }
  j.end_array();
  j.end_object();
  j.end_object();
}

const char* mode_name(MissionMode m) {
  switch (m) {
    case MissionMode::depth: return "depth";
    case MissionMode::altitude: return "altitude";
    case MissionMode::pitch: return "pitch";
    case MissionMode::surface: return "surface";
    case MissionMode::abort: return "abort";
  }
  return "?";
}

void mission(JsonWriter& j, const std::vector<MissionSetpoint>& m) {
  j.key("mission");
  j.begin_array(false);
  for (const MissionSetpoint& p : m) {
    j.begin_object();
    j.field("t_s", p.t_s);
    j.field("depth_m", p.depth_m);
    j.field("altitude_m", p.altitude_m);
    j.field("pitch_rad", p.pitch_rad);
    j.field("speed_m_s", p.speed_m_s);
    j.field("rpm", p.rpm);
    j.key("mode");
    p.mode ? j.string(mode_name(*p.mode)) : j.null();
    j.end_object();
  }
  j.end_array();
}

// Every field of each fault, whether its kind uses it or not (the unused ones at their defaults);
// `where` (file:line of its table) is left out: it says where the fault was written, not what it is.
void faults(JsonWriter& j, const FaultSchedule& faults) {
  j.key("faults");
  j.begin_array(false);
  for (const FaultSpec& f : faults) {
    j.begin_object();
    j.field("kind", fault_kind_name(f.kind));
    j.field("start_s", f.start_s);
    j.field("end_s", f.end_s);  // null: to the end of the run
    j.key("node");
    f.node == FaultNode::none ? j.null() : j.string(fault_node_name(f.node));
    j.key("channel");
    f.channel == FaultChannel::none ? j.null() : j.string(fault_channel_name(f.channel));
    j.field("bias", f.bias);
    j.field("noise_sd", f.noise_sd);
    j.field("factor", f.factor);
    j.field("fraction", f.fraction);
    j.field("heartbeat_only", f.heartbeat_only);
    j.field("error_code", static_cast<int>(f.error_code));
    j.field("error_register", static_cast<int>(f.error_register));
    j.field("frames_per_s", f.frames_per_s);
    j.key("ids");
    j.begin_array(true);
    for (const std::uint16_t id : f.ids) j.integer(id);
    j.end_array();
    j.field("seed", f.seed);
    j.end_object();
  }
  j.end_array();
}

// [expect]: a key the table does not have is null (faults: []), `present` says whether it exists.
void expect(JsonWriter& j, const ScenarioExpect& e) {
  j.key("expect");
  j.begin_object();
  j.field("present", e.present);
  j.key("faults");
  j.begin_array(true);
  for (const std::string& f : e.faults) j.string(f);
  j.end_array();
  j.key("no_faults");
  e.no_faults ? j.boolean(*e.no_faults) : j.null();
  j.key("mode");
  e.mode ? j.string(*e.mode) : j.null();
  j.key("degraded");
  e.degraded ? j.boolean(*e.degraded) : j.null();
  j.key("detect_within_cycles");
  e.detect_within_cycles ? j.integer(*e.detect_within_cycles) : j.null();
  j.field("max_depth_margin_m", e.max_depth_margin_m);
  j.field("min_altitude_m", e.min_altitude_m);
  j.end_object();
}

}  // namespace

std::string scenario_json(const Scenario& s) {
  JsonWriter j;
  j.begin_object();
  j.field("file", s.file);
  j.key("bases");  // nearest first
  j.begin_array(true);
  for (const std::string& b : s.bases) j.string(b);
  j.end_array();

  j.key("scenario");
  j.begin_object();
  j.field("name", s.name);
  j.field("duration_s", s.duration_s);
  j.field("control_rate_hz", s.control_rate_hz);
  j.field("substeps", s.substeps);
  j.field("seed", s.seed);
  j.end_object();

  j.key("autopilot");  // null: no [autopilot] table / the configuration's own law
  j.begin_object();
  j.text_or_null("config", s.autopilot_config);
  j.text_or_null("law", s.autopilot_law);
  j.end_object();

  j.key("vehicle");
  j.begin_object();
  vehicle(j, "nominal", s.nominal_vehicle);
  j.key("perturbation");
  j.begin_object();
  j.field("factor", s.perturbation.factor);
  j.field("random_percent", s.perturbation.random_percent);
  j.field("seed", s.perturbation.seed);
  j.key("scale");
  j.begin_object();
  for (const auto& [name, f] : s.perturbation.scale) j.field(name, f);  // std::map: sorted by name
  j.end_object();
  j.end_object();
  vehicle(j, "truth", s.vehicle);
  j.end_object();

  j.key("actuators");
  j.begin_object();
  j.key("stern_plane");
  j.begin_object();
  j.field("limit_rad", s.servo.limit_rad);
  j.field("rate_limit_rad_per_s", s.servo.rate_limit_rad_per_s);
  j.field("time_constant_s", s.servo.time_constant_s);
  j.field("gain", s.servo.gain);
  j.field("deadband_rad", s.servo.deadband_rad);
  j.end_object();
  j.key("thruster");
  j.begin_object();
  j.field("time_constant_s", s.thruster.time_constant_s);
  j.field("gain", s.thruster.gain);
  j.field("rpm_min", s.thruster.rpm_min);
  j.field("rpm_max", s.thruster.rpm_max);
  j.end_object();
  j.end_object();

  j.key("initial");
  j.begin_object();
  {
    using namespace state_index;
    j.field("u_m_s", s.initial_state[u]);
    j.field("w_m_s", s.initial_state[w]);
    j.field("q_rad_s", s.initial_state[q]);
    j.field("x_m", s.initial_state[x]);
    j.field("z_m", s.initial_state[z]);
    j.field("theta_rad", s.initial_state[theta]);
  }
  j.field("plane_rad", s.initial_plane_rad);
  j.field("rpm", s.initial_rpm);
  j.end_object();

  environment(j, s);
  sensors(j, s.sensors);
  mission(j, s.mission);
  faults(j, s.faults);
  expect(j, s.expect);
  j.end_object();
  return j.take();
}

}  // namespace divepilot::sil
