#pragma once
// Water current in the vehicle's vertical plane (earth axes: x along the track, z down): a constant
// part plus an optional first-order Gauss-Markov variation on each axis, ḃ = −b/T + w, with
// stationary standard deviation σ, sampled exactly: b ← e^{−h/T} b + σ·sqrt(1 − e^{−2h/T})·N(0,1).

#include <cstdint>

#include "physics/random.hpp"

namespace divepilot::sil {

struct CurrentConfig {
  double x_m_s = 0.0;  // along the track: negative is a head current
  double z_m_s = 0.0;  // vertical, down positive (upwelling < 0)
  double gauss_markov_time_constant_s = 0.0;  // 0: no variation
  double gauss_markov_sigma_m_s = 0.0;
  std::uint64_t seed = 0;
};

class Current {
 public:
  explicit Current(const CurrentConfig& c) noexcept : c_(c), rng_(c.seed) {}

  void step(double h) noexcept;
  [[nodiscard]] double x_m_s() const noexcept { return c_.x_m_s + bx_; }
  [[nodiscard]] double z_m_s() const noexcept { return c_.z_m_s + bz_; }

 private:
  CurrentConfig c_;
  Random rng_;
  double bx_ = 0.0;
  double bz_ = 0.0;
};

}  // namespace divepilot::sil
