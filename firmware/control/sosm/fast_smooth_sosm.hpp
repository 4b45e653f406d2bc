#pragma once
// Yang2016's "fast smooth" second-order sliding dynamics for one sliding variable σ (their eqs.
// (12)-(13), (29)): the rate the law asks σ to take,
//   σ̇ = v = −k1 |σ|^((m−1)/m) sgn σ − k2 σ + y,   ẏ = −k3 |σ|^((m−2)/m) sgn σ,
// Shtessel's smooth second-order sliding mode plus a linear term that sets the pace far from
// σ = 0. With m = 3 the command v is continuous (|σ|^(1/3) in the integrator): no chattering.
// Finite time: while y has not changed sign, the first term alone brings σ to 0 within
// 3 |σ0|^(1/m) / k1 ... for m = 3 (dσ^(1/3)/dt = −k1/3); the others only help.

namespace divepilot::control {

struct SosmGains {
  double k1{0.1};  // units of σ^(1/m) per s
  double k2{0.2};  // 1/s
  double k3{0.1};  // units of σ^(2/m) per s^2
  double m{3.0};   // >= 2 (the paper: m = 3)
};

class FastSmoothSosm {
 public:
  explicit FastSmoothSosm(const SosmGains& g = {}) noexcept : g_(g) {}

  /// v for this σ (y as it stands).
  [[nodiscard]] double rate(double sigma) const noexcept;
  /// Advances y by dt (forward Euler: the cycle is the sample). hold: the actuator is saturated
  /// in the direction y would push, so y is not wound up further (anti-windup).
  void advance(double sigma, double dt_s, bool hold) noexcept;
  void reset(double y = 0.0) noexcept { y_ = y; }
  [[nodiscard]] double y() const noexcept { return y_; }
  [[nodiscard]] const SosmGains& gains() const noexcept { return g_; }

 private:
  SosmGains g_;
  double y_{0.0};
};

}  // namespace divepilot::control
