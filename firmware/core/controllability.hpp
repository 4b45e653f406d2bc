#pragma once
// Controllability/observability matrices and a scale-free rank test.

#include <cmath>

#include <Eigen/Core>
#include <Eigen/LU>

namespace divepilot::core {

/// [b, A b, ..., A^(N-1) b].
template <int N>
[[nodiscard]] Eigen::Matrix<double, N, N> controllability_matrix(
    const Eigen::Matrix<double, N, N>& a, const Eigen::Matrix<double, N, 1>& b) noexcept {
  Eigen::Matrix<double, N, N> c;
  c.col(0) = b;
  for (int i = 1; i < N; ++i) c.col(i) = a * c.col(i - 1);
  return c;
}

/// |det M| / prod ||m_i||: 1 for orthogonal columns, 0 for dependent ones, independent of how
/// each column is scaled (Hadamard's inequality). Columns of a controllability matrix differ by
/// powers of |A|, so a plain determinant or rank threshold would depend on the units.
template <int N>
[[nodiscard]] double hadamard_ratio(const Eigen::Matrix<double, N, N>& m) noexcept {
  double norms = 1.0;
  for (int i = 0; i < N; ++i) {
    const double n = m.col(i).norm();
    if (!(n > 0.0)) return 0.0;
    norms *= n;
  }
  const double r = std::abs(m.determinant()) / norms;
  return std::isfinite(r) ? r : 0.0;
}

/// Threshold below which a controllability/observability matrix is treated as singular.
inline constexpr double kRankRatioTolerance = 1e-10;

}  // namespace divepilot::core
