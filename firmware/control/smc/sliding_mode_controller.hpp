#pragma once
// Sliding-mode dive-plane law of Cristi1990, eq. 11 with the boundary layer of eq. 42:
//   delta = -(s^T b)^-1 (s^T A x + eta^2 satsgn(sigma / phi)),  sigma = s^T x,
// written with kn = eta^2 / |s^T b| as  delta = -k x - sign(s^T b) kn satsgn(sigma / phi),
// which for s^T b < 0 is Cristi1990's eq. 40 (+kn satsgn). The plane angle is then limited.
// With a design on the integral-augmented model (design_sliding_mode_integral), sigma also carries
// s_integral * zeta, zeta = integral of the depth error in DEPTH style, held while the plane is
// limited (anti-windup) and set, when the law takes over, so that it flies the plane flown.

#include "control/law_input.hpp"
#include "control/smc/reference_state.hpp"
#include "control/smc/sliding_mode_design.hpp"

namespace divepilot::control {

struct SlidingModeGains {
  double kn{4.0};                // switching gain, rad (Cristi1990 eq. 41)
  double phi{0.4};               // boundary-layer width, units of sigma
  double plane_limit_rad{0.4};   // |delta| limit
  // The fraction of the command generator's reference state and plane the law tracks
  // (control/smc/reference_state.hpp): 0, Cristi1990's law as published (regulating to the
  // reference's depth alone), 1 tracking it.
  double reference_feedforward{0.0};
  // A first-order low-pass on the plane command (exact ZOH at the cycle period, starting from the
  // plane flown at a reset), s; 0: none (Cristi1990). Against the noise of an observed state.
  double plane_filter_s{0.0};
};

class SlidingModeController {
 public:
  /// The reference feedforward on the design model's trim, or on `trim` (the 4-state model's).
  SlidingModeController(const SlidingModeDesign& design, const SlidingModeGains& gains) noexcept;
  SlidingModeController(const SlidingModeDesign& design, const SlidingModeGains& gains, const DiveTrim& trim) noexcept;

  /// Swap in a re-designed surface and gain (on-line re-design); takes effect at the next step.
  void set_design(const SlidingModeDesign& design) noexcept { design_ = design; }
  [[nodiscard]] const SlidingModeDesign& design() const noexcept { return design_; }
  [[nodiscard]] const SlidingModeGains& gains() const noexcept { return gains_; }

  /// x = state error [q, theta - theta_d, z - z_d]. Non-finite x gives delta = 0 (plane neutral).
  double step(const model::StateVector& x) noexcept { return step(x, 0.0); }

  // The common law interface (control/law_input.hpp). Without the integral the law has no memory
  // and reset does nothing. With reference_feedforward > 0, in DEPTH style, the error is taken from
  // the reference's state and its plane is added before the limit.
  double step(const LawInput& in) noexcept;
  void reset(const LawInput&, double plane_now_rad) noexcept;
  [[nodiscard]] double diagnostic() const noexcept { return sigma_; }  // the surface sigma

  [[nodiscard]] double sigma() const noexcept { return sigma_; }
  [[nodiscard]] double unlimited_command() const noexcept { return raw_; }
  [[nodiscard]] bool limited() const noexcept { return limited_; }
  [[nodiscard]] double depth_integral() const noexcept { return zeta_; }  // zeta, m s

 private:
  double step(const model::StateVector& x, double feedforward_rad) noexcept;
  double unfiltered_step(const LawInput& in) noexcept;
  /// The zeta with which the law flies `plane_rad` on x (the boundary layer's edge where none does).
  [[nodiscard]] double zeta_flying(const model::StateVector& x, double feedforward_rad,
                                   double plane_rad) const noexcept;

  SlidingModeDesign design_;
  SlidingModeGains gains_;
  DiveTrim trim_;  // fixed at construction: set_design (the self-tuning law's) leaves it
  double filtered_{0.0};  // the last filtered command (plane_filter_s > 0)
  bool filter_primed_{false};
  double zeta_{0.0};
  bool integrating_{false};  // zeta is live: false until the first DEPTH-style step after a reset
  double plane_at_reset_{0.0};
  bool reset_pending_{false};
  double sigma_{0.0};
  double raw_{0.0};
  bool limited_{false};
};

}  // namespace divepilot::control
