#pragma once
// Prestero-form coefficients of a torpedo-shaped AUV in the vertical plane (REMUS 100 by default).
// Each force or moment term is coefficient × product of states, e.g. Z += Zww·w|w|; the origin of
// the body frame is the centre of buoyancy. Values come from a vehicle file (remus100.toml).

namespace divepilot::sil {

struct Remus100Parameters {
  // mass properties
  double mass_kg = 0.0;
  double weight_N = 0.0;
  double buoyancy_N = 0.0;
  double Iyy_kg_m2 = 0.0;
  double xG_m = 0.0;
  double zG_m = 0.0;
  double xB_m = 0.0;  // CB w.r.t. the origin: 0 by construction (the origin IS the CB)
  double zB_m = 0.0;
  double length_m = 0.0;
  double diameter_m = 0.0;
  // added mass
  double Xudot = 0.0;
  double Zwdot = 0.0;
  double Zqdot = 0.0;
  double Mwdot = 0.0;
  double Mqdot = 0.0;
  // quadratic (axial and cross-flow) drag
  double Xuu = 0.0;
  double Zww = 0.0;
  double Zqq = 0.0;
  double Mww = 0.0;
  double Mqq = 0.0;
  // added-mass cross terms of the surge equation
  double Xwq = 0.0;
  double Xqq = 0.0;
  // combined body lift + fin lift + Munk (Prestero's summed values; never add a C_A(ν)ν term too)
  double Zuw = 0.0;
  double Zuq = 0.0;
  double Muw = 0.0;
  double Muq = 0.0;
  // stern plane
  double Zuuds = 0.0;
  double Muuds = 0.0;
  // propeller: X_prop = thrust_coeff · n|n|, n in rad/s (advance-speed independent)
  double thrust_coeff = 0.0;
};

// The hydrodynamic coefficients a robustness run perturbs (mass properties and hydrostatics are
// measured on the real vehicle, the hydrodynamic derivatives are estimated, so only these move).
template <typename Visitor>
void for_each_hydrodynamic_coefficient(Remus100Parameters& p, Visitor&& visit) {
  for (double* c : {&p.Xudot, &p.Zwdot, &p.Zqdot, &p.Mwdot, &p.Mqdot, &p.Xuu, &p.Zww, &p.Zqq,
                    &p.Mww, &p.Mqq, &p.Xwq, &p.Xqq, &p.Zuw, &p.Zuq, &p.Muw, &p.Muq, &p.Zuuds,
                    &p.Muuds}) {
    visit(*c);
  }
}

}  // namespace divepilot::sil
