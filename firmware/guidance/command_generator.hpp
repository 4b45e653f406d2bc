#pragma once
// Fourth-order command generator of Chockalingam (thesis, sec. 4.5): the depth reference zr and
// its first three derivatives, which the inverse and redefined-output laws need, from a depth
// command zc:
//     zr'''' = lambda^4 (zc - zr) - 4 lambda^3 zr''' - 6 lambda^2 zr'' - 4 lambda zr',
// i.e. zr = lambda^4 / (s + lambda)^4 zc. The command first passes a rate limiter (the depth-rate
// limit). lambda^4/(s+lambda)^4 has a non-negative impulse response (lambda^4 t^3 e^-lambda t / 6)
// of unit area, so the reference's rate is a weighted mean of the limited command's rate and
// never exceeds the limit either.
//
// Discrete form: exact zero-order-hold discretisation of the chain for the cycle period, so the
// samples equal the continuous response to the (piecewise-constant) limited command.

#include <Eigen/Core>

#include "core/design_status.hpp"
#include "core/rate_limiter.hpp"

namespace divepilot::guidance {

struct DepthReference {
  double z_m{0.0};         // zr
  double rate_m_s{0.0};    // zr'
  double accel_m_s2{0.0};  // zr''
  double jerk_m_s3{0.0};   // zr'''
};

struct CommandGeneratorConfig {
  double lambda_rad_s{0.2};      // bandwidth; the 2 % settling time of a step is about 9.2/lambda
  double max_rate_m_s{0.5};      // depth-rate limit (<= 0: no limit)
  double period_s{0.02};
};

class CommandGenerator {
 public:
  /// Designs the discrete chain; the reference starts at rest at `initial_depth_m`.
  [[nodiscard]] core::DesignStatus init(const CommandGeneratorConfig& config,
                                        double initial_depth_m) noexcept;

  /// One cycle with depth command zc. A non-finite command holds the last limited command.
  const DepthReference& step(double command_m) noexcept;

  /// Restart at rest at `depth_m` (e.g. when a mission leg starts from the present depth).
  void reset(double depth_m) noexcept;

  /// A new depth-rate limit from the next step on (<= 0: none): the limit may follow the
  /// vehicle's speed. The limited command keeps its present value.
  void set_max_rate(double max_rate_m_s) noexcept;

  [[nodiscard]] const DepthReference& reference() const noexcept { return ref_; }

 private:
  using Vec4 = Eigen::Matrix<double, 4, 1>;
  using Mat4 = Eigen::Matrix<double, 4, 4>;

  Mat4 ad_{Mat4::Identity()};
  Vec4 bd_{Vec4::Zero()};
  Vec4 x_{Vec4::Zero()};  // [zr, zr', zr'', zr''']
  core::RateLimiter limiter_{0.0, 1.0};
  double period_s_{0.02};
  double max_rate_m_s_{0.0};
  DepthReference ref_{};
};

}  // namespace divepilot::guidance
