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
  if (!(p.servo_omega_rad_s >= 0.0) || !std::isfinite(p.servo_omega_rad_s)) {
    return DesignStatus::failure(DesignError::bad_argument, "inverse_servo: the servocompensator's frequency must be >= 0");
  }
  // Designed into locals: a failed init leaves the law as it was.
  InverseServo d;
  if (const auto st = redefine_depth_output(m, d.r_); !st.ok()) return st;
  d.ca_ = d.r_.c * m.a;
  d.ca2_ = d.ca_ * m.a;
  d.ca3_ = d.ca2_ * m.a;
  d.b_star_ = (d.ca2_ * m.b)(0);
  if (!(std::fabs(d.b_star_) > 1e-9)) return DesignStatus::failure(DesignError::bad_argument, "inverse_servo: CA^2 b = 0");
  // (s − s1)(s − s2)(s − s3)(s − s4) = s⁴ + p3 s³ + p2 s² + p1 s + p0.
  std::array<double, 5> c{1.0, 0.0, 0.0, 0.0, 0.0};  // c[i]: coefficient of s^(4-i)
  for (std::size_t k = 0; k < 4; ++k) {
    for (std::size_t i = k + 1; i > 0; --i) c[i] -= p.poles[k] * c[i - 1];
  }
  d.p3_ = c[1];
  d.p2_ = c[2];
  d.p1_ = c[3];
  d.p0_ = c[4];
  d.servo_ = p.servo_omega_rad_s > 0.0;
  d.omega_ = p.servo_omega_rad_s;
  if (d.servo_) {
    if (!(p.servo_weight > 0.0) || !(p.servo_effort > 0.0)) {
      return DesignStatus::failure(DesignError::bad_argument, "inverse_servo: LQR weights must be > 0");
    }
    // z = [ξ̃1, ξ̃2, ξ̃3, ∫ξ̃1, xc1, xc2], z' = A z + B v.
    Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
    a(0, 1) = 1.0;
    a(1, 2) = 1.0;
    a(3, 0) = 1.0;
    a(4, 5) = 1.0;
    a(5, 4) = -d.omega_ * d.omega_;
    a(5, 0) = 1.0;
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    b(2) = 1.0;
    Eigen::Matrix<double, 6, 6> q = Eigen::Matrix<double, 6, 6>::Identity();
    for (const int i : {0, 3, 4, 5}) q(i, i) = p.servo_weight;
    Eigen::Matrix<double, 6, 6> pm;
    Eigen::Matrix<double, 1, 1> r_v;
    r_v(0) = p.servo_effort;
    if (const auto st = core::solve_care<6, 1>(a, b, q, r_v, pm, d.f_); !st.ok()) return st;
  }
  d.limit_ = p.plane_limit_rad;
  d.dt_ = period_s;
  *this = d;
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
      // The undamped pair over the cycle, exact with ξ̃1 held (ZOH): the rotation by ω0 T and its
      // input terms ∫ e^(Aτ) dτ b = [(1 − cos ω0T)/ω0², sin(ω0T)/ω0].
      const double c = std::cos(omega_ * dt_), s = std::sin(omega_ * dt_);
      const double n1 = c * xc1_ + s / omega_ * xc2_ + (1.0 - c) / (omega_ * omega_) * e1;
      const double n2 = -omega_ * s * xc1_ + c * xc2_ + s / omega_ * e1;
      xc1_ = n1;
      xc2_ = n2;
    }
  }
  return plane;
}

}  // namespace divepilot::control
