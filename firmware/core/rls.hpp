#pragma once
// Recursive least squares with exponential forgetting, a covariance trace ceiling, a
// persistence-of-excitation test and box projection of the estimate.

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace divepilot::core {

template <int P>
struct RlsConfig {
  double forgetting{0.999};        // lambda in (0, 1]; memory ~ 1/(1-lambda) samples
  double initial_covariance{1e3};  // P(0) = p0 I
  double trace_ceiling{1e4};       // trace(P) is scaled back to this: no wind-up without excitation
  double excitation_forgetting{0.99};  // memory of the excitation (information) estimate
  double excitation_threshold{1e-8};   // lambda_min of the mean information matrix for PE
  Eigen::Matrix<double, P, 1> lower = Eigen::Matrix<double, P, 1>::Constant(-1e300);
  Eigen::Matrix<double, P, 1> upper = Eigen::Matrix<double, P, 1>::Constant(1e300);
};

/// Estimates theta in y(k) = phi(k)^T theta + e(k).
///
/// Update (Astrom & Wittenmark, Adaptive Control, 2nd ed., sec. 2.2, eq. 2.21 with forgetting):
///   eps = y - phi^T theta,  g = P phi / (lambda + phi^T P phi),  theta += g eps,
///   P = (P - g phi^T P) / lambda.
/// Without excitation P grows like lambda^-k (covariance wind-up, sec. 11.3); here trace(P) is
/// scaled down to `trace_ceiling` whenever it exceeds it, which keeps P positive definite and
/// bounded. Persistence of excitation is judged on R = (1 - lambda_e) sum lambda_e^j phi phi^T:
/// it holds when R - threshold I is positive definite (an LLT succeeds), i.e. when lambda_min(R)
/// exceeds the threshold -- a fixed-cost test, no eigen-iteration in the cycle.
template <int P>
class Rls {
 public:
  using Vec = Eigen::Matrix<double, P, 1>;
  using Mat = Eigen::Matrix<double, P, P>;

  explicit Rls(const RlsConfig<P>& config, const Vec& initial = Vec::Zero()) noexcept
      : cfg_(config) {
    reset(initial);
  }

  void reset(const Vec& initial) noexcept {
    theta_ = initial.cwiseMax(cfg_.lower).cwiseMin(cfg_.upper);
    cov_ = Mat::Identity() * cfg_.initial_covariance;
    info_.setZero();
    prediction_error_ = 0.0;
    excited_ = false;
  }

  /// One least-squares sample. Returns false (and leaves the state untouched) on non-finite data.
  bool update(const Vec& phi, double y) noexcept {
    if (!phi.allFinite() || !std::isfinite(y)) return false;
    prediction_error_ = y - phi.dot(theta_);
    const Vec p_phi = cov_ * phi;
    const double denom = cfg_.forgetting + phi.dot(p_phi);
    const Vec gain = p_phi / denom;
    theta_ += gain * prediction_error_;
    cov_ = (cov_ - gain * p_phi.transpose()) / cfg_.forgetting;
    cov_ = (0.5 * (cov_ + cov_.transpose())).eval();  // keep it symmetric against round-off
    finish(phi);
    return true;
  }

  /// One recursive instrumental-variable sample (Ljung, System Identification, 2nd ed.,
  /// eq. 11.21 with forgetting): g = P zeta / (lambda + phi^T P zeta), P = (P - g phi^T P)/lambda.
  /// Least squares with noisy past outputs in phi is biased (errors in variables); instruments
  /// zeta correlated with phi but not with the noise remove the bias. P is not symmetric here.
  bool update_instrumental(const Vec& phi, const Vec& zeta, double y) noexcept {
    if (!phi.allFinite() || !zeta.allFinite() || !std::isfinite(y)) return false;
    prediction_error_ = y - phi.dot(theta_);
    const Vec p_zeta = cov_ * zeta;
    const double denom = cfg_.forgetting + phi.dot(p_zeta);
    if (!(std::abs(denom) > 1e-300)) return false;
    const Vec gain = p_zeta / denom;
    theta_ += gain * prediction_error_;
    cov_ = (cov_ - gain * (phi.transpose() * cov_)) / cfg_.forgetting;
    finish(phi);
    return true;
  }

  [[nodiscard]] const Vec& estimate() const noexcept { return theta_; }
  void set_estimate(const Vec& theta) noexcept { theta_ = theta.cwiseMax(cfg_.lower).cwiseMin(cfg_.upper); }
  [[nodiscard]] const Mat& covariance() const noexcept { return cov_; }
  [[nodiscard]] const Mat& information() const noexcept { return info_; }
  /// A-priori error y - phi^T theta(k-1) of the last update.
  [[nodiscard]] double prediction_error() const noexcept { return prediction_error_; }
  [[nodiscard]] bool persistently_excited() const noexcept { return excited_; }

 private:
  void finish(const Vec& phi) noexcept {
    theta_ = theta_.cwiseMax(cfg_.lower).cwiseMin(cfg_.upper);
    const double tr = std::abs(cov_.trace());
    if (tr > cfg_.trace_ceiling) cov_ *= cfg_.trace_ceiling / tr;
    info_ = cfg_.excitation_forgetting * info_ +
            (1.0 - cfg_.excitation_forgetting) * (phi * phi.transpose());
    const Mat shifted = info_ - cfg_.excitation_threshold * Mat::Identity();
    excited_ = shifted.llt().info() == Eigen::Success;
  }

  RlsConfig<P> cfg_;
  Vec theta_;
  Mat cov_;
  Mat info_;
  double prediction_error_{0.0};
  bool excited_{false};
};

}  // namespace divepilot::core
