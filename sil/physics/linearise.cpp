#include "physics/linearise.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "physics/toml_reader.hpp"
#include "physics/vehicle_file.hpp"

namespace divepilot::sil {
namespace {

void sort_by_real(std::vector<std::complex<double>>& v) {
  std::sort(v.begin(), v.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
}

// Characteristic polynomial det(sI − A) = s⁴ + p3 s³ + p2 s² + p1 s + p0 by Faddeev-LeVerrier;
// returns {p0, p1, p2, p3, 1}.
std::vector<double> characteristic_polynomial(const Eigen::Matrix4d& A) {
  std::vector<double> p(5, 0.0);
  p[4] = 1.0;
  Eigen::Matrix4d Mk = Eigen::Matrix4d::Identity();
  for (int k = 1; k <= 4; ++k) {
    const Eigen::Matrix4d AM = A * Mk;
    const double ck = -AM.trace() / k;
    p[static_cast<std::size_t>(4 - k)] = ck;
    Mk = AM + ck * Eigen::Matrix4d::Identity();
  }
  return p;
}

std::string complex_text(std::complex<double> c) {
  char buf[64];
  if (std::abs(c.imag()) < 1e-9) {
    std::snprintf(buf, sizeof buf, "%.4f", c.real());
  } else {
    std::snprintf(buf, sizeof buf, "%.4f %c %.4fi", c.real(), c.imag() < 0 ? '-' : '+',
                  std::abs(c.imag()));
  }
  return buf;
}

std::string json_complex_list(const std::vector<std::complex<double>>& v) {
  std::string s = "[";
  char buf[96];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s[%.9g, %.9g]", i ? ", " : "", v[i].real(), v[i].imag());
    s += buf;
  }
  return s + "]";
}

}  // namespace

std::vector<std::complex<double>> polynomial_roots(const std::vector<double>& coeffs) {
  const int n = static_cast<int>(coeffs.size()) - 1;
  std::vector<std::complex<double>> roots;
  if (n < 1) return roots;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    companion(0, i) = -coeffs[static_cast<std::size_t>(n - 1 - i)] / coeffs[static_cast<std::size_t>(n)];
  }
  for (int i = 1; i < n; ++i) companion(i, i - 1) = 1.0;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(companion);
  for (int i = 0; i < n; ++i) roots.push_back(es.eigenvalues()[i]);
  sort_by_real(roots);
  return roots;
}

namespace {

// Eigenvalues, z/δ zeros and gain of a 4-state model (shared by both vehicle kinds).
void analyse(Linearisation& lin) {
  // Dynamic size: the one EigenSolver instantiation of this file (a fixed 4x4 one doubles its build time).
  const Eigen::EigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(lin.model.A)};
  lin.eigenvalues.clear();
  for (int i = 0; i < 4; ++i) lin.eigenvalues.push_back(es.eigenvalues()[i]);
  sort_by_real(lin.eigenvalues);

  // Numerator of c(sI − A)⁻¹b from the Markov parameters cAᵏb and det(sI − A) (exact for SISO):
  // n(s) = Σ_k n_k s^k with n_3 = cb, n_2 = cAb + p3 cb, n_1 = cA²b + p3 cAb + p2 cb, ...
  const std::vector<double> pc = characteristic_polynomial(lin.model.A);
  const Eigen::RowVector4d c(0, 0, 0, 1);
  double markov[4];
  Eigen::Vector4d Akb = lin.model.b;
  for (double& mk : markov) {
    mk = c * Akb;
    Akb = lin.model.A * Akb;
  }
  std::vector<double> num(4, 0.0);  // low order first
  for (int k = 0; k < 4; ++k) {     // coefficient of s^(3-k)
    double v = 0.0;
    for (int i = 0; i <= k; ++i) v += pc[static_cast<std::size_t>(4 - (k - i))] * markov[i];
    num[static_cast<std::size_t>(3 - k)] = v;
  }
  // Drop leading coefficients that are round-off (cb = 0 because δ does not enter ż directly).
  const double scale = std::max({std::abs(num[0]), std::abs(num[1]), std::abs(num[2]), std::abs(num[3])});
  while (num.size() > 1 && std::abs(num.back()) < 1e-9 * scale) num.pop_back();
  lin.depth_gain = num.back();
  lin.depth_zeros = polynomial_roots(num);
}

}  // namespace

