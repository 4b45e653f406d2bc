#pragma once
// Yang2016's longitudinal controller: fast smooth second-order sliding mode on integral sliding
// surfaces, outer (kinematic) loop on [z, θ], inner (dynamic) loop on the pitch rate, with the
// composite disturbance of the inner loop estimated by a recurrent Hermite neural network
// observer (rhnn_observer.hpp). A continuous plane command: no boundary layer, no chattering.
//
// How one plane serves the paper's two loops of two surfaces each (its A_u = [Zδ, Mδ] has one
// column): REMUS 100's plane accelerates the heave directly by Zuuδ u² / (m − Zẇ) ≈ 0.17 m/s² per
// rad at 1.5 m/s, against U Muuδ u² / (Iy − Mq̇) ≈ 2.5 m/s² per rad of vertical acceleration
// through the pitch it causes (Prestero's coefficients), and a least-squares δ for the two inner
// surfaces [σ_w, σ_q] would leave both off. So the depth channel's virtual control is the pitch the
// vehicle dives at, not wc: from σ_z the law asks for a depth rate ż_d, the kinematics
// ż = w cos θ − U sin θ give θc = asin((w cos θ − ż_d) / U) (clipped to ±max_pitch), the pitch
// channel's surface gives qc, and the inner loop's one surface σ_q gives δ. Every surface is then
// reachable with the one input; the heave velocity w enters where the kinematics need it.
//
// Each loop:  σ = e + c ∫e,  σ̇ asked to be the fast smooth SOSM rate v(σ) (fast_smooth_sosm.hpp):
//   depth    e_z = z − zr,      ż_d = żr − c_z e_z + v_z(σ_z)
//   pitch    e_θ = θ − θc,      qc  = −c_θ e_θ + v_θ(σ_θ)
//   rate     e_q = q − qc,      q̇ asked = −c_q e_q + v_q(σ_q),  δ = (q̇ asked + a1 q + a2 θ − d̂) / b
// on the design model q̇ = −a1 q − a2 θ + b δ + d (d: the composite disturbance, d̂ its estimate).
// The derivatives of the internal virtual controls (θ̇c, q̇c) are left out: the next loop's
// integral and SOSM integrator take them up (time-scale separation); żr is the guidance's exact one.
// Anti-windup: while θc, qc or δ is clipped, no integral or SOSM integrator winds further.
// Without a heave-velocity estimate (the 3-state observer, or the 4-state one degraded) w = 0;
// without a speed (no log, no rpm estimate) U is the design model's. Allocation-free.

#include "control/law_input.hpp"
#include "control/sosm/cascade.hpp"
#include "control/sosm/fast_smooth_sosm.hpp"
#include "control/sosm/rhnn_observer.hpp"
#include "model/dive_plane_model.hpp"

namespace divepilot::control {

struct SosmRhnnParams {
  // Yang2016's gains: k1 = k3 = 0.1, k2 = 0.2 (outer), k4 = 0.8, k5 = 0.2, k6 = 0.1 (inner),
  // c1 = c2 = 0.1, m = 3; the RHNN's λ2 = 10, β2P = β2I = 2, b1 = 0.01, b2 = 2 (rhnn_observer.hpp).
  SosmGains depth{0.1, 0.2, 0.1, 3.0};
  SosmGains pitch{0.1, 0.2, 0.1, 3.0};
  SosmGains rate{0.8, 0.2, 0.1, 3.0};
  double c_depth{0.1};
  double c_pitch{0.1};
  double c_rate{0.1};
  bool observer_on{true};
  // Two additions to the paper, both off by default (0). The REMUS 100 configurations set them;
  // measured in the note of issue 14.
  // max_pitch_rate: |qc| is clipped to it, and the outer loops' integrators hold while it is: a
  // buoyant, perturbed vehicle cannot pitch as fast as the outer loops ask near the plane's limit,
  // and their wound-up integrators then overshoot the pitch 7 to 8 deg past max_pitch.
  double max_pitch_rate_rad_s{0.0};
  // plane_filter: a first-order low-pass on the plane command. Three cascaded loops with fractional
  // powers (infinite gain at σ = 0) pass the sensors' noise to the plane at up to 25 Hz, where the
  // servo (τ 0.1 s) cannot follow it; filtered at the servo's own time constant, the plane's travel
  // falls 4x with the same step response.
  double plane_filter_s{0.0};
  RhnnParams observer{};
};

class SosmRhnn {
 public:
  SosmRhnn(const SosmRhnnParams& p, const model::DivePlaneModel& m, const SosmLimits& limits) noexcept;

  /// The plane command, rad. Non-finite pitch or pitch rate: 0 (plane neutral), the loops unchanged
  /// (the plane filter goes on from the neutral plane then flown).
  double step(const LawInput& in) noexcept;
  /// Starts afresh; the first step flies `plane_now_rad` (bumpless transfer).
  void reset(const LawInput& in, double plane_now_rad) noexcept;
  /// The pitch the outer loop asks for, θc.
  [[nodiscard]] double diagnostic() const noexcept { return theta_c_; }

  [[nodiscard]] double disturbance_estimate() const noexcept { return d_hat_; }
  [[nodiscard]] const RhnnObserver& observer() const noexcept { return observer_; }
  [[nodiscard]] double rate_command() const noexcept { return q_c_; }

 private:
  SosmRhnnParams p_;
  model::DivePlaneModel m_;
  SosmLimits lim_;
  FastSmoothSosm depth_;
  FastSmoothSosm pitch_;
  FastSmoothSosm rate_;
  RhnnObserver observer_;
  bool observer_primed_{false};
  double i_z_{0.0};
  double i_theta_{0.0};
  double i_q_{0.0};
  double theta_c_{0.0};
  double q_c_{0.0};
  double d_hat_{0.0};
  bool bumpless_{false};
  double bumpless_plane_{0.0};
  double plane_out_{0.0};
};

}  // namespace divepilot::control
