#pragma once
// Single-input pole placement (Ackermann's formula) for small fixed-size models.

#include <Eigen/Core>
#include <Eigen/LU>

#include "core/controllability.hpp"
#include "core/design_status.hpp"
#include "core/poles.hpp"

namespace divepilot::core {

/// k (row vector) such that eig(A - b k) = poles.
///
/// Ackermann: k = e_N^T C^-1 phi(A), C the controllability matrix, phi the desired characteristic
/// polynomial. C^-1 is never formed: w solves C^T w = e_N by full-pivoting LU (fixed size, no
/// heap, bounded time) and k = w^T phi(A). For N <= 4 and models scaled like the dive plane this
/// is accurate to ~1e-12; the controllability test rejects near-singular C first (its Hadamard
/// ratio below `rank_tolerance`; a caller that has established controllability otherwise, on
/// a better-conditioned pair, may lower it).
template <int N>
[[nodiscard]] DesignStatus place_poles(const Eigen::Matrix<double, N, N>& a,
                                       const Eigen::Matrix<double, N, 1>& b, const Poles<N>& poles,
                                       Eigen::Matrix<double, 1, N>& k,
                                       double rank_tolerance = kRankRatioTolerance) noexcept {
  if (!a.allFinite() || !b.allFinite()) {
    return DesignStatus::failure(DesignError::not_finite, "model matrix is not finite");
  }
  Eigen::Matrix<double, N, 1> coeffs;
  if (const auto st = characteristic_polynomial<N>(poles, coeffs); !st.ok()) return st;
  const Eigen::Matrix<double, N, N> c = controllability_matrix<N>(a, b);
  if (hadamard_ratio<N>(c) < rank_tolerance) {
    return DesignStatus::failure(DesignError::not_controllable, "(A, b) is not controllable");
  }
  Eigen::Matrix<double, N, 1> e_last = Eigen::Matrix<double, N, 1>::Zero();
  e_last(N - 1) = 1.0;
  const Eigen::Matrix<double, N, 1> w = c.transpose().fullPivLu().solve(e_last);
  const Eigen::Matrix<double, 1, N> gain = w.transpose() * matrix_polynomial<N>(a, coeffs);
  if (!gain.allFinite()) {
    return DesignStatus::failure(DesignError::not_finite, "pole placement gain is not finite");
  }
  k = gain;
  return DesignStatus::success();
}

}  // namespace divepilot::core
