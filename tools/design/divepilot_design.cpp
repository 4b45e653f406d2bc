// divepilot-design: the gain-design calculator engineers run before flashing. It calls the same
// flight functions the autopilot calls at initialisation (firmware/core, model, control), so the
// printed gains are the ones the vehicle will compute from the same model and poles.
//
// Exit status: 0 success, 2 bad input (named field, bad value, accepted range), 1 internal error.

#include <cmath>
#include <complex>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Eigenvalues>

#include "app/cli_checks.hpp"
#include "app/config/autopilot_config.hpp"
#include "control/observer/luenberger_observer.hpp"
#include "control/smc/sliding_mode_design.hpp"
#include "core/observer_gain.hpp"
#include "model/arx_model.hpp"
#include "physics/toml_reader.hpp"
#include "physics/linearise.hpp"

namespace {

using namespace divepilot;

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::complex<double> parse_pole(const std::string& field, const std::string& text) {
  // "x", "x+yi", "x-yi" (no spaces).
  std::size_t used = 0;
  double re = 0.0;
  try {
    re = std::stod(text, &used);
  } catch (const std::exception&) {
    throw BadInput(field + ": '" + text + "' is not a number (accepted: real or a+bi, e.g. -0.3+0.2i)");
  }
  if (used == text.size()) return {re, 0.0};
  const std::string rest = text.substr(used);
  if (rest.size() >= 2 && rest.back() == 'i' && (rest[0] == '+' || rest[0] == '-')) {
    try {
      std::size_t used_im = 0;
      const std::string im_text = rest.substr(0, rest.size() - 1);
      const double im = std::stod(im_text, &used_im);
      if (used_im == im_text.size()) return {re, im};
    } catch (const std::exception&) {
    }
  }
  throw BadInput(field + ": '" + text + "' is not a pole (accepted: real or a+bi, e.g. -0.3+0.2i)");
}

// `open`: every real part < 0 (an observer's error must decay); else <= 0 (the SMC keeps one at 0).
core::Poles<3> parse_poles(const std::string& field, const std::string& text, bool open) {
  std::vector<std::complex<double>> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(parse_pole(field, item));
  if (v.size() != 3) {
    throw BadInput(field + ": '" + text + "' has " + std::to_string(v.size()) +
                   " poles (accepted: exactly 3, comma-separated)");
  }
  for (const auto& p : v) {
    if (!std::isfinite(p.real()) || !std::isfinite(p.imag())) {
      throw BadInput(field + ": '" + text + "' contains a non-finite pole (accepted: finite values)");
    }
    if (p.real() > 0.0 || (open && p.real() == 0.0)) {
      throw BadInput(field + ": '" + text + "' contains an unstable pole (accepted: real parts " +
                     (open ? "< 0" : "<= 0") + ")");
    }
  }
  return {v[0], v[1], v[2]};
}

void check_finite(const char* field, double v, const char* accepted) {
  if (!std::isfinite(v)) {
    throw BadInput(std::string(field) + ": value " + std::to_string(v) + " (accepted: " + accepted + ")");
  }
}

std::string fmt(double v) {
  if (v == 0.0) v = 0.0;  // print -0 as 0
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
std::string fmt(std::complex<double> v) {
  if (std::abs(v.imag()) < 1e-12 * (1.0 + std::abs(v.real()))) return fmt(v.real());
  return fmt(v.real()) + (v.imag() < 0 ? "-" : "+") + fmt(std::abs(v.imag())) + "i";
}
template <class Vec>
std::string fmt_vec(const Vec& v, bool json) {
  std::string s = "[";
  for (int i = 0; i < static_cast<int>(v.size()); ++i) {
    if (i) s += ", ";
    s += json ? fmt(v(i)) : fmt(v(i));
  }
  return s + "]";
}
std::string fmt_cplx_json(std::complex<double> v) {
  return "{\"re\": " + fmt(v.real()) + ", \"im\": " + fmt(v.imag()) + "}";
}
template <class Range>
std::string fmt_poles(const Range& poles, bool json) {
  std::string s = "[";
  bool first = true;
  for (const auto& p : poles) {
    if (!first) s += ", ";
    first = false;
    s += json ? fmt_cplx_json(p) : fmt(p);
  }
  return s + "]";
}

std::vector<std::complex<double>> eigenvalues(const model::StateMatrix& m) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(m)};  // dynamic size builds far faster
  std::vector<std::complex<double>> v;
  for (int i = 0; i < 3; ++i) v.push_back(es.eigenvalues()(i));
  return v;
}