Linearisation linearise(const Remus100Vehicle& vehicle, double speed_m_s) {
  using namespace state_index;
  const Remus100Parameters& p = vehicle.parameters();
  ActuatorOutputs a0;
  // Shaft speed that balances axial drag at U (surge is held anyway; this keeps the point honest).
  if (p.thrust_coeff > 0.0) a0.shaft_speed_rad_s = std::sqrt(-p.Xuu * speed_m_s * speed_m_s / p.thrust_coeff);
  const EnvironmentLoads calm;
  const Eigen::Matrix2d heave_pitch_mass_inverse = vehicle.mass_matrix().bottomRightCorner<2, 2>().inverse();

  // Surge is held at U by a constraint, so the heave/pitch accelerations come from the 2×2 heave/
  // pitch block of the mass matrix, not from rows of the 3×3 inverse (which would let q̇ leak into
  // u̇ through the m·zG term and back).
  auto rows = [&](const StateVector& s, const ActuatorOutputs& a) {
    const GeneralisedForces f = vehicle.forces(s, a, calm);
    const Eigen::Vector2d acc = heave_pitch_mass_inverse * Eigen::Vector2d(f[1], f[2]);
    const double c = std::cos(s[theta]);
    const double sn = std::sin(s[theta]);
    return Eigen::Vector4d(acc[0], acc[1], s[q], -s[u] * sn + s[w] * c);
  };
  auto level_point = [&](double th) {
    StateVector s = StateVector::Zero();
    s[u] = speed_m_s;
    s[z] = 100.0;  // deep: the free surface (free_surface.hpp) is no part of a design model
    s[theta] = th;
    s[w] = speed_m_s * std::tan(th);  // ż = 0
    return s;
  };

  // Trim: Newton on (θ, δ) for ẇ = q̇ = 0 along level flight, numerical 2×2 Jacobian.
  Linearisation lin;
  double th = 0.0, dl = 0.0;
  bool ok = false;
  for (int it = 0; it < 50; ++it) {
    ActuatorOutputs a = a0;
    a.plane_rad = dl;
    const Eigen::Vector4d r0 = rows(level_point(th), a);
    const Eigen::Vector2d f(r0[0], r0[1]);
    if (f.norm() < 1e-12) {
      ok = true;
      break;
    }
    constexpr double e = 1e-7;
    ActuatorOutputs ad = a;
    ad.plane_rad += e;
    const Eigen::Vector4d rt = rows(level_point(th + e), a);
    const Eigen::Vector4d rd = rows(level_point(th), ad);
    Eigen::Matrix2d J;
    J << (rt[0] - r0[0]) / e, (rd[0] - r0[0]) / e, (rt[1] - r0[1]) / e, (rd[1] - r0[1]) / e;
    const Eigen::Vector2d step = J.fullPivLu().solve(-f);
    th += step[0];
    dl += step[1];
    if (!std::isfinite(th) || !std::isfinite(dl) || std::abs(th) > 0.5 || std::abs(dl) > 0.5) break;
  }
  if (!ok) th = dl = 0.0;
  lin.trimmed = ok;
  lin.trim_pitch_rad = th;
  lin.trim_plane_rad = dl;
  const StateVector s0 = level_point(th);
  lin.trim_heave_m_s = s0[w];
  a0.plane_rad = dl;

  // Columns 0..3 perturb [w, q, θ, z]; column 4 perturbs δ. The step is small because |x|x terms
  // have a central difference of h, not their zero slope: Mqq·h = 188·1e-7 against Muq·U = 3.08
  // is a 6e-6 relative error.
  constexpr int indices[4] = {w, q, theta, z};
  constexpr double h = 1e-7;
  lin.model.speed_m_s = speed_m_s;
  for (int j = 0; j < 5; ++j) {
    StateVector sp = s0, sm = s0;
    ActuatorOutputs ap = a0, am = a0;
    if (j < 4) {
      sp[indices[j]] += h;
      sm[indices[j]] -= h;
    } else {
      ap.plane_rad += h;
      am.plane_rad -= h;
    }
    const Eigen::Vector4d col = (rows(sp, ap) - rows(sm, am)) / (2 * h);
    if (j < 4) {
      lin.model.A.col(j) = col;
    } else {
      lin.model.b = col;
    }
  }
  const Eigen::Vector4d d0 = rows(s0, a0);
  lin.trim_heave_accel_m_s2 = d0[0];
  lin.trim_pitch_accel_rad_s2 = d0[1];
  analyse(lin);

  // Pitch row alone: ∂M/∂(q, θ, δ) over the pitch inertia, heave and its coupling dropped.
  const double inertia = vehicle.mass_matrix()(2, 2);
  auto pitch_moment = [&](const StateVector& s, const ActuatorOutputs& a) {
    return vehicle.forces(s, a, calm)[2];
  };
  auto dM = [&](int idx) {
    StateVector sp = s0, sm = s0;
    sp[idx] += h;
    sm[idx] -= h;
    return (pitch_moment(sp, a0) - pitch_moment(sm, a0)) / (2 * h);
  };
  ActuatorOutputs ap = a0, am = a0;
  ap.plane_rad += h;
  am.plane_rad -= h;
  lin.pitch.a1 = -dM(q) / inertia;
  lin.pitch.a2 = -dM(theta) / inertia;
  lin.pitch.b = (pitch_moment(s0, ap) - pitch_moment(s0, am)) / (2 * h) / inertia;
  lin.pitch.speed_m_s = speed_m_s;
  return lin;
}

