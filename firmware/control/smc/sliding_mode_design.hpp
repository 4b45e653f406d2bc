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
};

/// The pole at zero must be present (|p| <= 1e-9 max(1, max|p_i|)): it is the direction that the
/// switching term, not the linear term, controls (Cristi1990, after eq. 16).
[[nodiscard]] core::DesignStatus design_sliding_mode(const model::DivePlaneModel& m,
                                                     const core::Poles<3>& poles,
                                                     SlidingModeDesign& out) noexcept;

}  // namespace divepilot::control
