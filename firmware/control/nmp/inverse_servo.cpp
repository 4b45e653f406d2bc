#include "control/nmp/inverse_servo.hpp"

#include <algorithm>
#include <cmath>

#include "core/riccati.hpp"

namespace divepilot::control {

using core::DesignError;
using core::DesignStatus;

namespace {

// The LQR gain of the 6-state chain z = [ξ̃1, ξ̃2, ξ̃3, ∫ξ̃1, xc1, xc2], z' = A z + B v, with the
// internal model of a sinusoid at ω0 (weights q on ξ̃1, ∫ξ̃1 and the servo states, 1 on ξ̃2, ξ̃3,
// r on v).
DesignStatus design_servo_gain(double omega, const InverseServoParams& p, Eigen::Matrix<double, 1, 6>& f) noexcept {
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
  a(0, 1) = 1.0;
  a(1, 2) = 1.0;
  a(3, 0) = 1.0;
  a(4, 5) = 1.0;
  a(5, 4) = -omega * omega;
  a(5, 0) = 1.0;
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  b(2) = 1.0;
  Eigen::Matrix<double, 6, 6> q = Eigen::Matrix<double, 6, 6>::Identity();
  for (const int i : {0, 3, 4, 5}) q(i, i) = p.servo_weight;
  Eigen::Matrix<double, 6, 6> pm;
  Eigen::Matrix<double, 1, 1> r_v;
  r_v(0) = p.servo_effort;
  return core::solve_care<6, 1>(a, b, q, r_v, pm, f);
}

}  // namespace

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
  if (!(p.servo_weight > 0.0) || !(p.servo_effort > 0.0)) {
    return DesignStatus::failure(DesignError::bad_argument, "inverse_servo: LQR weights must be > 0");
  }
  d.auto_ = p.servo_auto;
  if (d.auto_) {
    if (const auto st = d.wave_.init(p.wave, period_s); !st.ok()) return st;
    const double lo = std::log(p.wave.min_rad_s), hi = std::log(p.wave.max_rad_s);
    for (int i = 0; i < kBank; ++i) {
      const auto k = static_cast<std::size_t>(i);
      d.bank_omega_[k] = std::exp(lo + (hi - lo) * i / (kBank - 1));
      if (const auto st = design_servo_gain(d.bank_omega_[k], p, d.bank_f_[k]); !st.ok()) return st;
    }
  } else if (p.servo_omega_rad_s > 0.0) {
    d.servo_ = true;
    d.omega_ = p.servo_omega_rad_s;
    if (const auto st = design_servo_gain(d.omega_, p, d.f_); !st.ok()) return st;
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
  e1_ = 0.0;
  // servo_auto keeps what it has measured of the sea (and the servocompensator it chose): a mode
  // change does not change the waves.
}

void InverseServo::observe_plane(double plane_rad) noexcept {
  if (auto_) wave_.update(plane_rad);
}

double InverseServo::wanted_omega() const noexcept {
  if (!wave_.valid()) return 0.0;
  const double w = std::clamp(wave_.omega(), bank_omega_.front(), bank_omega_.back());
  // Follow the estimate once it has moved by more than 0.5 %: each change re-balances the integral.
  if (servo_ && std::fabs(std::log(w / omega_)) < 0.005) return omega_;
  return w;
}

void InverseServo::switch_to(double omega, double e1, double e2, double e3) noexcept {
  const double before = v_of(e1, e2, e3);
  if (!(omega > 0.0)) {
    servo_ = false;
    xc1_ = xc2_ = 0.0;
  } else {
    if (!servo_) xc1_ = xc2_ = 0.0;
    servo_ = true;
    // The internal model at the measured frequency itself (what rejects the sinusoid); F between
    // the bank's two neighbours, linear in log ω (F only has to stabilise the chain).
    omega_ = omega;
    const double pos = std::log(omega / bank_omega_[0]) / std::log(bank_omega_[1] / bank_omega_[0]);
    const int i = std::clamp(static_cast<int>(pos), 0, kBank - 2);
    const double f = std::clamp(pos - i, 0.0, 1.0);
    f_ = (1.0 - f) * bank_f_[static_cast<std::size_t>(i)] + f * bank_f_[static_cast<std::size_t>(i + 1)];
  }
  // v depends on the integral with the weight −p0 (−F's 4th entry with the servocompensator).
  const double gain = servo_ ? f_(3) : p0_;
  if (std::fabs(gain) > 1e-12) integral_ += (v_of(e1, e2, e3) - before) / gain;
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
  const Eigen::Vector3d xi = nf_.xi(x);
  const double e1 = xi(0) - zr;
  const double e2 = xi(1) - zr_dot;
  const double e3 = xi(2) - zr_ddot;
  e1_ = e1;
  if (auto_) {
    const double want = wanted_omega();
    if (want != (servo_ ? omega_ : 0.0)) switch_to(want, e1, e2, e3);
  }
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