Linearisation analyse_linear_model(const LinearModelMatrices& model) {
  Linearisation lin;
  lin.model = model;
  analyse(lin);
  lin.pitch.a1 = -model.A(1, 1);
  lin.pitch.a2 = -model.A(1, 2);
  lin.pitch.b = model.b[1];
  lin.pitch.speed_m_s = model.speed_m_s;
  return lin;
}

Linearisation linearise_vehicle_file(const std::string& path, double speed_m_s) {
  const VehicleDescription d = load_vehicle_file(path);
  if (d.kind == "linear") {
    if (std::abs(speed_m_s - d.linear.speed_m_s) > 1e-9) {
      throw ConfigError("--speed = " + TomlReader::number_text(speed_m_s) + ": not the speed of the linear vehicle " +
                        path + "; accepted its speed_m_s = " + TomlReader::number_text(d.linear.speed_m_s));
    }
    return analyse_linear_model(d.linear);
  }
  if (!(speed_m_s > 0.0 && speed_m_s <= 20.0)) {
    throw ConfigError("--speed = " + TomlReader::number_text(speed_m_s) + ": out of range; accepted 0 < value <= 20 m/s");
  }
  return linearise(Remus100Vehicle(d.remus100), speed_m_s);
}

std::string format_linearisation_text(const Linearisation& lin) {
  std::string s;
  char buf[512];
  std::snprintf(buf, sizeof buf, "Jacobian linearisation at U = %.4f m/s, states [w, q, theta, z], input delta\n",
                lin.model.speed_m_s);
  s += buf;
  s += "A =\n";
  for (int i = 0; i < 4; ++i) {
    std::snprintf(buf, sizeof buf, "  [%10.5f %10.5f %10.5f %10.5f]\n", lin.model.A(i, 0), lin.model.A(i, 1),
                  lin.model.A(i, 2), lin.model.A(i, 3));
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "b = [%.5f %.5f %.5f %.5f]\n", lin.model.b[0], lin.model.b[1], lin.model.b[2],
                lin.model.b[3]);
  s += buf;
  s += "eigenvalues:";
  for (auto e : lin.eigenvalues) s += "  " + complex_text(e);
  s += "\ndepth-from-plane z/delta: poles = the eigenvalues; zeros:";
  for (auto z : lin.depth_zeros) s += "  " + complex_text(z);
  std::snprintf(buf, sizeof buf, "; high-frequency gain %.5f\n", lin.depth_gain);
  s += buf;
  std::snprintf(buf, sizeof buf,
                "reduced pitch model (heave dropped): qdot = -a1 q - a2 theta + b delta, zdot = -U0 theta\n"
                "  a1 = %.5f  a2 = %.5f  b = %.5f  U0 = %.4f\n",
                lin.pitch.a1, lin.pitch.a2, lin.pitch.b, lin.pitch.speed_m_s);
  s += buf;
  std::snprintf(buf, sizeof buf, "linearised about level flight: theta0 = %.5f rad, w0 = %.5f m/s, delta0 = %.5f rad%s\n",
                lin.trim_pitch_rad, lin.trim_heave_m_s, lin.trim_plane_rad, lin.trimmed ? " (trimmed)" : "");
  s += buf;
  if (!lin.trimmed) {
    std::snprintf(buf, sizeof buf,
                  "note: no trim within |theta|, |delta| <= 0.5 rad; linearised at theta = delta = 0 where "
                  "wdot = %.5f m/s^2, qdot = %.5f rad/s^2 remain\n",
                  lin.trim_heave_accel_m_s2, lin.trim_pitch_accel_rad_s2);
    s += buf;
  }
  return s;
}

