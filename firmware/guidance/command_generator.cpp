#include "guidance/command_generator.hpp"

#include <cmath>

#include "core/discretise.hpp"

namespace divepilot::guidance {

core::DesignStatus CommandGenerator::init(const CommandGeneratorConfig& config,
                                          double initial_depth_m) noexcept {
  const double l = config.lambda_rad_s;
  if (!(l > 0.0) || !std::isfinite(l)) {
    return core::DesignStatus::failure(core::DesignError::bad_argument, "lambda must be > 0");
  }
  if (!(config.period_s > 0.0)) {
    return core::DesignStatus::failure(core::DesignError::bad_argument, "period must be > 0");
  }
  if (!std::isfinite(initial_depth_m)) {
    return core::DesignStatus::failure(core::DesignError::not_finite, "initial depth is not finite");
  }
  // Companion form of (s + l)^4 = s^4 + 4l s^3 + 6l^2 s^2 + 4l^3 s + l^4, input zc, gain l^4.
  Mat4 a = Mat4::Zero();
  a(0, 1) = 1.0;
  a(1, 2) = 1.0;
  a(2, 3) = 1.0;
  a(3, 0) = -l * l * l * l;
  a(3, 1) = -4.0 * l * l * l;
  a(3, 2) = -6.0 * l * l;
  a(3, 3) = -4.0 * l;
  Vec4 b = Vec4::Zero();
  b(3) = l * l * l * l;
  core::DiscreteModel<4> d;
  if (const auto st = core::discretise_zoh<4>(a, b, config.period_s, d); !st.ok()) return st;
  ad_ = d.ad;
  bd_ = d.bd;
  period_s_ = config.period_s;
  max_rate_m_s_ = config.max_rate_m_s;
  limiter_ = core::RateLimiter(config.max_rate_m_s, config.period_s, initial_depth_m);
  reset(initial_depth_m);
  return core::DesignStatus::success();
}

void CommandGenerator::reset(double depth_m) noexcept {
  x_ = Vec4::Zero();
  x_(0) = depth_m;
  limiter_.reset(depth_m);
  ref_ = DepthReference{depth_m, 0.0, 0.0, 0.0};
}

void CommandGenerator::set_max_rate(double max_rate_m_s) noexcept {
  if (max_rate_m_s == max_rate_m_s_ || !std::isfinite(max_rate_m_s)) return;
  max_rate_m_s_ = max_rate_m_s;
  limiter_ = core::RateLimiter(max_rate_m_s, period_s_, limiter_.value());
}

const DepthReference& CommandGenerator::step(double command_m) noexcept {
  const double zc = limiter_.step(command_m);
  x_ = (ad_ * x_ + bd_ * zc).eval();
  ref_ = DepthReference{x_(0), x_(1), x_(2), x_(3)};
  return ref_;
}

}  // namespace divepilot::guidance
