#include "physics/remus100_vehicle.hpp"

#include <Eigen/LU>
#include <cmath>

#include "physics/free_surface.hpp"

namespace divepilot::sil {

Remus100Vehicle::Remus100Vehicle(const Remus100Parameters& p) : p_(p) {
  const double m = p.mass_kg;
  mass_ << m - p.Xudot, 0.0, m * p.zG_m,                      //
      0.0, m - p.Zwdot, -m * p.xG_m - p.Zqdot,                //
      m * p.zG_m, -m * p.xG_m - p.Mwdot, p.Iyy_kg_m2 - p.Mqdot;
  mass_inverse_ = mass_.inverse();
}

GeneralisedForces Remus100Vehicle::forces(const StateVector& s, const ActuatorOutputs& act,
                                          const EnvironmentLoads& env) const noexcept {
  return forces(s, act, env, std::cos(s[state_index::theta]), std::sin(s[state_index::theta]));
}

GeneralisedForces Remus100Vehicle::forces(const StateVector& s, const ActuatorOutputs& act, const EnvironmentLoads& env,
                                          double c, double sn) const noexcept {
  const double u = s[state_index::u];
  const double w = s[state_index::w];
  const double q = s[state_index::q];
  // Hydrodynamic terms see the velocity relative to the water, ν_r = ν − ν_c, ν_c the water's
  // velocity in the body frame. The added mass acts on ν̇_r; the mass matrix multiplies ν̇, so
  // M_A ν̇_c goes to the right-hand side. For water whose earth-frame velocity is constant over the
  // step, ν̇_c is the rotation of ν_c with pitch, (−q w_c, q u_c, 0) (Fossen 2011, §10.3); the
  // waves' own fluid acceleration is in their loads (heave_force_N, pitch_moment_Nm). Neglecting
  // it was not small: −Zẇ q u_c is 17.8 q N at 0.5 m/s beside (m + Zuq) u q ≈ 39 q N, and a
  // ±0.5 m/s current changed a 5 m step's settling by a third (tests/unit/sil/remus100_current_test).
  const double uc = env.water_x_m_s * c - env.water_z_m_s * sn;
  const double wc = env.water_x_m_s * sn + env.water_z_m_s * c;
  const double ur = u - uc;
  const double wr = w - wc;
  // M_A = −[Xu̇ 0 0; 0 Zẇ Zq̇; 0 Mẇ Mq̇]: M_A (−q w_c, q u_c, 0).
  const double X_current = p_.Xudot * q * wc;
  const double Z_current = -p_.Zwdot * q * uc;
  const double M_current = -p_.Mwdot * q * uc;
  const double m = p_.mass_kg;
  const double W = p_.weight_N;
  const double B = p_.buoyancy_N * submerged_fraction(s[state_index::z], p_.diameter_m);
  const double d = act.plane_rad;
  const double n = act.shaft_speed_rad_s;

  const double X = X_current - (W - B) * sn + p_.Xuu * ur * std::abs(ur) + p_.Xwq * wr * q + p_.Xqq * q * q +
                   p_.thrust_coeff * n * std::abs(n)  // hydrodynamic + propeller
                   - m * w * q + m * p_.xG_m * q * q;  // rigid-body coupling moved across
  const double Z = Z_current + (W - B) * c + p_.Zww * wr * std::abs(wr) + p_.Zqq * q * std::abs(q) +
                   p_.Zuw * ur * wr + p_.Zuq * ur * q + p_.Zuuds * ur * ur * d +
                   env.heave_force_N  //
                   + m * u * q + m * p_.zG_m * q * q;
  const double M = M_current - (p_.zG_m * W - p_.zB_m * B) * sn - (p_.xG_m * W - p_.xB_m * B) * c +
                   p_.Mww * wr * std::abs(wr) + p_.Mqq * q * std::abs(q) + p_.Muw * ur * wr +
                   p_.Muq * ur * q + p_.Muuds * ur * ur * d + env.pitch_moment_Nm  //
                   - m * p_.xG_m * u * q - m * p_.zG_m * w * q;
  return {X, Z, M};
}

StateVector Remus100Vehicle::derivative(const StateVector& s, const ActuatorOutputs& act,
                                        const EnvironmentLoads& env) const noexcept {
  using namespace state_index;
  const double c = std::cos(s[theta]);
  const double sn = std::sin(s[theta]);
  const Eigen::Vector3d nu_dot = mass_inverse_ * forces(s, act, env, c, sn);
  StateVector ds;
  ds[u] = nu_dot[0];
  ds[w] = nu_dot[1];
  ds[q] = nu_dot[2];
  ds[x] = s[u] * c + s[w] * sn;
  ds[z] = -s[u] * sn + s[w] * c;
  ds[theta] = s[q];
  return ds;
}

double Remus100Vehicle::mechanical_energy_J(const StateVector& s) const noexcept {
  using namespace state_index;
  const Eigen::Vector3d nu(s[u], s[w], s[q]);
  const double kinetic = 0.5 * nu.dot(mass_ * nu);
  // Potential of the net weight (W − B, downward, z down) and of the CG/CB couple about the CB.
  const double th = s[theta];
  const double potential = -(p_.weight_N - p_.buoyancy_N) * s[z] +
                           (p_.zG_m * p_.weight_N - p_.zB_m * p_.buoyancy_N) * (1.0 - std::cos(th)) +
                           (p_.xG_m * p_.weight_N - p_.xB_m * p_.buoyancy_N) * std::sin(th);
  return kinetic + potential;
}

}  // namespace divepilot::sil
