#pragma once
// Adaptive sliding-mode law of Cristi1990, sec. IV (eqs. 20-27).
//
// The plant is written x' = Am x + b (delta + K^T x) + f with Am the desired dynamics (here
// Am = A - b k_m, k_m placed at the configured poles) and K unknown (K = k_m on the nominal
// model). With (lambda, s) a real eigenvalue / left eigenvector of Am, s^T b > 0:
//   delta = -K_hat^T x - eta^2 satsgn(sigma / phi),  sigma = s^T x,
//   K_hat' = mu sigma x - gamma(K_hat),  eq. 27: gamma_i = alpha (K_hat_i - bound) outside [Km_i, KM_i].
// Sign of the gradient term: with K_tilde = K - K_hat, V = (sigma^2 + (s^T b / mu) |K_tilde|^2)/2
// (eq. 30) has V' = lambda sigma^2 + s^T b sigma K_tilde^T x - ... - (s^T b / mu) K_tilde^T K_hat',
// so the cross term cancels only for K_hat' = +mu sigma x. Cristi1990's eq. 26 prints "-mu x sigma";
// we take the sign its own Lyapunov argument requires (and the test checks V does not grow).
// The projection is implemented as its limit alpha -> inf: after each gradient step K_hat is
// clamped to the bounds. (A finite alpha in discrete time lets K_hat step past a bound by
// T mu |sigma x| before the leakage acts; the clamp never does, and keeps V non-increasing because
// the clamped point is nearer to any K inside the box.) So there is no alpha to configure. The
// gradient is frozen while the plane angle is limited (anti-windup; see the .cpp).

#include "control/law_input.hpp"
#include "core/design_status.hpp"
#include "core/poles.hpp"
#include "model/dive_plane_model.hpp"

namespace divepilot::control {

struct AdaptiveSmcDesign {
  model::StateMatrix am;
  model::StateVector b;
  model::StateRow k_nominal;  // k_m: eig(A - b k_m) = poles
  model::StateVector s;       // s^T Am = lambda s^T, s^T b > 0, |s_q| = 1
  double lambda{0.0};
  double s_t_b{0.0};
};

/// poles[0] must be real and negative: it is lambda, the rate at which sigma decays.
[[nodiscard]] core::DesignStatus design_adaptive_smc(const model::DivePlaneModel& m,
                                                     const core::Poles<3>& poles,
                                                     AdaptiveSmcDesign& out) noexcept;

struct AdaptiveSmcGains {
  double kn{0.5};               // eta^2, rad
  double phi{0.4};              // boundary layer, units of sigma
  double mu{1e-3};              // adaptation gain
  model::StateRow k_lower = model::StateRow::Constant(-100.0);  // bounds of K_hat (eq. 23)
  model::StateRow k_upper = model::StateRow::Constant(100.0);
  double plane_limit_rad{0.4};
};

class AdaptiveSlidingModeController {
 public:
  AdaptiveSlidingModeController(const AdaptiveSmcDesign& design, const AdaptiveSmcGains& gains,
                                double period_s) noexcept;

  /// x = state error. Computes delta with the current K_hat, then adapts K_hat over the cycle.
  /// Non-finite x: delta = 0 and no adaptation.
  double step(const model::StateVector& x) noexcept;

  // The common law interface (control/law_input.hpp). The gains adapted so far are kept across a
  // mode change or a handover: they describe the vehicle, not the manoeuvre.
  double step(const LawInput& in) noexcept { return step(in.error); }
  void reset(const LawInput&, double) noexcept {}
  [[nodiscard]] double diagnostic() const noexcept { return sigma_; }  // the surface sigma

  [[nodiscard]] const model::StateRow& gains_estimate() const noexcept { return k_hat_; }
  [[nodiscard]] double sigma() const noexcept { return sigma_; }
  [[nodiscard]] const AdaptiveSmcDesign& design() const noexcept { return design_; }
  /// V of eq. 30 for a given true K (used by tests and diagnostics).
  [[nodiscard]] double lyapunov(const model::StateVector& x, const model::StateRow& k_true) const noexcept;

 private:
  AdaptiveSmcDesign design_;
  AdaptiveSmcGains gains_;
  double period_;
  model::StateRow k_hat_;
  double sigma_{0.0};
};

}  // namespace divepilot::control
