#pragma once
// Single-output observer gain by duality with pole placement.

#include <Eigen/Core>

#include "core/design_status.hpp"
#include "core/pole_placement.hpp"

namespace divepilot::core {

/// l such that eig(A - l c) = poles: place_poles(A^T, c^T) gives k with eig(A^T - c^T k) = poles,
/// and A - k^T c is its transpose. `rank_tolerance`: place_poles' observability test.
template <int N>
[[nodiscard]] DesignStatus observer_gain(const Eigen::Matrix<double, N, N>& a,
                                         const Eigen::Matrix<double, 1, N>& c, const Poles<N>& poles,
                                         Eigen::Matrix<double, N, 1>& l,
                                         double rank_tolerance = kRankRatioTolerance) noexcept {
  Eigen::Matrix<double, 1, N> k;
  const DesignStatus st = place_poles<N>(a.transpose(), c.transpose(), poles, k, rank_tolerance);
  if (st.code == DesignError::not_controllable) {
    return DesignStatus::failure(DesignError::not_observable, "(A, c) is not observable");
  }
  if (!st.ok()) return st;
  l = k.transpose();
  return DesignStatus::success();
}

}  // namespace divepilot::core
