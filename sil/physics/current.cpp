#include "physics/current.hpp"

#include <cmath>

namespace divepilot::sil {

void Current::step(double h) noexcept {
  if (c_.gauss_markov_time_constant_s <= 0.0 || c_.gauss_markov_sigma_m_s <= 0.0) return;
  const double phi = std::exp(-h / c_.gauss_markov_time_constant_s);
  const double drive = c_.gauss_markov_sigma_m_s * std::sqrt(1.0 - phi * phi);
  bx_ = phi * bx_ + drive * rng_.normal();
  bz_ = phi * bz_ + drive * rng_.normal();
}

}  // namespace divepilot::sil
