#include "physics/vehicle_model.hpp"

#include <cmath>

namespace divepilot::sil {

VehicleOutputs VehicleModel::output(const StateVector& s) const noexcept {
  using namespace state_index;
  VehicleOutputs o;
  o.depth_m = s[z];
  o.pitch_rad = s[theta];
  o.pitch_rate_rad_s = s[q];
  o.surge_m_s = s[u];
  o.heave_m_s = s[w];
  o.depth_rate_m_s = -s[u] * std::sin(s[theta]) + s[w] * std::cos(s[theta]);
  o.forward_m = s[x];
  return o;
}

}  // namespace divepilot::sil