std::string format_linearisation_json(const Linearisation& lin) {
  std::string s = "{\n";
  char buf[512];
  std::snprintf(buf, sizeof buf, "  \"speed_m_s\": %.9g,\n  \"states\": [\"w\", \"q\", \"theta\", \"z\"],\n  \"A\": [",
                lin.model.speed_m_s);
  s += buf;
  for (int i = 0; i < 4; ++i) {
    std::snprintf(buf, sizeof buf, "%s[%.9g, %.9g, %.9g, %.9g]", i ? ", " : "", lin.model.A(i, 0),
                  lin.model.A(i, 1), lin.model.A(i, 2), lin.model.A(i, 3));
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "],\n  \"b\": [%.9g, %.9g, %.9g, %.9g],\n", lin.model.b[0], lin.model.b[1],
                lin.model.b[2], lin.model.b[3]);
  s += buf;
  s += "  \"eigenvalues\": " + json_complex_list(lin.eigenvalues) + ",\n";
  s += "  \"depth_zeros\": " + json_complex_list(lin.depth_zeros) + ",\n";
  std::snprintf(buf, sizeof buf,
                "  \"depth_gain\": %.9g,\n  \"reduced_pitch\": {\"a1\": %.9g, \"a2\": %.9g, \"b\": %.9g, \"U0\": %.9g},\n"
                "  \"trim\": {\"trimmed\": %s, \"theta_rad\": %.9g, \"w_m_s\": %.9g, \"delta_rad\": %.9g, "
                "\"wdot_m_s2\": %.9g, \"qdot_rad_s2\": %.9g}\n}\n",
                lin.depth_gain, lin.pitch.a1, lin.pitch.a2, lin.pitch.b, lin.pitch.speed_m_s,
                lin.trimmed ? "true" : "false", lin.trim_pitch_rad, lin.trim_heave_m_s, lin.trim_plane_rad,
                lin.trim_heave_accel_m_s2, lin.trim_pitch_accel_rad_s2);
  s += buf;
  return s;
}

}  // namespace divepilot::sil
