#pragma once
// Yang2016's "control scheme 1": a conventional first-order sliding mode controller on the same
// loops and integral surfaces as SosmRhnn (sosm/sosm_rhnn.hpp: depth -> pitch -> pitch rate ->
// plane), each reaching law σ̇ = −k sgn σ, with no boundary layer and no disturbance observer.
// The inner switching gain is large enough that the plane is bang-bang at ±limit wherever the
// equivalent control is smaller than the switching term: its chattering is the point of the
// comparison, so it is not smoothed. Allocation-free.

#include "control/law_input.hpp"
#include "control/sosm/cascade.hpp"
#include "model/dive_plane_model.hpp"

namespace divepilot::control {

struct CsmcParams {
  double k_depth_m_s{0.2};     // depth rate of the reaching law
  double k_pitch_rad_s{0.1};   // pitch rate of the reaching law
  double k_rate_rad_s2{2.0};   // pitch acceleration of the reaching law (2 rad/s^2: > 2 limit |b|)
  double c_depth{0.1};
  double c_pitch{0.1};
  double c_rate{0.1};
};

class Csmc {
 public:
  Csmc(const CsmcParams& p, const model::DivePlaneModel& m, const SosmLimits& limits) noexcept;

  /// The plane command, rad. Non-finite pitch or pitch rate: 0 (plane neutral), state unchanged.
  double step(const LawInput& in) noexcept;
  void reset(const LawInput& in, double plane_now_rad) noexcept;
  /// The inner sliding variable σ_q.
  [[nodiscard]] double diagnostic() const noexcept { return sigma_q_; }
  [[nodiscard]] double pitch_command() const noexcept { return theta_c_; }

 private:
  CsmcParams p_;
  model::DivePlaneModel m_;
  SosmLimits lim_;
  double i_z_{0.0};
  double i_theta_{0.0};
  double i_q_{0.0};
  double theta_c_{0.0};
  double sigma_q_{0.0};
};

}  // namespace divepilot::control
