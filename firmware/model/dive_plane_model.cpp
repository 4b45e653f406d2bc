#include "model/dive_plane_model.hpp"

#include <cmath>

namespace divepilot::model {

StateMatrix DivePlaneModel::a_matrix() const noexcept {
  StateMatrix a;
  a << -a1, -a2, 0.0,  //
      1.0, 0.0, 0.0,   //
      0.0, -u0, 0.0;
  return a;
}

StateVector DivePlaneModel::b_vector() const noexcept { return StateVector(b, 0.0, 0.0); }

StateVector DivePlaneModel::derivative(const StateVector& x, double delta) const noexcept {
  return StateVector(-a1 * x(0) - a2 * x(1) + b * delta, x(0), -u0 * x(1));
}

bool DivePlaneModel::finite() const noexcept {
  return std::isfinite(a1) && std::isfinite(a2) && std::isfinite(b) && std::isfinite(u0);
}

}  // namespace divepilot::model
