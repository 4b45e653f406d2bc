#include "control/sosm/rhnn_observer.hpp"

#include <cmath>
#include <numbers>

namespace divepilot::control {

double RhnnObserver::hermite_function(int n, double s) noexcept {
  // Physicists' Hermite polynomials by their recurrence H_{k+1} = 2s H_k − 2k H_{k−1}, and the
  // normalisation 1 / sqrt(2^n n! sqrt(pi)).
  double h_prev = 1.0;
  double h = 2.0 * s;
  if (n == 0) h = 1.0;
  for (int k = 1; k < n; ++k) {
    const double next = 2.0 * s * h - 2.0 * static_cast<double>(k) * h_prev;
    h_prev = h;
    h = next;
  }
  double norm = std::sqrt(std::sqrt(std::numbers::pi));
  for (int k = 1; k <= n; ++k) norm *= std::sqrt(2.0 * static_cast<double>(k));
  return h * std::exp(-0.5 * s * s) / norm;
}

void RhnnObserver::reset(double x) noexcept {
  x_ = std::isfinite(x) ? x : 0.0;
  z_ = x_;
  a_ = p_.a0;
  eps_ = 0.0;
  estimate_ = 0.0;
  psi_.fill(0.0);
  w_i_.fill(0.0);
}

double RhnnObserver::weight_norm() const noexcept {
  double s = 0.0;
  for (double w : w_i_) s += w * w;
  return std::sqrt(s);
}

double RhnnObserver::update(double x, double f, double aux, double dt_s) noexcept {
  if (!std::isfinite(x) || !std::isfinite(f) || !std::isfinite(aux) || !(dt_s > 0.0)) return estimate_;
  x_ = x;
  const double e = x_ - z_;

  // Hidden layer: every node sees the same scaled inputs (one input weight each) and its own
  // previous output; the Hermite functions of different order make the nodes differ.
  const double u = x_ / p_.state_scale + aux / p_.aux_scale;
  for (std::size_t j = 0; j < kHidden; ++j) {
    psi_[j] = hermite_function(static_cast<int>(j), u + p_.recurrence * psi_[j]);
  }

  // Integral weights: gradient step, projected onto the ball ‖W_I‖ <= M_I (the radial part of
  // an outward step removed on the boundary, and a final rescale against the discrete overshoot).
  std::array<double, kHidden> step{};
  double radial = 0.0;
  for (std::size_t j = 0; j < kHidden; ++j) {
    step[j] = p_.beta_i * psi_[j] * e * dt_s;
    radial += w_i_[j] * step[j];
  }
  const double norm = weight_norm();
  if (norm >= p_.max_weight && radial > 0.0) {
    for (std::size_t j = 0; j < kHidden; ++j) step[j] -= radial * w_i_[j] / (norm * norm);
  }
  for (std::size_t j = 0; j < kHidden; ++j) w_i_[j] += step[j];
  const double after = weight_norm();
  if (after > p_.max_weight) {
    for (double& w : w_i_) w *= p_.max_weight / after;
  }

  double f_hat = 0.0;
  for (std::size_t j = 0; j < kHidden; ++j) f_hat += (p_.beta_p * psi_[j] * e + w_i_[j]) * psi_[j];

  // Robust term with the adaptive bound; a decays towards 0 (kept positive).
  eps_ = std::fmin(eps_ + p_.b2 * std::fabs(e) * dt_s, p_.max_bound);
  a_ = std::fmax(a_ * std::exp(-p_.b1 * dt_s), 1e-9);
  const double iota = eps_ * eps_ * e / (eps_ * std::fabs(e) + a_);

  estimate_ = f_hat + iota;
  // Observer state, forward Euler over the cycle.
  z_ += (f + estimate_ + p_.lambda * e) * dt_s;
  return estimate_;
}

}  // namespace divepilot::control