// The 4-state design model as an autopilot configuration table. The speed range is a stated
// choice: the Jacobian's hydrodynamic terms scale with U and U^2, so at +-15 % of the trim speed
// they are up to ~30 % off, about what the observer's poles tolerate.
std::string heave_pitch_section(const sil::Linearisation& lin, const std::string& vehicle_path) {
  const auto g = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  const double u = lin.model.speed_m_s;
  std::string s = "# divepilot-design --vehicle " + vehicle_path + " --speed " + g(u) +
                  " --emit-config\n# x = [w m/s, q rad/s, theta rad, z m down], x' = a x + b delta\n"
                  "[vehicle.heave_pitch_model]\na = [\n";
  for (int i = 0; i < 4; ++i) {
    s += "  [" + g(lin.model.A(i, 0)) + ", " + g(lin.model.A(i, 1)) + ", " + g(lin.model.A(i, 2)) + ", " +
         g(lin.model.A(i, 3)) + "],\n";
  }
  s += "]\nb = [" + g(lin.model.b(0)) + ", " + g(lin.model.b(1)) + ", " + g(lin.model.b(2)) + ", " +
       g(lin.model.b(3)) + "]\n";
  s += "speed_m_s = " + g(u) + "\nmin_speed_m_s = " + g(0.85 * u) + "\nmax_speed_m_s = " + g(1.15 * u) + "\n";
  return s;
}

[[noreturn]] void design_failure(const char* what, const core::DesignStatus& st) {
  throw BadInput(std::string(what) + ": " + st.message);
}

