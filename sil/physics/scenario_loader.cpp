#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "app/config/law_names.hpp"
#include "physics/fault_loader.hpp"
#include "physics/scenario.hpp"
#include "physics/scenario_document.hpp"
#include "physics/toml_reader.hpp"
// The fault catalogue only (header-only, no firmware library): [expect] faults are its names.
#include "cycle/fault_id.hpp"

namespace divepilot::sil {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

// `path` as written in `defining_file` (the scenario or the base file that sets it).
std::string relative_to(const std::string& defining_file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  return (std::filesystem::path(defining_file).parent_path() / p).lexically_normal().string();
}

// Common measurement keys, with the unit suffix of this sensor (e.g. "m", "rad_s").
SensorChannelConfig read_channel(TomlReader& t, const std::string& unit, double max_value,
                                 double default_rate, std::uint64_t seed, double duration) {
  SensorChannelConfig c;
  c.seed = seed;
  c.enabled = t.boolean_or("enabled", true);
  c.rate_hz = t.number_or("rate_hz", default_rate, 0.01, 1000.0);
  c.noise_sd = t.number_or("noise_sd_" + unit, 0.0, 0.0, max_value);
  c.bias = t.number_or("bias_" + unit, 0.0, -max_value, max_value);
  c.quantum = t.number_or("quantum_" + unit, 0.0, 0.0, max_value);
  c.lag_s = t.number_or("lag_s", 0.0, 0.0, 100.0);
  if (const toml::array* d = t.array("dropouts")) {
    for (std::size_t i = 0; i < d->size(); ++i) {
      const toml::array* w = d->get(i)->as_array();
      const auto a = w && w->size() == 2 ? w->get(0)->value<double>() : std::nullopt;
      const auto b = w && w->size() == 2 ? w->get(1)->value<double>() : std::nullopt;
      if (!a || !b || *a < 0.0 || *b <= *a || *b > 1e7) {
        t.fail("dropouts", "element " + std::to_string(i) + " is not a window",
               "[[start_s, end_s], ...] with 0 <= start_s < end_s (the scenario lasts " +
                   TomlReader::number_text(duration) + " s)");
      }
      c.dropouts.push_back({*a, *b});
    }
  }
  return c;
}

void read_sensors(TomlReader& root, Scenario& s, double water_density, double atmosphere) {
  std::optional<TomlReader> sensors = root.optional_table("sensors");
  auto sub = [&](const char* key) { return sensors ? sensors->optional_table(key) : std::nullopt; };
  std::uint64_t stream = 100;
  auto seed = [&] { return derived_seed(s.seed, stream++); };
  const double T = s.duration_s;
  {
    auto t = sub("depth");
    DepthSensorConfig& c = s.sensors.depth;
    c.water_density_kg_m3 = water_density;
    c.atmosphere_Pa = atmosphere;
    if (t) {
      c.channel = read_channel(*t, "m", 100.0, 10.0, seed(), T);
      c.assumed_density_kg_m3 = t->number_or("assumed_density_kg_m3", water_density, 900.0, 1100.0);
      c.assumed_atmosphere_Pa = t->number_or("assumed_atmosphere_Pa", atmosphere, 5e4, 1.5e5);
      t->finish();
    } else {
      c.channel = SensorChannelConfig{};
      c.channel.rate_hz = 10.0;
      c.channel.seed = seed();
      c.assumed_density_kg_m3 = water_density;
      c.assumed_atmosphere_Pa = atmosphere;
    }
  }
  {
    auto t = sub("pitch_rate");
    PitchRateGyroConfig& c = s.sensors.pitch_rate;
    if (t) {
      c.channel = read_channel(*t, "rad_s", 10.0, 50.0, seed(), T);
      c.bias_random_walk = t->number_or("bias_random_walk_rad_s_per_sqrt_s", 0.0, 0.0, 1.0);
      t->finish();
    } else {
      c.channel.seed = seed();
    }
  }
  auto plain = [&](const char* key, const std::string& unit, double max_value, double rate, SensorChannelConfig& c) {
    auto t = sub(key);
    if (t) {
      c = read_channel(*t, unit, max_value, rate, seed(), T);
      t->finish();
    } else {
      c = SensorChannelConfig{};
      c.rate_hz = rate;
      c.seed = seed();
    }
  };
  plain("pitch", "rad", 3.2, 50.0, s.sensors.pitch);
  plain("speed", "m_s", 10.0, 5.0, s.sensors.speed);
  // [kEchoDown] looks straight down (altitude), [kEchoAhead] 30 deg ahead of body-down: the
  // ECHO_SOUNDER_DOWN and ECHO_SOUNDER_AHEAD frames.
  const char* echo_keys[2] = {"echo_sounder_down", "echo_sounder_ahead"};
  const double echo_default_beam_deg[2] = {0.0, 30.0};
  for (int i = 0; i < 2; ++i) {
    auto t = sub(echo_keys[i]);
    EchoSounderConfig& c = s.sensors.echo[static_cast<std::size_t>(i)];
    if (t) {
      c.channel = read_channel(*t, "m", 100.0, 5.0, seed(), T);
      c.beam_angle_rad = t->number_or("beam_angle_deg", echo_default_beam_deg[i], -80.0, 80.0) * kDeg;
      c.max_range_m = t->number_or("max_range_m", 50.0, 0.1, 1000.0);
      t->finish();
    } else {
      c.channel.rate_hz = 5.0;
      c.channel.seed = seed();
      c.beam_angle_rad = echo_default_beam_deg[i] * kDeg;
    }
  }
  plain("plane_feedback", "rad", 1.0, 50.0, s.sensors.plane);
  plain("thruster_feedback", "rpm", 1000.0, 10.0, s.sensors.rpm);
  if (sensors) sensors->finish();
}

void read_environment(TomlReader& root, Scenario& s, double& water_density, double& atmosphere) {
  std::optional<TomlReader> env = root.optional_table("environment");
  water_density = 1025.0;
  atmosphere = 101325.0;
  if (!env) return;
  water_density = env->number_or("water_density_kg_m3", 1025.0, 990.0, 1050.0);
  atmosphere = env->number_or("atmosphere_Pa", 101325.0, 8e4, 1.1e5);
  if (auto w = env->optional_table("waves")) {
    const std::string model = w->choice("model", {"none", "pierson_moskowitz", "regular"});
    s.waves.seed = derived_seed(s.seed, 1);
    s.waves.encounter_angle_rad = w->number_or("encounter_angle_deg", 0.0, -360.0, 360.0) * kDeg;
    if (model == "pierson_moskowitz") {
      s.waves.kind = WaveConfig::Kind::pierson_moskowitz;
      s.waves.significant_height_m = w->number("significant_height_m", 0.0, 15.0);
      s.waves.components = static_cast<int>(w->integer_or("components", 30, 1, 200));
    } else if (model == "regular") {
      s.waves.kind = WaveConfig::Kind::regular;
      s.waves.amplitude_m = w->number("amplitude_m", 0.0, 10.0);
      s.waves.frequency_rad_s = w->number("frequency_rad_s", 0.05, 10.0);
    }
    w->finish();
  }
  if (auto c = env->optional_table("current")) {
    s.current.x_m_s = c->number_or("x_m_s", 0.0, -5.0, 5.0);
    s.current.z_m_s = c->number_or("z_m_s", 0.0, -1.0, 1.0);
    s.current.gauss_markov_time_constant_s = c->number_or("gauss_markov_time_constant_s", 0.0, 0.0, 1e5);
    s.current.gauss_markov_sigma_m_s = c->number_or("gauss_markov_sigma_m_s", 0.0, 0.0, 2.0);
    c->finish();
  }
  s.current.seed = derived_seed(s.seed, 2);
  if (auto b = env->optional_table("seabed")) {
    if (b->has("csv")) {
      s.seabed = Seabed::from_csv(relative_to(b->defining_file("csv"), b->text("csv")));
    } else {
      const toml::array* pts = b->array("points");
      constexpr const char* kPoints = "points = [[x_m, depth_m], ...] with x increasing and depth 0 .. 11000 m, or csv = \"file\"";
      if (!pts || pts->empty()) b->fail("points", pts ? "empty" : "missing (required)", kPoints);
      std::vector<SeabedPoint> v;
      for (std::size_t i = 0; i < pts->size(); ++i) {
        const toml::array* p = pts->get(i)->as_array();
        const auto x = p && p->size() == 2 ? p->get(0)->value<double>() : std::nullopt;
        const auto d = p && p->size() == 2 ? p->get(1)->value<double>() : std::nullopt;
        if (!x || !d || !std::isfinite(*x) || *d < 0.0 || *d > 11000.0 || (!v.empty() && *x <= v.back().x_m)) {
          b->fail("points", "element " + std::to_string(i) + " is not a point beyond the previous one", kPoints);
        }
        v.push_back({*x, *d});
      }
      s.seabed = Seabed(std::move(v));
    }
    b->finish();
  }
  env->finish();
}

void read_vehicle(TomlReader& root, Scenario& s) {
  TomlReader v = root.table("vehicle");
  const std::string file = relative_to(v.defining_file("file"), v.text("file"));
  try {
    s.nominal_vehicle = load_vehicle_file(file);
  } catch (const ConfigError& e) {
    throw ConfigError(v.message("file", std::string("the vehicle file is refused: ") + e.what(), {}));
  }
  if (v.has("buoyancy_N")) {
    if (s.nominal_vehicle.kind != "remus100") v.fail("buoyancy_N", "not a key of a \"" + s.nominal_vehicle.kind + "\" vehicle", "remus100 vehicles only");
    const double W = s.nominal_vehicle.remus100.weight_N;
    s.nominal_vehicle.remus100.buoyancy_N = v.number("buoyancy_N", 0.9 * W, 1.1 * W);
  }
  s.perturbation.seed = derived_seed(s.seed, 3);
  if (auto p = v.optional_table("perturbation")) {
    s.perturbation.factor = p->number_or("factor", 1.0, 0.01, 100.0);
    s.perturbation.random_percent = p->number_or("random_percent", 0.0, 0.0, 100.0);
    if (p->has("seed")) s.perturbation.seed = static_cast<std::uint64_t>(p->integer("seed", 0, std::numeric_limits<long long>::max()));
    if (auto sc = p->optional_table("scale")) {
      // Any key is a coefficient name; perturbed() rejects names the model does not have.
      for (const std::string& key : sc->keys()) s.perturbation.scale[key] = sc->number(key, -100.0, 100.0);
      sc->finish();
    }
    p->finish();
  }
  try {
    s.vehicle = perturbed(s.nominal_vehicle, s.perturbation);
  } catch (const ConfigError& e) {
    throw ConfigError(v.message("perturbation", e.what(), {}));
  }
  v.finish();
}

// [expect] of the fault campaign: validated here, evaluated by tools/fault-campaign.
ScenarioExpect read_expect(TomlReader& root) {
  ScenarioExpect e;
  std::optional<TomlReader> t = root.optional_table("expect");
  if (!t) return e;
  e.present = true;
  if (t->has("faults")) {
    const toml::array* a = t->array("faults");
    std::string names;
    for (const auto& f : safety::kFaultInfo) names += (names.empty() ? "" : ", ") + std::string(f.name);
    if (a->empty()) t->fail("faults", "names no fault", "at least one of " + names + " (no_faults = true for none)");
    for (std::size_t i = 0; i < a->size(); ++i) {
      const auto v = a->get(i)->value<std::string>();
      if (!a->get(i)->is_string() || !v) {
        t->fail("faults", "element " + std::to_string(i) + " is not a string", names);
      }
      bool known = false;
      for (const auto& f : safety::kFaultInfo) known = known || *v == f.name;
      if (!known) t->fail("faults", "element " + std::to_string(i) + " = \"" + *v + "\" is not a fault", names);
      if (std::find(e.faults.begin(), e.faults.end(), *v) != e.faults.end()) {
        t->fail("faults", "element " + std::to_string(i) + " = \"" + *v + "\" is listed twice", "each fault once");
      }
      e.faults.push_back(*v);
    }
  }
  if (t->has("no_faults")) {
    e.no_faults = t->boolean_or("no_faults", false);
    if (*e.no_faults && !e.faults.empty()) t->fail("no_faults", "contradicts faults = [...]", "one of no_faults = true and faults = [...]");
  }
  if (t->has("mode")) e.mode = t->choice("mode", {"DEPTH", "PITCH", "ALTITUDE", "SURFACE", "ABORT"});
  if (t->has("degraded")) e.degraded = t->boolean_or("degraded", false);
  if (t->has("detect_within_cycles")) {
    e.detect_within_cycles = t->integer("detect_within_cycles", 0, 1000000);
    if (e.faults.empty()) t->fail("detect_within_cycles", "needs faults = [...]", "with faults = [...] (it bounds the first expected fault's detection)");
  }
  if (t->has("max_depth_margin_m")) e.max_depth_margin_m = t->number("max_depth_margin_m", -1000.0, 11000.0);
  if (t->has("min_altitude_m")) e.min_altitude_m = t->number("min_altitude_m", 0.0, 1000.0);
  t->finish();
  return e;
}

}  // namespace

