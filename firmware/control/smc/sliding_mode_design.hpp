#pragma once
// Sliding-surface design of Cristi1990, sec. III (eqs. 14-17): pole placement with one pole at zero,
// then the surface s is the left null vector of A_c = A - b k.

#include "core/design_status.hpp"
#include "core/poles.hpp"
#include "model/dive_plane_model.hpp"

namespace divepilot::control {

struct SlidingModeDesign {
  model::StateMatrix a;   // design model
  model::StateVector b;
  model::StateRow k;      // eig(A - b k) = poles;  k = (s^T b)^-1 s^T A
  model::StateVector s;   // s^T (A - b k) = 0, scaled so the pitch-rate weight s_q is 1 (as in Cristi1990)
  double s_t_b{0.0};      // s^T b (negative for the dive plane: +delta pitches nose down)
  // The weight of zeta = integral of the depth error on the surface, sigma = s^T x + s_integral zeta;
  // 0 for the published law (design_sliding_mode).
  double s_integral{0.0};
};

/// The pole at zero must be present (|p| <= 1e-9 max(1, max|p_i|)): it is the direction that the
/// switching term, not the linear term, controls (Cristi1990, after eq. 16).
[[nodiscard]] core::DesignStatus design_sliding_mode(const model::DivePlaneModel& m,
                                                     const core::Poles<3>& poles,
                                                     SlidingModeDesign& out) noexcept;

/// The same design on the model augmented with zeta' = z (the depth error's integral), with
/// `integral_pole` (< 0) as its fourth pole. zeta's column of the augmented A is zero, so its gain
/// k_zeta = s^T A_aug e_zeta / s^T b is 0: zeta acts through sigma alone, and every equilibrium of
/// the closed loop (a constant disturbance, a biased pitch estimate) has z = zeta' = 0.
[[nodiscard]] core::DesignStatus design_sliding_mode_integral(const model::DivePlaneModel& m,
                                                              const core::Poles<3>& poles, double integral_pole,
                                                              SlidingModeDesign& out) noexcept;

}  // namespace divepilot::control