int run(int argc, char** argv) {
  CLI::App app{
      "divepilot-design: sliding-mode and observer gains for the linear dive-plane model of\n"
      "Cristi, Papoulias & Healey (1990): x = [q, theta, z], q' = -a1 q - a2 theta + b delta,\n"
      "theta' = q, z' = -U0 theta. Prints k (eig(A - b k) = poles), the sliding surface s (left\n"
      "null vector of A - b k, scaled to s_q = 1), s^T b, the closed-loop eigenvalues and the\n"
      "observer gains. With --arx, prints the ARX model's poles/zero and the continuous model.\n"
      "Example: divepilot-design --a1 0.7 --a2 0.03 --b -0.035 --U0 6 --poles 0,-0.25,-0.27\n"
      "Exit status: 0 ok, 2 bad input (the message names the field and the accepted range)."};
  std::string config_path;
  std::optional<double> a1, a2, b, u0, period;
  std::string poles_text, observer_poles_text, measured_text, arx_text;
  bool json = false;
  app.add_option("--config", config_path,
                 "autopilot TOML file ([vehicle.linear_model], [smc], [observer], [cycle]); the other "
                 "options override it");
  app.add_option("--a1", a1, "pitch damping a1, 1/s (default 0.7)");
  app.add_option("--a2", a2, "restoring coefficient a2, 1/s^2 (default 0.03)");
  app.add_option("--b", b, "plane effectiveness b, 1/(s^2 rad), non-zero (default -0.035)");
  app.add_option("--U0", u0, "forward speed, length unit/s, > 0 (default 6)");
  app.add_option("--poles", poles_text,
                 "3 sliding-mode closed-loop poles, 1/s, one of them 0, e.g. 0,-0.25,-0.27 "
                 "(complex as a+bi)");
  app.add_option("--observer-poles", observer_poles_text,
                 "3 observer poles, 1/s (default from config or -4.5,-4.75,-4.95)");
  app.add_option("--measured", measured_text,
                 "observer outputs: comma list of q,theta,z (default z: depth only)");
  app.add_option("--period", period, "cycle / ARX sample period, s, in (0, 1] (default 0.02)");
  app.add_option("--arx", arx_text,
                 "ARX pitch-rate model a1,a2,b1,b2 of q(k)=a1 q(k-1)+a2 q(k-2)+b1 d(k-1)+b2 d(k-2): "
                 "print poles, zero and (with the period) the continuous model");
  std::string vehicle_path;
  std::optional<double> speed;
  app.add_option("--vehicle", vehicle_path,
                 "vehicle file of the simulator (sil/vehicles/*.toml): print its Jacobian linearisation "
                 "at --speed (A, b on [w, q, theta, z], eigenvalues, depth-from-plane poles and zeros) "
                 "and the reduced pitch model; with --poles, design on that reduced model");
  app.add_option("--speed", speed, "trim speed for --vehicle, m/s, > 0");
  app.add_flag("--json", json, "print JSON instead of text");
  bool emit_config = false;
  app.add_flag("--emit-config", emit_config,
               "with --vehicle: print the [vehicle.heave_pitch_model] table of an autopilot configuration "
               "(observer.model = \"4state\") for that linearisation, valid within +-15 % of --speed");
  divepilot::app::cli::add_version_flag(app, "divepilot-design");
  if (const auto done = divepilot::app::cli::parse(app, argc, argv, "divepilot-design")) return *done;

  app::config::AutopilotConfig cfg;
  if (!config_path.empty()) {
    const auto r = app::config::load_autopilot_config(config_path, cfg);
    if (!r.ok) throw BadInput(r.message);
  }
  // A simulator vehicle file gives the design model: the same file the SIL flies, linearised by
  // the simulator's own code.
  std::string linearisation;
  if (speed && vehicle_path.empty()) throw BadInput("--speed: only with --vehicle");
  if (emit_config && (vehicle_path.empty() || json || !poles_text.empty())) {
    throw BadInput("--emit-config: only with --vehicle and --speed, without --json or --poles");
  }
  if (!vehicle_path.empty()) {
    if (!speed || !(*speed > 0.0) || !std::isfinite(*speed)) {
      throw BadInput("--speed: " + (speed ? "value " + fmt(*speed) : std::string("missing")) +
                     " (accepted: with --vehicle, the trim speed in m/s, > 0)");
    }
    sil::Linearisation lin;
    try {
      lin = sil::linearise_vehicle_file(vehicle_path, *speed);
    } catch (const sil::ConfigError& e) {
      throw BadInput(e.what());
    }
    if (emit_config) {
      std::cout << heave_pitch_section(lin, vehicle_path);
      return 0;
    }
    linearisation = json ? sil::format_linearisation_json(lin) : sil::format_linearisation_text(lin);
    while (!linearisation.empty() && linearisation.back() == '\n') linearisation.pop_back();
    if (poles_text.empty()) {
      std::cout << linearisation << "\n";
      return 0;
    }
    cfg.model = model::DivePlaneModel{lin.pitch.a1, lin.pitch.a2, lin.pitch.b, lin.pitch.speed_m_s};
  }
  if (a1) cfg.model.a1 = *a1;
  if (a2) cfg.model.a2 = *a2;
  if (b) cfg.model.b = *b;
  if (u0) cfg.model.u0 = *u0;
  if (period) cfg.cycle_period_s = *period;
  check_finite("--a1", cfg.model.a1, "finite, 1/s");
  check_finite("--a2", cfg.model.a2, "finite, 1/s^2");
  check_finite("--b", cfg.model.b, "finite and non-zero, 1/(s^2 rad)");
  if (cfg.model.b == 0.0) throw BadInput("--b: value 0 makes (A, b) not controllable (accepted: non-zero)");
  if (!(cfg.model.u0 > 0.0) || !std::isfinite(cfg.model.u0)) {
    throw BadInput("--U0: value " + fmt(cfg.model.u0) + " (accepted: > 0, length unit/s)");
  }
  if (!(cfg.cycle_period_s > 0.0 && cfg.cycle_period_s <= 1.0)) {
    throw BadInput("--period: value " + fmt(cfg.cycle_period_s) + " (accepted: 0 < T <= 1 s)");
  }
  // Given but empty is an error, not the default: a script that lost its value must not design on it.
  if (app.count("--poles") != 0) cfg.params<control::SmcLaw>().poles = parse_poles("--poles", poles_text, false);
  if (app.count("--observer-poles") != 0) cfg.observer_poles = parse_poles("--observer-poles", observer_poles_text, true);
  if (app.count("--measured") != 0 && measured_text.empty()) {
    throw BadInput("--measured: empty (accepted: comma list of q, theta, z)");
  }
  if (!measured_text.empty()) {
    control::MeasuredChannels ch = cfg.measured;
    ch.pitch_rate = ch.pitch = ch.depth = false;
    std::stringstream ss(measured_text);
    std::string item;
    while (std::getline(ss, item, ',')) {
      if (item == "q") ch.pitch_rate = true;
      else if (item == "theta") ch.pitch = true;
      else if (item == "z") ch.depth = true;
      else throw BadInput("--measured: '" + item + "' (accepted: comma list of q, theta, z)");
    }
    cfg.measured = ch;
  }

  std::ostringstream out;
  const bool arx_mode = !arx_text.empty();
  if (arx_mode) {
    std::vector<double> v;
    std::stringstream ss(arx_text);
    std::string item;
    while (std::getline(ss, item, ',')) {
      try {
        std::size_t used = 0;
        v.push_back(std::stod(item, &used));
        if (used != item.size()) throw std::invalid_argument(item);
      } catch (const std::exception&) {
        throw BadInput("--arx: '" + item + "' is not a number (accepted: a1,a2,b1,b2)");
      }
    }
    if (v.size() != 4) throw BadInput("--arx: '" + arx_text + "' (accepted: exactly 4 numbers a1,a2,b1,b2)");
    const model::ArxModel arx{v[0], v[1], v[2], v[3]};
    const model::ArxPoles p = model::arx_poles(arx);
    const double zero = model::arx_zero(arx);
    model::ContinuousFromArx c;
    const auto st = model::arx_to_continuous(arx, cfg.cycle_period_s, cfg.model.u0, c);
    if (json) {
      out << "{\n  \"arx\": {\"a1\": " << fmt(arx.a1) << ", \"a2\": " << fmt(arx.a2) << ", \"b1\": "
          << fmt(arx.b1) << ", \"b2\": " << fmt(arx.b2) << "},\n  \"period_s\": " << fmt(cfg.cycle_period_s)
          << ",\n  \"poles\": [" << fmt_cplx_json(p.p1) << ", " << fmt_cplx_json(p.p2) << "],\n  \"zero\": "
          << (std::isfinite(zero) ? fmt(zero) : "null") << ",\n  \"continuous\": ";
      if (st.ok()) {
        out << "{\"a1\": " << fmt(c.model.a1) << ", \"a2\": " << fmt(c.model.a2) << ", \"b\": "
            << fmt(c.model.b) << ", \"poles\": [" << fmt_cplx_json(c.s1) << ", " << fmt_cplx_json(c.s2)
            << "], \"structural_residual_b1_plus_b2\": " << fmt(c.structural_residual) << "}\n}\n";
      } else {
        out << "null,\n  \"continuous_error\": \"" << st.message << "\"\n}\n";
      }
    } else {
      out << "ARX model q(k) = " << fmt(arx.a1) << " q(k-1) + " << fmt(arx.a2) << " q(k-2) + "
          << fmt(arx.b1) << " d(k-1) + " << fmt(arx.b2) << " d(k-2), T = " << fmt(cfg.cycle_period_s)
          << " s\n  poles (z^2 - a1 z - a2 = 0): " << fmt(p.p1) << ", " << fmt(p.p2)
          << "\n  zero (b1 z + b2 = 0):        " << (std::isfinite(zero) ? fmt(zero) : "none (b1 = 0)") << "\n";
      if (st.ok()) {
        out << "continuous model (s = ln z / T, gain by ZOH inverse / low-frequency slope):\n"
            << "  a1 = " << fmt(c.model.a1) << " 1/s, a2 = " << fmt(c.model.a2) << " 1/s^2, b = "
            << fmt(c.model.b) << " 1/(s^2 rad)\n  poles: " << fmt(c.s1) << ", " << fmt(c.s2)
            << " 1/s\n  b1 + b2 = " << fmt(c.structural_residual)
            << " (DC pitch-rate gain the continuous model cannot represent)\n";
      } else {
        out << "continuous model: not available: " << st.message << "\n";
      }
    }
    std::cout << out.str();
    if (!st.ok()) return 2;
    return 0;
  }

  control::SlidingModeDesign d;
  if (const auto st = control::design_sliding_mode(cfg.model, cfg.params<control::SmcLaw>().poles, d); !st.ok()) {
    design_failure("--poles/model", st);
  }
  const auto cl = eigenvalues(d.a - d.b * d.k);
  const model::StateRow c_row = cfg.measured.weights.cwiseProduct(
      model::StateVector(cfg.measured.pitch_rate ? 1.0 : 0.0, cfg.measured.pitch ? 1.0 : 0.0,
                         cfg.measured.depth ? 1.0 : 0.0)).transpose();
  model::StateVector l_cont;
  if (const auto st = core::observer_gain<3>(d.a, c_row, cfg.observer_poles, l_cont); !st.ok()) {
    design_failure("--observer-poles/--measured", st);
  }
  control::ObserverDesign od;
  if (const auto st = control::design_observer(cfg.model, cfg.measured, cfg.observer_poles,
                                               cfg.cycle_period_s, od);
      !st.ok()) {
    design_failure("--observer-poles/--measured/--period", st);
  }
  const auto obs_cont = eigenvalues(d.a - l_cont * c_row);
  const auto obs_disc = eigenvalues((model::StateMatrix::Identity() - od.m * od.c) * od.ad);
  std::string measured;
  if (cfg.measured.pitch_rate) measured += "q,";
  if (cfg.measured.pitch) measured += "theta,";
  if (cfg.measured.depth) measured += "z,";
  measured.pop_back();
  if (json) {
    out << "{\n  \"model\": {\"a1\": " << fmt(cfg.model.a1) << ", \"a2\": " << fmt(cfg.model.a2)
        << ", \"b\": " << fmt(cfg.model.b) << ", \"U0\": " << fmt(cfg.model.u0) << "},\n"
        << "  \"poles\": " << fmt_poles(cfg.params<control::SmcLaw>().poles, true) << ",\n"
        << "  \"k\": " << fmt_vec(d.k, true) << ",\n"
        << "  \"s\": " << fmt_vec(d.s, true) << ",\n"
        << "  \"sTb\": " << fmt(d.s_t_b) << ",\n"
        << "  \"closed_loop_eigenvalues\": " << fmt_poles(cl, true) << ",\n"
        << "  \"observer\": {\n    \"measured\": \"" << measured << "\",\n"
        << "    \"poles\": " << fmt_poles(cfg.observer_poles, true) << ",\n"
        << "    \"continuous_gain_L\": " << fmt_vec(l_cont, true) << ",\n"
        << "    \"continuous_error_eigenvalues\": " << fmt_poles(obs_cont, true) << ",\n"
        << "    \"period_s\": " << fmt(cfg.cycle_period_s) << ",\n"
        << "    \"discrete_prediction_gain_Lp\": " << fmt_vec(od.lp, true) << ",\n"
        << "    \"discrete_current_gain_M\": " << fmt_vec(od.m, true) << ",\n"
        << "    \"discrete_error_eigenvalues\": " << fmt_poles(obs_disc, true) << "\n  }\n}\n";
  } else {
    out << "model: a1 = " << fmt(cfg.model.a1) << " 1/s, a2 = " << fmt(cfg.model.a2)
        << " 1/s^2, b = " << fmt(cfg.model.b) << " 1/(s^2 rad), U0 = " << fmt(cfg.model.u0) << "\n"
        << "sliding-mode poles: " << fmt_poles(cfg.params<control::SmcLaw>().poles, false) << "\n"
        << "k   = " << fmt_vec(d.k, false) << "   (eig(A - b k) = poles)\n"
        << "law: delta = " << fmt(-d.k(0)) << " q + " << fmt(-d.k(1)) << " theta + " << fmt(-d.k(2))
        << " z " << (d.s_t_b < 0 ? "+" : "-") << " kn satsgn(sigma/phi)\n"
        << "s   = " << fmt_vec(d.s, false) << "   (sigma = s^T x, s^T (A - b k) = 0)\n"
        << "s^T b = " << fmt(d.s_t_b) << "\n"
        << "closed-loop eigenvalues: " << fmt_poles(cl, false) << "\n"
        << "observer (measured " << measured << "), poles " << fmt_poles(cfg.observer_poles, false) << ":\n"
        << "  continuous L = " << fmt_vec(l_cont, false) << ", eig(A - L c) = " << fmt_poles(obs_cont, false)
        << "\n  discrete, T = " << fmt(cfg.cycle_period_s) << " s: Lp = " << fmt_vec(od.lp, false)
        << ", M = " << fmt_vec(od.m, false) << "\n  discrete error eigenvalues = "
        << fmt_poles(obs_disc, false) << " (= e^(p T))\n";
  }
  if (linearisation.empty()) {
    std::cout << out.str();
  } else if (json) {
    std::string design = out.str();
    while (!design.empty() && design.back() == '\n') design.pop_back();
    std::cout << "{\"linearisation\": " << linearisation << ",\n\"design\": " << design << "}\n";
  } else {
    std::cout << linearisation << "\n\ndesign on the reduced pitch model:\n" << out.str();
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const BadInput& e) {
    std::cerr << "divepilot-design: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "divepilot-design: internal error: " << e.what() << "\n";
    return 1;
  }
}
