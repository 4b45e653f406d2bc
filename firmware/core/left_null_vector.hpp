#pragma once
// Left null vector of a matrix of rank N-1 (the sliding surface of Cristi1990, eq. 17).

#include <cmath>

#include <Eigen/Core>
#include <Eigen/LU>

#include "core/design_status.hpp"

namespace divepilot::core {

namespace detail {
template <int N>
[[nodiscard]] double cofactor(const Eigen::Matrix<double, N, N>& m, int row, int col) noexcept {
  Eigen::Matrix<double, N - 1, N - 1> minor;
  for (int i = 0, mi = 0; i < N; ++i) {
    if (i == row) continue;
    for (int j = 0, mj = 0; j < N; ++j) {
      if (j == col) continue;
      minor(mi, mj) = m(i, j);
      ++mj;
    }
    ++mi;
  }
  const double sign = ((row + col) % 2 == 0) ? 1.0 : -1.0;
  return sign * minor.determinant();
}
}  // namespace detail

/// s with s^T M = 0 and |s| = 1, for M of rank exactly N-1.
///
/// Uses the adjugate: adj(M) M = det(M) I = 0, so every row of adj(M) is a left null vector and,
/// for rank N-1, adj(M) has rank 1. The row of largest norm is taken. Closed form (cofactors are
/// (N-1)x(N-1) determinants): no iteration, bounded time, no heap -- usable in the on-line
/// re-design. The rank tests are relative to |M|^(N-1) (the scale of a cofactor) and to |M|.
template <int N>
[[nodiscard]] DesignStatus left_null_vector(const Eigen::Matrix<double, N, N>& m,
                                            Eigen::Matrix<double, N, 1>& s) noexcept {
  static_assert(N >= 2 && N <= 4, "closed-form cofactors are meant for small models");
  if (!m.allFinite()) return DesignStatus::failure(DesignError::not_finite, "matrix is not finite");
  const double scale = m.norm();
  if (!(scale > 0.0)) {
    return DesignStatus::failure(DesignError::rank_too_low, "matrix is zero: null space not unique");
  }
  Eigen::Matrix<double, N, N> adj;  // adj(i, j) = cofactor(j, i)
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) adj(i, j) = detail::cofactor<N>(m, j, i);
  }
  int best = 0;
  for (int i = 1; i < N; ++i) {
    if (adj.row(i).squaredNorm() > adj.row(best).squaredNorm()) best = i;
  }
  const double best_norm = adj.row(best).norm();
  if (!(best_norm > 1e-10 * std::pow(scale, N - 1))) {
    return DesignStatus::failure(DesignError::rank_too_low,
                                 "rank below N-1: left null vector not unique");
  }
  const Eigen::Matrix<double, N, 1> v = adj.row(best).transpose() / best_norm;
  if ((v.transpose() * m).norm() > 1e-8 * scale) {
    return DesignStatus::failure(DesignError::rank_not_deficient,
                                 "matrix has full rank: no left null vector");
  }
  s = v;
  return DesignStatus::success();
}

}  // namespace divepilot::core
