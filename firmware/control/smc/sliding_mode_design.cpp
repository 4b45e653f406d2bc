#include "control/smc/sliding_mode_design.hpp"

#include <algorithm>
#include <cmath>

#include "core/left_null_vector.hpp"
#include "core/pole_placement.hpp"

namespace divepilot::control {

using core::DesignError;
using core::DesignStatus;

namespace {

/// Cristi1990's condition: one of the surface's poles at 0 (relative to the largest).
DesignStatus check_pole_at_zero(const core::Poles<3>& poles) noexcept {
  double largest = 1.0;
  for (const auto& p : poles) largest = std::max(largest, std::abs(p));
  const bool has_zero = std::any_of(poles.begin(), poles.end(),
                                    [&](const auto& p) { return std::abs(p) <= 1e-9 * largest; });
  if (!has_zero) {
    return DesignStatus::failure(DesignError::no_pole_at_zero,
                                 "sliding-mode design needs one closed-loop pole at 0");
  }
  return DesignStatus::success();
}

/// Pole placement, then s as the left null vector of A - b k scaled to s_q = 1, then k recomputed
/// from s so that the linear term and the surface are exactly consistent (sigma' = -eta^2 satsgn on
/// the nominal model): k = (s^T b)^-1 s^T A.
template <int N>
DesignStatus surface(const Eigen::Matrix<double, N, N>& a, const Eigen::Matrix<double, N, 1>& b,
                     const core::Poles<N>& poles, Eigen::Matrix<double, 1, N>& k,
                     Eigen::Matrix<double, N, 1>& s) noexcept {
  if (const auto st = core::place_poles<N>(a, b, poles, k); !st.ok()) return st;
  const Eigen::Matrix<double, N, N> ac = a - b * k;
  if (const auto st = core::left_null_vector<N>(ac, s); !st.ok()) return st;
  // s_q = 0 would make s^T b = 0 for b = [b, 0, 0 ...]: the surface could not be steered.
  if (!(std::abs(s(model::kPitchRate)) > 1e-12)) {
    return DesignStatus::failure(DesignError::not_controllable, "s^T b = 0: surface not reachable");
  }
  s /= s(model::kPitchRate);
  k = s.transpose() * a / s.dot(b);
  if (!k.allFinite()) return DesignStatus::failure(DesignError::not_finite, "gain is not finite");
  return DesignStatus::success();
}

}  // namespace

DesignStatus design_sliding_mode(const model::DivePlaneModel& m, const core::Poles<3>& poles,
                                 SlidingModeDesign& out) noexcept {
  if (!m.finite()) return DesignStatus::failure(DesignError::not_finite, "model is not finite");
  if (const auto st = check_pole_at_zero(poles); !st.ok()) return st;
  SlidingModeDesign d;
  d.a = m.a_matrix();
  d.b = m.b_vector();
  if (const auto st = surface<3>(d.a, d.b, poles, d.k, d.s); !st.ok()) return st;
  d.s_t_b = d.s.dot(d.b);
  out = d;
  return DesignStatus::success();
}

DesignStatus design_sliding_mode_integral(const model::DivePlaneModel& m, const core::Poles<3>& poles,
                                          double integral_pole, SlidingModeDesign& out) noexcept {
  if (!m.finite()) return DesignStatus::failure(DesignError::not_finite, "model is not finite");
  if (!(integral_pole < 0.0) || !std::isfinite(integral_pole)) {
    return DesignStatus::failure(DesignError::bad_argument, "the integral's pole must be real and < 0");
  }
  if (const auto st = check_pole_at_zero(poles); !st.ok()) return st;
  using Matrix4 = Eigen::Matrix<double, 4, 4>;
  using Vector4 = Eigen::Matrix<double, 4, 1>;
  Matrix4 a = Matrix4::Zero();
  a.topLeftCorner<3, 3>() = m.a_matrix();
  a(3, model::kDepth) = 1.0;  // zeta' = z
  Vector4 b = Vector4::Zero();
  b.head<3>() = m.b_vector();
  const core::Poles<4> p4{poles[0], poles[1], poles[2], integral_pole};
  Eigen::Matrix<double, 1, 4> k;
  Vector4 s;
  if (const auto st = surface<4>(a, b, p4, k, s); !st.ok()) return st;
  SlidingModeDesign d;
  d.a = m.a_matrix();
  d.b = m.b_vector();
  d.k = k.head<3>();
  d.s = s.head<3>();
  d.s_integral = s(3);
  d.s_t_b = d.s.dot(d.b);
  out = d;
  return DesignStatus::success();
}

}  // namespace divepilot::control
