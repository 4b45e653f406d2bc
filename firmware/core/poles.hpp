#pragma once
// Closed-loop pole sets and their characteristic polynomials.

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>

#include <Eigen/Core>

#include "core/design_status.hpp"

namespace divepilot::core {

template <int N>
using Poles = std::array<std::complex<double>, static_cast<std::size_t>(N)>;

/// Monic characteristic polynomial prod(s - p_i) = s^N + c[N-1] s^(N-1) + ... + c[0], returned as
/// c (c[i] multiplies s^i). Complex poles must come in conjugate pairs (matched to 1e-9 relative),
/// otherwise the coefficients are not real and no real gain can place them.
template <int N>
[[nodiscard]] DesignStatus characteristic_polynomial(const Poles<N>& poles,
                                                     Eigen::Matrix<double, N, 1>& c) noexcept {
  std::array<std::complex<double>, static_cast<std::size_t>(N) + 1> p{};
  p[0] = 1.0;  // p[j] multiplies s^j of the running product, starting from the constant 1
  int degree = 0;
  for (const auto& root : poles) {
    if (!std::isfinite(root.real()) || !std::isfinite(root.imag())) {
      return DesignStatus::failure(DesignError::not_finite, "pole is not finite");
    }
    ++degree;
    for (int j = degree; j >= 0; --j) {
      const auto uj = static_cast<std::size_t>(j);
      const std::complex<double> lower = (j > 0) ? p[uj - 1] : std::complex<double>{0.0, 0.0};
      p[uj] = lower - root * p[uj];
    }
  }
  double scale = 1.0;
  for (const auto& root : poles) scale += std::abs(root);
  for (int i = 0; i < N; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (std::abs(p[ui].imag()) > 1e-9 * std::pow(scale, N - i)) {
      return DesignStatus::failure(DesignError::unpaired_complex_pole,
                                   "complex pole without its conjugate");
    }
    c(i) = p[ui].real();
  }
  return DesignStatus::success();
}

/// phi(M) = M^N + c[N-1] M^(N-1) + ... + c[0] I by Horner's rule.
template <int N>
[[nodiscard]] Eigen::Matrix<double, N, N> matrix_polynomial(
    const Eigen::Matrix<double, N, N>& m, const Eigen::Matrix<double, N, 1>& c) noexcept {
  Eigen::Matrix<double, N, N> r = m;
  for (int i = N - 1; i >= 1; --i) {
    r.diagonal().array() += c(i);
    r = (r * m).eval();
  }
  r.diagonal().array() += c(0);
  return r;
}

}  // namespace divepilot::core
