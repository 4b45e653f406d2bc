#pragma once
// Classical fixed-step fourth-order Runge-Kutta on fixed-size Eigen vectors: no allocation, so it
// can run in the simulator's inner loop.

#include <Eigen/Core>

namespace divepilot::sil {

// Advances x by h. f(t, x) returns ẋ as the same fixed-size type.
template <typename Vector, typename Derivative>
void rk4_step(Vector& x, double t, double h, Derivative&& f) noexcept {
  const Vector k1 = f(t, x);
  const Vector k2 = f(t + 0.5 * h, Vector(x + 0.5 * h * k1));
  const Vector k3 = f(t + 0.5 * h, Vector(x + 0.5 * h * k2));
  const Vector k4 = f(t + h, Vector(x + h * k3));
  x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace divepilot::sil
