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
  if (const auto st = d.nf_.init(m); !st.ok()) return st;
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
  e1_ = 0.0;
}

double InverseServo::v_of(double e1, double e2, double e3) const noexcept {
  if (!servo_) return -p3_ * e3 - p2_ * e2 - p1_ * e1 - p0_ * integral_;
  Eigen::Matrix<double, 6, 1> z;
  z << e1, e2, e3, integral_, xc1_, xc2_;
  return -(f_ * z)(0);
}

void InverseServo::reset_to(const model::HeavePitchVector& x, double zr, double zr_dot, double zr_ddot,
                            double zr_dddot, double plane_offset, double plane_now) noexcept {
  reset();
  const Eigen::Vector3d xi = nf_.xi(x);
  const double e1 = xi(0) - zr, e2 = xi(1) - zr_dot, e3 = xi(2) - zr_ddot;
  const double at_zero = nf_.plane_for(zr_dddot + v_of(e1, e2, e3), x) - plane_offset;
  // The plane depends on the integral through v alone, with the weight p0 (F's 4th entry with the
  // servocompensator): dδ/dI = −gain / (C A² b).
  const double gain = servo_ ? f_(3) : p0_;
  const double slope = -gain / nf_.b_star();
  const double target = std::clamp(plane_now, -limit_, limit_);
  if (std::isfinite(at_zero) && std::isfinite(target) && std::fabs(slope) > 1e-12) {
    integral_ = (target - at_zero) / slope;
  }
}

double InverseServo::step(const model::HeavePitchVector& x, double zr, double zr_dot, double zr_ddot,
                          double zr_dddot, double plane_offset) noexcept {
  if (!x.allFinite() || !std::isfinite(zr) || !std::isfinite(zr_dot) || !std::isfinite(zr_ddot) ||
      !std::isfinite(zr_dddot) || !std::isfinite(plane_offset)) {
    return 0.0;
  }
  xi_ = nf_.xi(x);
  const double e1 = xi_(0) - zr;
  const double e2 = xi_(1) - zr_dot;
  const double e3 = xi_(2) - zr_ddot;
  e1_ = e1;
  const double raw = nf_.plane_for(zr_dddot + v_of(e1, e2, e3), x) - plane_offset;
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
