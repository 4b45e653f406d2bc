#include "control/nmp/integral_smc.hpp"

#include <algorithm>
#include <cmath>

namespace divepilot::control {

using core::DesignError;
using core::DesignStatus;

DesignStatus IntegralSmc::init(const model::HeavePitchModel& m, const IntegralSmcParams& p, double period_s) noexcept {
  if (!(period_s > 0.0)) return DesignStatus::failure(DesignError::bad_argument, "ismc: period must be > 0");
  if (!(p.plane_limit_rad > 0.0)) return DesignStatus::failure(DesignError::bad_argument, "ismc: plane limit must be > 0");
  for (const double pole : p.poles) {
    if (!(pole < 0.0) || !std::isfinite(pole)) {
      return DesignStatus::failure(DesignError::bad_argument, "ismc: the poles must be real and < 0");
    }
  }
  if (!(p.k1_per_s > 0.0) || !(p.k2_m_s3 >= 0.0) || !(p.epsilon_m_s2 > 0.0) || !std::isfinite(p.k1_per_s) ||
      !std::isfinite(p.k2_m_s3) || !std::isfinite(p.epsilon_m_s2)) {
    return DesignStatus::failure(DesignError::bad_argument, "ismc: k1 and epsilon must be > 0, k2 >= 0");
  }
  IntegralSmc d;
  if (const auto st = d.nf_.init(m); !st.ok()) return st;
  // (s − s1)(s − s2)(s − s3) = s³ + λ2 s² + λ1 s + λ0.
  const double a = p.poles[0], b = p.poles[1], c = p.poles[2];
  d.l2_ = -(a + b + c);
  d.l1_ = a * b + b * c + a * c;
  d.l0_ = -a * b * c;
  d.k1_ = p.k1_per_s;
  d.k2_ = p.k2_m_s3;
  d.eps_ = p.epsilon_m_s2;
  d.limit_ = p.plane_limit_rad;
  d.dt_ = period_s;
  *this = d;
  reset();
  return DesignStatus::success();
}

void IntegralSmc::reset() noexcept {
  integral_ = 0.0;
  s_ = 0.0;
}

double IntegralSmc::reaching(double s) const noexcept { return k1_ * s + k2_ * std::clamp(s / eps_, -1.0, 1.0); }

void IntegralSmc::reset_to(const model::HeavePitchVector& x, double zr, double zr_dot, double zr_ddot,
                           double zr_dddot, double plane_offset, double plane_now) noexcept {
  reset();
  const Eigen::Vector3d xi = nf_.xi(x);
  const double e1 = xi(0) - zr, e2 = xi(1) - zr_dot, e3 = xi(2) - zr_ddot;
  const double target = std::clamp(plane_now, -limit_, limit_);
  if (!xi.allFinite() || !std::isfinite(target) || !std::isfinite(zr_dddot) || !std::isfinite(plane_offset)) return;
  // The v that flies `target`, then the S whose reaching term gives it (the inverse of a
  // piecewise-linear increasing function), then the integral that makes that S.
  const double v = (target + plane_offset) * nf_.b_star() - zr_dddot + nf_.drift(x);
  const double g = -v - l2_ * e3 - l1_ * e2 - l0_ * e1;  // = k1 S + k2 sat(S/ε)
  const double knee = reaching(eps_);
  const double s = std::fabs(g) <= knee ? g / (k1_ + k2_ / eps_) : (g - std::copysign(k2_, g)) / k1_;
  integral_ = (s - e3 - l2_ * e2 - l1_ * e1) / l0_;
}

double IntegralSmc::step(const model::HeavePitchVector& x, double zr, double zr_dot, double zr_ddot,
                         double zr_dddot, double plane_offset) noexcept {
  if (!x.allFinite() || !std::isfinite(zr) || !std::isfinite(zr_dot) || !std::isfinite(zr_ddot) ||
      !std::isfinite(zr_dddot) || !std::isfinite(plane_offset)) {
    return 0.0;
  }
  const Eigen::Vector3d xi = nf_.xi(x);
  const double e1 = xi(0) - zr, e2 = xi(1) - zr_dot, e3 = xi(2) - zr_ddot;
  s_ = e3 + l2_ * e2 + l1_ * e1 + l0_ * integral_;
  const double v = -l2_ * e3 - l1_ * e2 - l0_ * e1 - reaching(s_);
  const double raw = nf_.plane_for(zr_dddot + v, x) - plane_offset;
  const double plane = std::clamp(raw, -limit_, limit_);
  if (plane == raw) integral_ += e1 * dt_;  // anti-windup
  return plane;
}

}  // namespace divepilot::control
