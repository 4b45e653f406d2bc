#pragma once
// Matrix exponential of a small fixed-size matrix: diagonal Pade(6,6) with scaling and squaring.

#include <cmath>

#include <Eigen/Core>
#include <Eigen/LU>

#include "core/design_status.hpp"

namespace divepilot::core {

/// e^M. M is scaled by 2^-s so that |M|_1 2^-s <= 1/4 (Moler & Van Loan, "Nineteen dubious
/// ways...", SIAM Review 2003, method 3: at 1/2 the (6,6) approximant's backward error bound is
/// 2^(3-12) 6!6!/(12!13!) = 3.4e-16, so 1/4 leaves margin), then squared s times. Own code rather than Eigen's unsupported
/// MatrixFunctions so the heap-freedom and the bounded loop count are ours to guarantee
/// (s <= 64; larger norms are reported as not finite).
template <int N>
[[nodiscard]] DesignStatus matrix_exponential(const Eigen::Matrix<double, N, N>& m,
                                              Eigen::Matrix<double, N, N>& result) noexcept {
  using Mat = Eigen::Matrix<double, N, N>;
  if (!m.allFinite()) return DesignStatus::failure(DesignError::not_finite, "matrix is not finite");
  const double norm1 = m.cwiseAbs().colwise().sum().maxCoeff();
  int squarings = 0;
  double scaled_norm = norm1;
  while (scaled_norm > 0.25) {
    scaled_norm *= 0.5;
    if (++squarings > 64) {
      return DesignStatus::failure(DesignError::not_finite, "matrix norm too large for expm");
    }
  }
  const Mat x = m * std::ldexp(1.0, -squarings);
  constexpr int kOrder = 6;
  Mat numerator = Mat::Identity();
  Mat denominator = Mat::Identity();
  Mat power = Mat::Identity();
  double coeff = 1.0;
  double sign = 1.0;
  for (int j = 1; j <= kOrder; ++j) {
    coeff *= static_cast<double>(kOrder - j + 1) / static_cast<double>(j * (2 * kOrder - j + 1));
    power = (power * x).eval();
    sign = -sign;
    numerator += coeff * power;
    denominator += (sign * coeff) * power;
  }
  Mat e = denominator.partialPivLu().solve(numerator);
  for (int i = 0; i < squarings; ++i) e = (e * e).eval();
  if (!e.allFinite()) return DesignStatus::failure(DesignError::not_finite, "expm overflowed");
  result = e;
  return DesignStatus::success();
}

}  // namespace divepilot::core
