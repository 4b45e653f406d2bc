#pragma once
// Algebraic Riccati equations for LQR gains, at design time (init only: the solvers work on
// dynamic-size Eigen matrices, which allocate, so they are never called from a step; bounded
// iterations; they throw nothing of their own, only std::bad_alloc if memory runs out at init).
// The fixed-size templates below are thin wrappers: the algorithms are compiled once, in
// riccati.cpp (a fixed-size 14 x 14 sign iteration cost minutes to compile).
//   CARE  AᵀP + PA − P B R⁻¹ Bᵀ P + Q = 0                      K = R⁻¹ Bᵀ P,  u = −K x
//   DARE  P = AᵀPA − AᵀPB (R + BᵀPB)⁻¹ BᵀPA + Q                 K = (R + BᵀPB)⁻¹ BᵀPA
// Both need (A, B) stabilisable and (Q^½, A) detectable; P is then the unique symmetric
// stabilising solution. A result whose closed loop A − BK is not stable is reported as a failure.
//
// DARE by the structured doubling algorithm (Chu, Fan, Lin & Wang, "Structure-preserving
// algorithms for periodic discrete-time algebraic Riccati equations", IJC 2004, SDA for the
// time-invariant case): with G0 = B R⁻¹ Bᵀ, H0 = Q, A0 = A and Wk = I + Gk Hk,
//   A(k+1) = Ak Wk⁻¹ Ak,  G(k+1) = Gk + Ak Wk⁻¹ Gk Akᵀ,  H(k+1) = Hk + Akᵀ Hk Wk⁻¹ Ak,
// Hk → P quadratically (Hk is the solution of the Riccati difference equation after 2^k steps).
// CARE by the matrix sign function of the Hamiltonian Z = [[A, −G], [−Q, −Aᵀ]] (Roberts 1980;
// determinant scaling, Byers 1987): Z ← (cZ + (cZ)⁻¹)/2, c = |det Z|^(−1/2N), to S = sign(Z);
// the stable invariant subspace is the null space of S + I, from which [S12; S22 + I] P =
// −[S11 + I; S21] (least squares, 2N equations for N columns).

#include <Eigen/Core>

#include "core/design_status.hpp"

namespace divepilot::core {

struct RiccatiOptions {
  int max_iterations{100};
  double tolerance{1e-12};  // relative change of the iterate that ends the iteration
};

[[nodiscard]] DesignStatus solve_dare_dynamic(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                                              const Eigen::MatrixXd& r, Eigen::MatrixXd& p, Eigen::MatrixXd& k,
                                              const RiccatiOptions& opt);
[[nodiscard]] DesignStatus solve_care_dynamic(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                                              const Eigen::MatrixXd& r, Eigen::MatrixXd& p, Eigen::MatrixXd& k,
                                              const RiccatiOptions& opt);

namespace detail {
// Runs a dynamic-size solver on fixed-size operands; p and k are written only on success.
template <int N, int M, class Solver>
DesignStatus solve_fixed(Solver solver, const Eigen::Matrix<double, N, N>& a, const Eigen::Matrix<double, N, M>& b,
                         const Eigen::Matrix<double, N, N>& q, const Eigen::Matrix<double, M, M>& r,
                         Eigen::Matrix<double, N, N>& p, Eigen::Matrix<double, M, N>& k, const RiccatiOptions& opt) {
  Eigen::MatrixXd pd, kd;
  const DesignStatus st = solver(a, b, q, r, pd, kd, opt);
  if (st.ok()) {
    p = pd;
    k = kd;
  }
  return st;
}
}  // namespace detail

/// The stabilising solution of the DARE, and its gain K. R must be symmetric positive definite.
template <int N, int M>
[[nodiscard]] DesignStatus solve_dare(const Eigen::Matrix<double, N, N>& a, const Eigen::Matrix<double, N, M>& b,
                                      const Eigen::Matrix<double, N, N>& q, const Eigen::Matrix<double, M, M>& r,
                                      Eigen::Matrix<double, N, N>& p, Eigen::Matrix<double, M, N>& k,
                                      const RiccatiOptions& opt = {}) {
  return detail::solve_fixed<N, M>(solve_dare_dynamic, a, b, q, r, p, k, opt);
}

/// The stabilising solution of the CARE, and its gain K. R must be symmetric positive definite.
template <int N, int M>
[[nodiscard]] DesignStatus solve_care(const Eigen::Matrix<double, N, N>& a, const Eigen::Matrix<double, N, M>& b,
                                      const Eigen::Matrix<double, N, N>& q, const Eigen::Matrix<double, M, M>& r,
                                      Eigen::Matrix<double, N, N>& p, Eigen::Matrix<double, M, N>& k,
                                      const RiccatiOptions& opt = {}) {
  return detail::solve_fixed<N, M>(solve_care_dynamic, a, b, q, r, p, k, opt);
}

}  // namespace divepilot::core
