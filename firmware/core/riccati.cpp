#include "core/riccati.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>

namespace divepilot::core {

DesignStatus solve_dare_dynamic(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                                const Eigen::MatrixXd& r, Eigen::MatrixXd& p, Eigen::MatrixXd& k,
                                const RiccatiOptions& opt) {
  using Mat = Eigen::MatrixXd;
  const Eigen::Index N = a.rows();
  if (!a.allFinite() || !b.allFinite() || !q.allFinite() || !r.allFinite()) {
    return DesignStatus::failure(DesignError::not_finite, "Riccati: an input is not finite");
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> r_lu(r);
  if (!(std::fabs(r_lu.determinant()) > 0.0)) return DesignStatus::failure(DesignError::bad_argument, "Riccati: R is singular");
  Mat ak = a;
  const Mat eye = Mat::Identity(N, N);
  Mat gk = b * r_lu.solve(b.transpose());
  Mat hk = q;
  bool converged = false;
  for (int i = 0; i < opt.max_iterations && !converged; ++i) {
    const Eigen::PartialPivLU<Mat> w(eye + gk * hk);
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
  const Mat s = r + b.transpose() * p * b;
  k = s.partialPivLu().solve(b.transpose() * p * a);
  if (!p.allFinite() || !k.allFinite()) return DesignStatus::failure(DesignError::not_finite, "Riccati: result not finite");
  const Eigen::EigenSolver<Mat> closed(a - b * k, false);
  for (Eigen::Index i = 0; i < N; ++i) {
    if (!(std::abs(closed.eigenvalues()(i)) < 1.0)) {
      return DesignStatus::failure(DesignError::not_controllable, "Riccati (discrete): no stabilising solution");
    }
  }
  return DesignStatus::success();
}

DesignStatus solve_care_dynamic(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                                const Eigen::MatrixXd& r, Eigen::MatrixXd& p, Eigen::MatrixXd& k,
                                const RiccatiOptions& opt) {
  const Eigen::Index N = a.rows();
  const Eigen::Index n2 = 2 * N;
  using Ham = Eigen::MatrixXd;
  if (!a.allFinite() || !b.allFinite() || !q.allFinite() || !r.allFinite()) {
    return DesignStatus::failure(DesignError::not_finite, "Riccati: an input is not finite");
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> r_lu(r);
  if (!(std::fabs(r_lu.determinant()) > 0.0)) return DesignStatus::failure(DesignError::bad_argument, "Riccati: R is singular");
  Ham z(n2, n2);
  z.topLeftCorner(N, N) = a;
  z.topRightCorner(N, N) = -b * r_lu.solve(b.transpose());
  z.bottomLeftCorner(N, N) = -q;
  z.bottomRightCorner(N, N) = -a.transpose();
  bool converged = false;
  for (int i = 0; i < opt.max_iterations && !converged; ++i) {
    const Eigen::PartialPivLU<Ham> lu(z);
    const double det = std::fabs(lu.determinant());
    // Z singular (an eigenvalue at 0): no stabilising solution. Eigenvalues elsewhere on the
    // imaginary axis leave Z regular; the iteration then does not converge, which is reported below.
    if (!(det > 0.0) || !std::isfinite(det)) break;
    const double c = std::pow(det, -1.0 / static_cast<double>(n2));
    const Ham next = 0.5 * (c * z + lu.inverse() / c);
    if (!next.allFinite()) break;
    converged = (next - z).norm() <= opt.tolerance * next.norm();
    z = next;
  }
  if (!converged) {
    return DesignStatus::failure(DesignError::not_controllable,
                                 "Riccati (continuous): no convergence; (A, B) not stabilisable or (Q, A) not detectable");
  }
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(N, N);
  Eigen::MatrixXd lhs(n2, N);
  lhs.topRows(N) = z.topRightCorner(N, N);
  lhs.bottomRows(N) = z.bottomRightCorner(N, N) + eye;
  Eigen::MatrixXd rhs(n2, N);
  rhs.topRows(N) = -(z.topLeftCorner(N, N) + eye);
  rhs.bottomRows(N) = -z.bottomLeftCorner(N, N);
  const Eigen::MatrixXd sol = lhs.colPivHouseholderQr().solve(rhs);
  p = 0.5 * (sol + sol.transpose());
  k = r_lu.solve(b.transpose() * p);
  if (!p.allFinite() || !k.allFinite()) return DesignStatus::failure(DesignError::not_finite, "Riccati: result not finite");
  // The sign function converges without a stabilising solution too (an unreachable unstable
  // mode): the gain is then checked, not trusted.
  const Eigen::EigenSolver<Eigen::MatrixXd> closed(a - b * k, false);
  for (Eigen::Index i = 0; i < N; ++i) {
    if (!(closed.eigenvalues()(i).real() < 0.0)) {
      return DesignStatus::failure(DesignError::not_controllable, "Riccati (continuous): no stabilising solution");
    }
  }
  return DesignStatus::success();
}

}  // namespace divepilot::core