std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t stream) noexcept {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Scenario load_scenario(const std::string& path) { return load_scenario(path, std::nullopt); }

Scenario load_scenario(const std::string& path, std::optional<std::uint64_t> seed_override) {
  const ScenarioDocument doc = load_scenario_document(path);
  TomlReader root(doc.table, path, "");
  Scenario s;
  s.file = path;
  s.bases = doc.bases;
  {
    TomlReader t = root.table("scenario");
    s.name = t.text("name");
    s.duration_s = t.number("duration_s", 0.0, 1e6);
    s.control_rate_hz = t.number_or("control_rate_hz", 50.0, 1.0, 1000.0);
    s.substeps = static_cast<int>(t.integer_or("substeps", 4, 1, 100));
    s.seed = static_cast<std::uint64_t>(t.integer("seed", 0, std::numeric_limits<long long>::max()));
    // Before anything derives its stream from it: a --seed run differs only in the random draws.
    if (seed_override) s.seed = *seed_override;
    t.finish();
  }
  read_vehicle(root, s);
  if (auto a = root.optional_table("actuators")) {
    // The keys, units, ranges and defaults of the autopilot configuration's [actuators]: both
    // sides step the same model (control/actuator_model/).
    if (auto p = a->optional_table("stern_plane")) {
      auto& v = s.servo;
      v.limit_rad = p->number_or("limit_rad", v.limit_rad, 0.0, 1.6);
      v.rate_limit_rad_per_s = p->number_or("rate_limit_rad_per_s", v.rate_limit_rad_per_s, 0.0, 100.0);
      v.time_constant_s = p->number_or("time_constant_s", v.time_constant_s, 0.0, 10.0);
      v.gain = p->number_or("gain", v.gain, 0.0, 10.0);
      v.deadband_rad = p->number_or("deadband_rad", v.deadband_rad, 0.0, 0.2);
      p->finish();
    }
    if (auto p = a->optional_table("thruster")) {
      auto& v = s.thruster;
      v.time_constant_s = p->number_or("time_constant_s", v.time_constant_s, 0.0, 60.0);
      v.gain = p->number_or("gain", v.gain, 0.0, 10.0);
      v.rpm_min = p->number_or("rpm_min", v.rpm_min, -1e5, 1e5);
      v.rpm_max = p->number_or("rpm_max", v.rpm_max, -1e5, 1e5);
      if (!(v.rpm_max > v.rpm_min)) {
        p->fail("rpm_max", "not above rpm_min", "> rpm_min (" + TomlReader::number_text(v.rpm_min) + ")");
      }
      p->finish();
    }
    a->finish();
  }
  {
    using namespace state_index;
    TomlReader t = root.table("initial");
    const bool linear = s.vehicle.kind == "linear";
    const double u0 = linear ? s.vehicle.linear.speed_m_s : 0.0;
    s.initial_state[u] = t.number_or("u_m_s", u0, -5.0, 20.0);
    if (linear && std::abs(s.initial_state[u] - u0) > 1e-12) {
      t.fail("u_m_s", "not the linear model's speed", "the linear model's speed_m_s = " + TomlReader::number_text(u0));
    }
    s.initial_state[w] = t.number_or("w_m_s", 0.0, -5.0, 5.0);
    s.initial_state[q] = t.number_or("q_rad_s", 0.0, -3.0, 3.0);
    s.initial_state[x] = t.number_or("x_m", 0.0, -1e7, 1e7);
    s.initial_state[z] = t.number("z_m", -1.0, 11000.0);
    s.initial_state[theta] = t.number_or("theta_rad", 0.0, -1.5, 1.5);
    s.initial_plane_rad = t.number_or("plane_rad", 0.0, -s.servo.limit_rad, s.servo.limit_rad);
    s.initial_rpm = t.number_or("rpm", 0.0, s.thruster.rpm_min, s.thruster.rpm_max);
    t.finish();
  }
  double water_density = 0, atmosphere = 0;
  read_environment(root, s, water_density, atmosphere);
  read_sensors(root, s, water_density, atmosphere);
  if (auto m = root.optional_table("mission")) {
    double last = -kInf;
    for (TomlReader& sp : m->tables("setpoint")) {
      MissionSetpoint p;
      p.t_s = sp.number("t_s", 0.0, 1e7);
      if (p.t_s <= last) sp.fail("t_s", "not later than the previous set point", "> " + TomlReader::number_text(last) + " s");
      last = p.t_s;
      auto opt = [&](const char* key, double lo, double hi) -> std::optional<double> {
        if (!sp.has(key)) return std::nullopt;
        return sp.number(key, lo, hi);
      };
      p.depth_m = opt("depth_m", 0.0, 11000.0);
      p.altitude_m = opt("altitude_m", 0.0, 1000.0);
      p.pitch_rad = opt("pitch_rad", -1.0, 1.0);
      p.speed_m_s = opt("speed_m_s", 0.0, 20.0);
      p.rpm = opt("rpm", -1e5, 1e5);
      if (sp.has("mode")) {
        const std::string mode = sp.choice("mode", {"depth", "altitude", "pitch", "surface", "abort"});
        p.mode = mode == "depth"      ? MissionMode::depth
                 : mode == "altitude" ? MissionMode::altitude
                 : mode == "pitch"    ? MissionMode::pitch
                 : mode == "surface"  ? MissionMode::surface
                                      : MissionMode::abort;
      }
      sp.finish();
      s.mission.push_back(p);
    }
    m->finish();
  }
  s.faults = read_faults(root, s.duration_s, s.seed);
  s.expect = read_expect(root);
  // Which autopilot configuration (and optionally which law) the scenario is flown with. Read
  // by tools/sil and by divepilot-sim --bus memory; the simulator itself does not use it.
  if (auto a = root.optional_table("autopilot")) {
    const std::string cfg = a->text("config");
    s.autopilot_config = (std::filesystem::path(a->defining_file("config")).parent_path() / cfg).lexically_normal().string();
    if (!std::filesystem::exists(s.autopilot_config)) {
      a->fail("config", "no such file (" + s.autopilot_config + ")", "a divepilot configuration file, relative to the folder of the file that sets it");
    }
    s.autopilot_law = a->choice_or("law", "", divepilot::app::config::law_names(), "not a law of this build");  // "": the configuration's
    a->finish();
  }
  root.finish();
  return s;
}

}  // namespace divepilot::sil
