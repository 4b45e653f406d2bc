#pragma once
// Sliding-mode dive-plane law of Cristi1990, eq. 11 with the boundary layer of eq. 42:
//   delta = -(s^T b)^-1 (s^T A x + eta^2 satsgn(sigma / phi)),  sigma = s^T x,
// written with kn = eta^2 / |s^T b| as  delta = -k x - sign(s^T b) kn satsgn(sigma / phi),
// which for s^T b < 0 is Cristi1990's eq. 40 (+kn satsgn). The plane angle is then limited.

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

  // The common law interface (control/law_input.hpp). The law has no memory: reset does nothing.
  // With reference_feedforward > 0, in DEPTH style, the error is taken from the reference's state and
  // its plane is added before the limit.
  double step(const LawInput& in) noexcept;
  void reset(const LawInput&, double) noexcept {}
  [[nodiscard]] double diagnostic() const noexcept { return sigma_; }  // the surface sigma

  [[nodiscard]] double sigma() const noexcept { return sigma_; }
  [[nodiscard]] double unlimited_command() const noexcept { return raw_; }
  [[nodiscard]] bool limited() const noexcept { return limited_; }

 private:
  double step(const model::StateVector& x, double feedforward_rad) noexcept;

  SlidingModeDesign design_;
  SlidingModeGains gains_;
  DiveTrim trim_;  // fixed at construction: set_design (the self-tuning law's) leaves it
  double sigma_{0.0};
  double raw_{0.0};
  bool limited_{false};
};

}  // namespace divepilot::control
