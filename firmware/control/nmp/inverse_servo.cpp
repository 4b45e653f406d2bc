#include "control/nmp/inverse_servo.hpp"

#include <algorithm>
#include <cmath>

#include "core/riccati.hpp"

namespace divepilot::control {

using core::DesignError;
using core::DesignStatus;

DesignStatus InverseServo::init(const model::HeavePitchModel& m, const InverseServoParams& p, double period_s) noexcept {
  if (!(period_s > 0.0)) return DesignStatus::failure(DesignError::bad_argument, "inverse_servo: period must be > 0");
  if (!(p.plane_limit_rad > 0.0)) return DesignStatus::failure(DesignError::bad_argument, "inverse_servo: plane limit must be > 0");
  for (const double pole : p.poles) {
    if (!(pole < 0.0) || !std::isfinite(pole)) {
      return DesignStatus::failure(DesignError::bad_argument, "inverse_servo: the poles must be real and < 0");
    }
  }
  OutputRedefinition r;
  if (const auto st = redefine_depth_output(m, r); !st.ok()) return st;
  ca_ = r.c * m.a;
  ca2_ = ca_ * m.a;
  ca3_ = ca2_ * m.a;
  const double b_star = (ca2_ * m.b)(0);
  if (!(std::fabs(b_star) > 1e-9)) return DesignStatus::failure(DesignError::bad_argument, "inverse_servo: CA^2 b = 0");
  // (s − s1)(s − s2)(s − s3)(s − s4) = s⁴ + p3 s³ + p2 s² + p1 s + p0.
  std::array<double, 5> c{1.0, 0.0, 0.0, 0.0, 0.0};  // c[i]: coefficient of s^(4-i)
  for (std::size_t k = 0; k < 4; ++k) {
    for (std::size_t i = k + 1; i > 0; --i) c[i] -= p.poles[k] * c[i - 1];
  }
  p3_ = c[1];
  p2_ = c[2];
  p1_ = c[3];
  p0_ = c[4];
  servo_ = p.servo_omega_rad_s > 0.0;
  omega_ = p.servo_omega_rad_s;
  if (servo_) {
    if (!(p.servo_weight > 0.0) || !(p.servo_effort > 0.0)) {
      return DesignStatus::failure(DesignError::bad_argument, "inverse_servo: LQR weights must be > 0");
    }
    // z = [ξ̃1, ξ̃2, ξ̃3, ∫ξ̃1, xc1, xc2], z' = A z + B v.
    Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
    a(0, 1) = 1.0;
    a(1, 2) = 1.0;
    a(3, 0) = 1.0;
    a(4, 5) = 1.0;
    a(5, 4) = -omega_ * omega_;
    a(5, 0) = 1.0;
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    b(2) = 1.0;
    Eigen::Matrix<double, 6, 6> q = Eigen::Matrix<double, 6, 6>::Identity();
    for (const int i : {0, 3, 4, 5}) q(i, i) = p.servo_weight;
    Eigen::Matrix<double, 6, 6> pm;
    Eigen::Matrix<double, 1, 1> r_v;
    r_v(0) = p.servo_effort;
    if (const auto st = core::solve_care<6, 1>(a, b, q, r_v, pm, f_); !st.ok()) return st;
  }
  r_ = r;
  b_star_ = b_star;
  limit_ = p.plane_limit_rad;
  dt_ = period_s;
  reset();
  return DesignStatus::success();
}

void InverseServo::reset() noexcept {
  integral_ = 0.0;
  xc1_ = xc2_ = 0.0;
  xi_.setZero();
}

double InverseServo::step(const model::HeavePitchVector& x, double zr, double zr_dot, double zr_ddot,
                          double zr_dddot) noexcept {
  if (!x.allFinite() || !std::isfinite(zr) || !std::isfinite(zr_dot) || !std::isfinite(zr_ddot) ||
      !std::isfinite(zr_dddot)) {
    return 0.0;
  }
  xi_ << (r_.c * x)(0), (ca_ * x)(0), (ca2_ * x)(0);
  const double e1 = xi_(0) - zr;
  const double e2 = xi_(1) - zr_dot;
  const double e3 = xi_(2) - zr_ddot;
  double v = 0.0;
  if (servo_) {
    Eigen::Matrix<double, 6, 1> z;
    z << e1, e2, e3, integral_, xc1_, xc2_;
    v = -(f_ * z)(0);
  } else {
    v = -p3_ * e3 - p2_ * e2 - p1_ * e1 - p0_ * integral_;
  }
  const double raw = (zr_dddot + v - (ca3_ * x)(0)) / b_star_;
  const double plane = std::clamp(raw, -limit_, limit_);
  // Anti-windup: the integral and the servo states do not move while the plane is clipped.
  if (plane == raw) {
    integral_ += e1 * dt_;
    if (servo_) {
      // Exact rotation of the undamped pair over the cycle, with ξ̃1 held (ZOH).
      const double c = std::cos(omega_ * dt_), s = std::sin(omega_ * dt_);
      const double w2 = omega_ * omega_;
      const double x1 = xc1_ - e1 / w2;  // about the equilibrium xc1 = e1 / ω0²
      const double n1 = c * x1 + s / omega_ * xc2_;
      const double n2 = -omega_ * s * x1 + c * xc2_;
      xc1_ = n1 + e1 / w2;
      xc2_ = n2;
    }
  }
  return plane;
}

}  // namespace divepilot::control
