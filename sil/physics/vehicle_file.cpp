#include "physics/vehicle_file.hpp"

#include <algorithm>
#include <cmath>

#include "physics/random.hpp"
#include "physics/remus100_vehicle.hpp"
#include "physics/toml_reader.hpp"

namespace divepilot::sil {
namespace {

using Member = double Remus100Parameters::*;

struct Coefficient {
  const char* key;
  Member member;
  double lo;
  double hi;
};

// Sign-checked ranges: a derivative of the wrong sign is the commonest transcription error, and a
// magnitude 10× off (Zww −131 vs −1310) still passes, so the ranges are deliberately wide.
constexpr Coefficient kAddedMass[] = {
    {"Xudot", &Remus100Parameters::Xudot, -1e4, 0.0}, {"Zwdot", &Remus100Parameters::Zwdot, -1e5, 0.0},
    {"Zqdot", &Remus100Parameters::Zqdot, -1e4, 1e4}, {"Mwdot", &Remus100Parameters::Mwdot, -1e4, 1e4},
    {"Mqdot", &Remus100Parameters::Mqdot, -1e5, 0.0}};
constexpr Coefficient kDrag[] = {
    {"Xuu", &Remus100Parameters::Xuu, -1e4, 0.0}, {"Zww", &Remus100Parameters::Zww, -1e5, 0.0},
    {"Zqq", &Remus100Parameters::Zqq, -1e5, 1e5}, {"Mww", &Remus100Parameters::Mww, -1e5, 1e5},
    {"Mqq", &Remus100Parameters::Mqq, -1e6, 0.0}};
constexpr Coefficient kLift[] = {
    {"Xwq", &Remus100Parameters::Xwq, -1e5, 1e5}, {"Xqq", &Remus100Parameters::Xqq, -1e5, 1e5},
    {"Zuw", &Remus100Parameters::Zuw, -1e5, 1e5}, {"Zuq", &Remus100Parameters::Zuq, -1e5, 1e5},
    {"Muw", &Remus100Parameters::Muw, -1e5, 1e5}, {"Muq", &Remus100Parameters::Muq, -1e5, 1e5}};
constexpr Coefficient kFins[] = {{"Zuuds", &Remus100Parameters::Zuuds, -1e5, 1e5},
                                 {"Muuds", &Remus100Parameters::Muuds, -1e5, 1e5}};

template <std::size_t N>
void read_group(TomlReader& parent, const char* table, const Coefficient (&group)[N], Remus100Parameters& p) {
  TomlReader t = parent.table(table);
  for (const Coefficient& c : group) p.*c.member = t.number(c.key, c.lo, c.hi);
  t.finish();
}

Remus100Parameters read_remus100(TomlReader& root) {
  Remus100Parameters p;
  {
    TomlReader t = root.table("mass_properties");
    p.mass_kg = t.number("mass_kg", 1e-3, 1e6);
    p.weight_N = t.number("weight_N", 1e-3, 1e7);
    p.buoyancy_N = t.number("buoyancy_N", 1e-3, 1e7);
    p.Iyy_kg_m2 = t.number("Iyy_kg_m2", 1e-6, 1e7);
    p.xG_m = t.number("xG_m", -10.0, 10.0);
    p.zG_m = t.number("zG_m", -10.0, 10.0);
    p.xB_m = t.number("xB_m", -10.0, 10.0);
    p.zB_m = t.number("zB_m", -10.0, 10.0);
    p.length_m = t.number("length_m", 0.1, 100.0);
    p.diameter_m = t.number("diameter_m", 0.01, 20.0);
    t.finish();
    const double g_implied = p.weight_N / p.mass_kg;
    if (g_implied < 9.7 || g_implied > 9.9) {
      t.fail("weight_N", "inconsistent with mass_kg (W/m = " + TomlReader::number_text(g_implied) + " m/s^2)",
             "weight_N / mass_kg in 9.7 .. 9.9 m/s^2");
    }
  }
  read_group(root, "added_mass", kAddedMass, p);
  read_group(root, "drag", kDrag, p);
  read_group(root, "lift", kLift, p);
  read_group(root, "fins", kFins, p);
  {
    TomlReader t = root.table("propeller");
    (void)t.choice("law", {"n_abs_n"});
    p.thrust_coeff = t.number("thrust_coeff", 0.0, 1e3);
    t.finish();
  }
  return p;
}

LinearModelMatrices read_linear(TomlReader& root) {
  TomlReader t = root.table("linear");
  const double U = t.number("speed_m_s", 0.0, 50.0);
  LinearModelMatrices m;
  if (t.has("A") || t.has("B")) {
    constexpr const char* kRows = "4 rows of 4 numbers within 1e6 (states [w, q, theta, z])";
    const toml::array* rows = t.array("A");
    if (!rows || rows->size() != 4) t.fail("A", "not 4 rows", kRows);
    for (std::size_t i = 0; i < 4; ++i) {
      const toml::array* r = rows->get(i)->as_array();
      if (!r || r->size() != 4) t.fail("A", "row " + std::to_string(i) + " has not 4 numbers", kRows);
      for (std::size_t j = 0; j < 4; ++j) {
        const auto v = r->get(j)->value<double>();
        if (!v || !std::isfinite(*v) || std::abs(*v) > 1e6) {
          t.fail("A", "element [" + std::to_string(i) + "][" + std::to_string(j) + "] is not a number within 1e6", kRows);
        }
        m.A(static_cast<int>(i), static_cast<int>(j)) = *v;
      }
    }
    const std::vector<double> b = t.numbers("B", 4, 4, -1e6, 1e6);
    for (int i = 0; i < 4; ++i) m.b[i] = b[static_cast<std::size_t>(i)];
    m.speed_m_s = U;
  } else {
    m = linear_model_from_pitch(t.number("a1", -1e3, 1e3), t.number("a2", -1e3, 1e3),
                                t.number("b", -1e3, 1e3), U);
  }
  t.finish();
  return m;
}

const char* kLinearRows[2] = {"w", "q"};
const char* kLinearCols[4] = {"w", "q", "theta", "z"};

}  // namespace

std::span<const CoefficientName> remus100_coefficient_names() noexcept {
  static constexpr CoefficientName names[] = {
      {"Xudot", &Remus100Parameters::Xudot}, {"Zwdot", &Remus100Parameters::Zwdot},
      {"Zqdot", &Remus100Parameters::Zqdot}, {"Mwdot", &Remus100Parameters::Mwdot},
      {"Mqdot", &Remus100Parameters::Mqdot}, {"Xuu", &Remus100Parameters::Xuu},
      {"Zww", &Remus100Parameters::Zww},     {"Zqq", &Remus100Parameters::Zqq},
      {"Mww", &Remus100Parameters::Mww},     {"Mqq", &Remus100Parameters::Mqq},
      {"Xwq", &Remus100Parameters::Xwq},     {"Xqq", &Remus100Parameters::Xqq},
      {"Zuw", &Remus100Parameters::Zuw},     {"Zuq", &Remus100Parameters::Zuq},
      {"Muw", &Remus100Parameters::Muw},     {"Muq", &Remus100Parameters::Muq},
      {"Zuuds", &Remus100Parameters::Zuuds}, {"Muuds", &Remus100Parameters::Muuds},
      // Cristi1990 perturbs (zG − zB) in its robustness runs; scale-only (random_percent leaves it)
      {"zG_m", &Remus100Parameters::zG_m}};
  return names;
}

VehicleDescription load_vehicle_file(const std::string& path) {
  const toml::table root_table = TomlReader::parse_file(path);
  TomlReader root(root_table, path, "");
  VehicleDescription d;
  d.file = path;
  d.kind = root.choice("model", {"remus100", "linear"});
  d.name = root.text("name");
  (void)root.text_or("source", "");  // free text: where the numbers come from
  if (d.kind == "remus100") {
    d.remus100 = read_remus100(root);
  } else {
    d.linear = read_linear(root);
  }
  root.finish();
  return d;
}

VehicleDescription perturbed(const VehicleDescription& d, const Perturbation& p) {
  VehicleDescription out = d;
  Random rng(p.seed);
  auto jitter = [&](double& c) {
    c *= p.factor;
    if (p.random_percent > 0.0) c *= 1.0 + p.random_percent / 100.0 * (2.0 * rng.uniform() - 1.0);
  };
  if (d.kind == "remus100") {
    for_each_hydrodynamic_coefficient(out.remus100, jitter);
    for (const auto& [name, f] : p.scale) {
      const auto names = remus100_coefficient_names();
      const auto it = std::find_if(names.begin(), names.end(), [&](const CoefficientName& c) { return name == c.name; });
      if (it == names.end()) throw ConfigError("scale." + name + " is not a coefficient of a remus100 model; accepted the names of its [added_mass], [drag], [lift] and [fins] keys");
      out.remus100.*(it->member) *= f;
    }
  } else {
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 4; ++j) jitter(out.linear.A(i, j));
      jitter(out.linear.b[i]);
    }
    for (const auto& [name, f] : p.scale) {
      bool found = false;
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 4; ++j) {
          if (name == std::string("A_") + kLinearRows[i] + "_" + kLinearCols[j]) {
            out.linear.A(i, j) *= f;
            found = true;
          }
        }
        if (name == std::string("b_") + kLinearRows[i]) {
          out.linear.b[i] *= f;
          found = true;
        }
      }
      if (!found) throw ConfigError("scale." + name + " is not a coefficient of a linear model; accepted A_w_w .. A_q_z, b_w, b_q");
    }
  }
  return out;
}

std::unique_ptr<VehicleModel> make_vehicle(const VehicleDescription& d) {
  if (d.kind == "remus100") return std::make_unique<Remus100Vehicle>(d.remus100);
  return std::make_unique<LinearVehicle>(d.linear);
}

}  // namespace divepilot::sil
