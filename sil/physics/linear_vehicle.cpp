#include "physics/linear_vehicle.hpp"

namespace divepilot::sil {

LinearModelMatrices linear_model_from_pitch(double a1, double a2, double b, double speed_m_s) {
  LinearModelMatrices m;
  m.A(1, 1) = -a1;
  m.A(1, 2) = -a2;
  m.A(2, 1) = 1.0;
  m.A(3, 2) = -speed_m_s;
  m.b(1) = b;
  m.speed_m_s = speed_m_s;
  return m;
}

StateVector LinearVehicle::derivative(const StateVector& s, const ActuatorOutputs& act,
                                      const EnvironmentLoads& env) const noexcept {
  using namespace state_index;
  const Eigen::Vector4d xs(s[w], s[q], s[theta], s[z]);
  const Eigen::Vector4d dx = m_.A * xs + m_.b * act.plane_rad;
  StateVector ds;
  ds[u] = 0.0;
  ds[w] = dx[0];
  ds[q] = dx[1];
  ds[theta] = dx[2];
  ds[z] = dx[3] + env.water_z_m_s;
  ds[x] = m_.speed_m_s;
  return ds;
}

}  // namespace divepilot::sil
