#pragma once
// Yang2016's disturbance observer with a recurrent Hermite neural network (RHNN), for one channel
// of the form  ẋ = f(x, δ) + Δf  (here the pitch rate: f the design model's q̇, Δf the composite
// disturbance: coefficient error, buoyancy moment, waves, heave coupling). Their eqs. (23)-(33),
// restated where the print is garbled:
//   observer      ż = f + f̂ + ι + λ (x − z),   e = x − z              (27), (28)
//   network       f̂ = (W_P + W_I)ᵀ ψ,  ψ_j = h_j(s_j),  s_j = vᵀ u + ρ ψ_j(k−1)
//                 h_j the orthonormal Hermite functions of order j = 0..4 (5 hidden nodes),
//                 u the scaled inputs [x, aux], ρ the recurrent self-feedback
//   adaptation    W_P = β_P ψ e (proportional), Ẇ_I = β_I ψ e projected onto ‖W_I‖ ≤ M_I  (30), (31)
//   robust term   ι = ε̂² e / (ε̂ |e| + a),  ε̂̇ = b2 |e| (ε̂ ≤ ε_max),  ȧ = −b1 a              (32), (33)
// The learning signal is the observer error e (the paper writes the inner sliding variable
// beside it; e is what the observer's Lyapunov function (34) differentiates). The network's input
// is the state alone (the paper does not print it): Δf is a function of the state, and with e in
// the input (e/0.05, mostly gyro noise) the learnt weights turned the noise into plane motion,
// 40 % of the plane's travel on yang2016-step-10-15m. Allocation-free.

#include <array>
#include <cstddef>

namespace divepilot::control {

struct RhnnParams {
  double lambda{10.0};      // λ2, 1/s: observer gain
  // β2P, β2I: the paper's. On this channel (rad/s²) they learn slowly: a constant 0.02 rad/s² to
  // within 24 % after 30 s, where 20 and 100 reach 4 % and track an 8 s sinusoid to within a
  // quarter of its amplitude (tests/unit/control/sosm_test.cpp). But on the SIL's REMUS 100, with
  // its gyro noise and waves, 20 and 100 make the loop oscillate (suite step-5m: 39 % overshoot,
  // the plane at its limits), so the defaults stay the paper's; the integral surfaces, not the
  // network, then remove the steady offsets.
  double beta_p{2.0};
  double beta_i{2.0};
  double max_weight{5.0};   // M_I: ‖W_I‖ bound (units of Δf)
  double b1{0.01};          // a's decay, 1/s
  double b2{2.0};           // ε̂'s growth
  double a0{0.1};           // a(0)
  // ε_max: the robust term's bound never grows beyond (units of Δf). Not in the paper (its ε̂
  // grows without bound): as a decays, ι tends to ε̂ sgn(e), a switching term on the gyro's noise
  // that made the plane chatter at ε̂ = 1 rad/s^2 (REMUS 100, suite step-5m: plane travel 3x).
  double max_bound{0.05};
  double recurrence{0.3};   // ρ, |ρ| < 1
  // Input scales: the inputs enter the network divided by these (a unit-order argument).
  double state_scale{0.2};
  double aux_scale{0.3};
};

class RhnnObserver {
 public:
  static constexpr std::size_t kHidden = 5;

  explicit RhnnObserver(const RhnnParams& p = {}) noexcept : p_(p) { reset(0.0); }

  /// One cycle: x the measured channel, f the model's ẋ without disturbance (from the plane flown
  /// over the last cycle), aux a further input (the pitch angle for the q channel). Returns the
  /// disturbance estimate f̂ + ι to subtract in the law. Non-finite inputs change nothing.
  double update(double x, double f, double aux, double dt_s) noexcept;
  /// Starts over at x, with zero weights and the robust term's initial bound.
  void reset(double x) noexcept;

  [[nodiscard]] double estimate() const noexcept { return estimate_; }
  [[nodiscard]] double error() const noexcept { return x_ - z_; }
  [[nodiscard]] const std::array<double, kHidden>& integral_weights() const noexcept { return w_i_; }
  [[nodiscard]] double weight_norm() const noexcept;
  [[nodiscard]] double bound() const noexcept { return eps_; }
  [[nodiscard]] const RhnnParams& params() const noexcept { return p_; }

  /// The orthonormal Hermite function of order n (0..4): H_n(s) e^(−s²/2) / sqrt(2^n n! sqrt(π)).
  [[nodiscard]] static double hermite_function(int n, double s) noexcept;

 private:
  RhnnParams p_;
  double x_{0.0};
  double z_{0.0};
  double a_{0.1};
  double eps_{0.0};
  double estimate_{0.0};
  std::array<double, kHidden> psi_{};
  std::array<double, kHidden> w_i_{};
};

}  // namespace divepilot::control
