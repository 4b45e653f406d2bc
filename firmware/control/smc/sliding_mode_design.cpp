#include "control/smc/sliding_mode_design.hpp"

#include <algorithm>
#include <cmath>

#include "core/left_null_vector.hpp"
#include "core/pole_placement.hpp"

namespace divepilot::control {

using core::DesignError;
using core::DesignStatus;

DesignStatus design_sliding_mode(const model::DivePlaneModel& m, const core::Poles<3>& poles,
                                 SlidingModeDesign& out) noexcept {
  if (!m.finite()) return DesignStatus::failure(DesignError::not_finite, "model is not finite");
  double largest = 1.0;
  for (const auto& p : poles) largest = std::max(largest, std::abs(p));
  const bool has_zero = std::any_of(poles.begin(), poles.end(),
                                    [&](const auto& p) { return std::abs(p) <= 1e-9 * largest; });
  if (!has_zero) {
    return DesignStatus::failure(DesignError::no_pole_at_zero,
                                 "sliding-mode design needs one closed-loop pole at 0");
  }
  SlidingModeDesign d;
  d.a = m.a_matrix();
  d.b = m.b_vector();
  if (const auto st = core::place_poles<3>(d.a, d.b, poles, d.k); !st.ok()) return st;
  const model::StateMatrix ac = d.a - d.b * d.k;
  model::StateVector s;
  if (const auto st = core::left_null_vector<3>(ac, s); !st.ok()) return st;
  // s_q = 0 would make s^T b = 0 for b = [b, 0, 0]: the surface could not be steered.
  if (!(std::abs(s(model::kPitchRate)) > 1e-12)) {
    return DesignStatus::failure(DesignError::not_controllable, "s^T b = 0: surface not reachable");
  }
  d.s = s / s(model::kPitchRate);
  d.s_t_b = d.s.dot(d.b);
  // k = (s^T b)^-1 s^T A holds by construction; recompute from s so that the linear term and the
  // surface are exactly consistent (sigma' = -eta^2 satsgn on the nominal model).
  d.k = d.s.transpose() * d.a / d.s_t_b;
  if (!d.k.allFinite()) return DesignStatus::failure(DesignError::not_finite, "gain is not finite");
  out = d;
  return DesignStatus::success();
}

}  // namespace divepilot::control
