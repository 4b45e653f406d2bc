#pragma once
// Zero-order-hold discretisation of a single-input linear model.

#include <Eigen/Core>

#include "core/design_status.hpp"
#include "core/matrix_exponential.hpp"

namespace divepilot::core {

template <int N>
struct DiscreteModel {
  Eigen::Matrix<double, N, N> ad;
  Eigen::Matrix<double, N, 1> bd;
};

/// Ad = e^(A T), bd = int_0^T e^(A t) dt b, both read off one exponential of the augmented
/// matrix [[A, b], [0, 0]] T (Van Loan's block trick), which stays exact when A is singular
/// (the dive-plane A always is: depth is a pure integrator).
template <int N>
[[nodiscard]] DesignStatus discretise_zoh(const Eigen::Matrix<double, N, N>& a,
                                          const Eigen::Matrix<double, N, 1>& b, double period_s,
                                          DiscreteModel<N>& out) noexcept {
  if (!(period_s > 0.0)) return DesignStatus::failure(DesignError::bad_argument, "period must be > 0");
  Eigen::Matrix<double, N + 1, N + 1> aug = Eigen::Matrix<double, N + 1, N + 1>::Zero();
  aug.template topLeftCorner<N, N>() = a * period_s;
  aug.template topRightCorner<N, 1>() = b * period_s;
  Eigen::Matrix<double, N + 1, N + 1> e;
  if (const auto st = matrix_exponential<N + 1>(aug, e); !st.ok()) return st;
  out.ad = e.template topLeftCorner<N, N>();
  out.bd = e.template topRightCorner<N, 1>();
  return DesignStatus::success();
}

}  // namespace divepilot::core
