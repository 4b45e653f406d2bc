#pragma once
// Algebraic Riccati equations for LQR gains, at design time (init only: no allocation, Eigen
// fixed-size, bounded iterations, no exceptions).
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

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>

#include "core/design_status.hpp"

namespace divepilot::core {

struct RiccatiOptions {
  int max_iterations{100};
  double tolerance{1e-12};  // relative change of the iterate that ends the iteration
};

/// The stabilising solution of the DARE, and its gain K. R must be symmetric positive definite.
template <int N, int M>
[[nodiscard]] DesignStatus solve_dare(const Eigen::Matrix<double, N, N>& a, const Eigen::Matrix<double, N, M>& b,
                                      const Eigen::Matrix<double, N, N>& q, const Eigen::Matrix<double, M, M>& r,
                                      Eigen::Matrix<double, N, N>& p, Eigen::Matrix<double, M, N>& k,
                                      const RiccatiOptions& opt = {}) noexcept {
  using Mat = Eigen::Matrix<double, N, N>;
  if (!a.allFinite() || !b.allFinite() || !q.allFinite() || !r.allFinite()) {
    return DesignStatus::failure(DesignError::not_finite, "Riccati: an input is not finite");
  }
  const Eigen::PartialPivLU<Eigen::Matrix<double, M, M>> r_lu(r);
  if (!(std::fabs(r_lu.determinant()) > 0.0)) return DesignStatus::failure(DesignError::bad_argument, "Riccati: R is singular");
  Mat ak = a;
  Mat gk = b * r_lu.solve(b.transpose());
  Mat hk = q;
  bool converged = false;
  for (int i = 0; i < opt.max_iterations && !converged; ++i) {
    const Eigen::PartialPivLU<Mat> w(Mat::Identity() + gk * hk);
    const Mat w_a = w.solve(ak);
    const Mat w_g = w.solve(gk);
    const Mat h_next = hk + ak.transpose() * hk * w_a;
    gk = gk + ak * w_g * ak.transpose();
    ak = ak * w_a;
    if (!h_next.allFinite() || !gk.allFinite() || !ak.allFinite()) break;
    converged = (h_next - hk).norm() <= opt.tolerance * h_next.norm();
    hk = h_next;
  }
  if (!converged) {
    return DesignStatus::failure(DesignError::not_controllable,
                                 "Riccati (discrete): no convergence; (A, B) not stabilisable or (Q, A) not detectable");
  }
  p = 0.5 * (hk + hk.transpose());
  const Eigen::Matrix<double, M, M> s = r + b.transpose() * p * b;
  k = s.partialPivLu().solve(b.transpose() * p * a);
  if (!p.allFinite() || !k.allFinite()) return DesignStatus::failure(DesignError::not_finite, "Riccati: result not finite");
  const Eigen::EigenSolver<Mat> closed(a - b * k, false);
  for (int i = 0; i < N; ++i) {
    if (!(std::abs(closed.eigenvalues()(i)) < 1.0)) {
      return DesignStatus::failure(DesignError::not_controllable, "Riccati (discrete): no stabilising solution");
    }
  }
  return DesignStatus::success();
}

/// The stabilising solution of the CARE, and its gain K. R must be symmetric positive definite.
template <int N, int M>
[[nodiscard]] DesignStatus solve_care(const Eigen::Matrix<double, N, N>& a, const Eigen::Matrix<double, N, M>& b,
                                      const Eigen::Matrix<double, N, N>& q, const Eigen::Matrix<double, M, M>& r,
                                      Eigen::Matrix<double, N, N>& p, Eigen::Matrix<double, M, N>& k,
                                      const RiccatiOptions& opt = {}) noexcept {
  constexpr int n2 = 2 * N;
  using Ham = Eigen::Matrix<double, n2, n2>;
  if (!a.allFinite() || !b.allFinite() || !q.allFinite() || !r.allFinite()) {
    return DesignStatus::failure(DesignError::not_finite, "Riccati: an input is not finite");
  }
  const Eigen::PartialPivLU<Eigen::Matrix<double, M, M>> r_lu(r);
  if (!(std::fabs(r_lu.determinant()) > 0.0)) return DesignStatus::failure(DesignError::bad_argument, "Riccati: R is singular");
  Ham z;
  z.template topLeftCorner<N, N>() = a;
  z.template topRightCorner<N, N>() = -b * r_lu.solve(b.transpose());
  z.template bottomLeftCorner<N, N>() = -q;
  z.template bottomRightCorner<N, N>() = -a.transpose();
  bool converged = false;
  for (int i = 0; i < opt.max_iterations && !converged; ++i) {
    const Eigen::PartialPivLU<Ham> lu(z);
    const double det = std::fabs(lu.determinant());
    // Z singular (an eigenvalue at 0): no stabilising solution. Eigenvalues elsewhere on the
    // imaginary axis leave Z regular; the iteration then does not converge, which is reported below.
    if (!(det > 0.0) || !std::isfinite(det)) break;
    const double c = std::pow(det, -1.0 / n2);
    const Ham next = 0.5 * (c * z + lu.inverse() / c);
    if (!next.allFinite()) break;
    converged = (next - z).norm() <= opt.tolerance * next.norm();
    z = next;
  }
  if (!converged) {
    return DesignStatus::failure(DesignError::not_controllable,
                                 "Riccati (continuous): no convergence; (A, B) not stabilisable or (Q, A) not detectable");
  }
  Eigen::Matrix<double, n2, N> lhs;
  lhs.template topRows<N>() = z.template topRightCorner<N, N>();
  lhs.template bottomRows<N>() = z.template bottomRightCorner<N, N>() + Eigen::Matrix<double, N, N>::Identity();
  Eigen::Matrix<double, n2, N> rhs;
  rhs.template topRows<N>() = -(z.template topLeftCorner<N, N>() + Eigen::Matrix<double, N, N>::Identity());
  rhs.template bottomRows<N>() = -z.template bottomLeftCorner<N, N>();
  const Eigen::Matrix<double, N, N> sol = lhs.colPivHouseholderQr().solve(rhs);
  p = 0.5 * (sol + sol.transpose());
  k = r_lu.solve(b.transpose() * p);
  if (!p.allFinite() || !k.allFinite()) return DesignStatus::failure(DesignError::not_finite, "Riccati: result not finite");
  // The sign function converges without a stabilising solution too (an unreachable unstable
  // mode): the gain is then checked, not trusted.
  const Eigen::EigenSolver<Eigen::Matrix<double, N, N>> closed(a - b * k, false);
  for (int i = 0; i < N; ++i) {
    if (!(closed.eigenvalues()(i).real() < 0.0)) {
      return DesignStatus::failure(DesignError::not_controllable, "Riccati (continuous): no stabilising solution");
    }
  }
  return DesignStatus::success();
}

}  // namespace divepilot::core
