#include "control/nmp/output_redefinition.hpp"

#include <cmath>

#include <Eigen/LU>

namespace divepilot::control {

using core::DesignError;
using core::DesignStatus;

std::complex<double> transfer_at(const model::HeavePitchMatrix& a, const model::HeavePitchVector& b,
                                 const model::HeavePitchRow& c, std::complex<double> s) noexcept {
  using CMat = Eigen::Matrix<std::complex<double>, 4, 4>;
  const CMat si_a = s * CMat::Identity() - a.cast<std::complex<double>>();
  const Eigen::Matrix<std::complex<double>, 4, 1> x = si_a.partialPivLu().solve(b.cast<std::complex<double>>());
  return (c.cast<std::complex<double>>() * x)(0);
}

DesignStatus redefine_depth_output(const model::HeavePitchModel& m, OutputRedefinition& out) noexcept {
  if (!m.finite()) return DesignStatus::failure(DesignError::not_finite, "output redefinition: model not finite");
  constexpr int n = 4;
  const model::HeavePitchMatrix& a = m.a;
  // Faddeev-LeVerrier: the characteristic polynomial and L = [M1 b, ..., Mn b].
  std::array<double, n + 1> cp{};  // cp[i]: coefficient of s^i, cp[n] = 1
  cp[n] = 1.0;
  model::HeavePitchMatrix mk = model::HeavePitchMatrix::Identity();
  model::HeavePitchMatrix l;
  for (int k = 1; k <= n; ++k) {
    if (k > 1) mk = a * mk + cp[static_cast<std::size_t>(n - k + 1)] * model::HeavePitchMatrix::Identity();
    l.col(k - 1) = mk * m.b;
    cp[static_cast<std::size_t>(n - k)] = -(a * mk).trace() / k;
  }
  // H's numerator: the coefficient of s^(n-k) is c Mk b (c: the depth row).
  model::HeavePitchRow depth_row = model::HeavePitchRow::Zero();
  depth_row(model::kHpDepth) = 1.0;
  const model::HeavePitchRow num = depth_row * l;  // num(k-1): coefficient of s^(n-k)
  OutputRedefinition r;
  for (int i = 0; i < n; ++i) r.denominator[static_cast<std::size_t>(i)] = cp[static_cast<std::size_t>(i)];
  for (int k = 1; k <= n; ++k) r.h_numerator[static_cast<std::size_t>(n - k)] = num(k - 1);
  // Degree 2: no direct plane term in ż (c b = 0), a plane-to-depth path through w and θ (c A b ≠ 0).
  const double scale = l.cwiseAbs().maxCoeff();
  const double k2 = r.h_numerator[2];
  if (!(std::fabs(r.h_numerator[3]) <= 1e-12 * scale) || !(std::fabs(k2) > 1e-9 * scale)) {
    return DesignStatus::failure(DesignError::bad_argument,
                                 "output redefinition: z/delta is not of relative degree 2");
  }
  const double p1 = r.h_numerator[1] / k2;
  const double p0 = r.h_numerator[0] / k2;
  const double disc = p1 * p1 - 4.0 * p0;
  if (!(disc > 0.0)) return DesignStatus::failure(DesignError::bad_argument, "output redefinition: complex zeros");
  // The roots of s² + p1 s + p0, the larger-magnitude one first (stable against cancellation).
  const double big = -0.5 * (p1 + std::copysign(std::sqrt(disc), p1));
  const double small = p0 / big;
  const double mu = big > small ? big : small;
  const double stable = big > small ? small : big;
  if (!(mu > 0.0) || !(stable < 0.0)) {
    return DesignStatus::failure(DesignError::bad_argument,
                                 "output redefinition: needs one zero in each half plane");
  }
  // Ha = H / (1 − s/μ): k2 (s − μ)(s − z1) · (−μ) / (s − μ) = −μ k2 (s − z1).
  r.ha_numerator = {mu * k2 * stable, -mu * k2, 0.0, 0.0};
  // C L = Q, Q ordered as L's columns (s^(n-1) .. s^0).
  model::HeavePitchRow q;
  for (int k = 1; k <= n; ++k) q(k - 1) = r.ha_numerator[static_cast<std::size_t>(n - k)];
  const Eigen::FullPivLU<model::HeavePitchMatrix> lu(l);
  if (lu.rank() < n) return DesignStatus::failure(DesignError::not_controllable, "output redefinition: (A, b) not controllable");
  r.c = Eigen::FullPivLU<model::HeavePitchMatrix>(l.transpose()).solve(q.transpose()).transpose();  // Lᵀ Cᵀ = Qᵀ
  if (!r.c.allFinite()) return DesignStatus::failure(DesignError::not_finite, "output redefinition: C not finite");
  r.unstable_zero = mu;
  r.stable_zero = stable;
  r.high_frequency_gain = k2;
  out = r;
  return DesignStatus::success();
}

}  // namespace divepilot::control
