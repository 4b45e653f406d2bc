#include "control/nmp/pitch_hold.hpp"

#include <algorithm>
#include <cmath>

namespace divepilot::control {

using core::DesignError;
using core::DesignStatus;
using model::kHpHeave;
using model::kHpPitch;
using model::kHpPitchRate;

DesignStatus PitchHold::init(const model::HeavePitchModel& m, const PitchHoldParams& p, double period_s) noexcept {
  if (!(period_s > 0.0) || !(p.plane_limit_rad > 0.0)) {
    return DesignStatus::failure(DesignError::bad_argument, "pitch hold: period and plane limit must be > 0");
  }
  for (const double pole : p.poles) {
    if (!(pole < 0.0) || !std::isfinite(pole)) {
      return DesignStatus::failure(DesignError::bad_argument, "pitch hold: the poles must be real and < 0");
    }
  }
  const double bq = m.b(kHpPitchRate);
  if (!m.finite() || !(std::fabs(bq) > 1e-9)) {
    return DesignStatus::failure(DesignError::bad_argument, "pitch hold: the plane must move the pitch rate");
  }
  // With δ as above the heave row becomes w' = (a_ww − b_w a_qw / b_q) w + (terms in q, θ, v).
  const double zero = m.a(kHpHeave, kHpHeave) - m.b(kHpHeave) * m.a(kHpPitchRate, kHpHeave) / bq;
  if (!(zero < 0.0)) {
    return DesignStatus::failure(DesignError::bad_argument, "pitch hold: the heave's zero dynamics are not stable");
  }
  PitchHold d;
  d.aq_ = m.a.row(kHpPitchRate);
  d.bq_ = bq;
  const double a = p.poles[0], b = p.poles[1], c = p.poles[2];
  d.p2_ = -(a + b + c);
  d.p1_ = a * b + b * c + a * c;
  d.p0_ = -a * b * c;
  d.limit_ = p.plane_limit_rad;
  d.dt_ = period_s;
  d.zero_ = zero;
  *this = d;
  return DesignStatus::success();
}

void PitchHold::reset_to(const model::HeavePitchVector& x, double theta_d, double plane_offset,
                         double plane_now) noexcept {
  reset();
  const double target = std::clamp(plane_now, -limit_, limit_);
  if (!x.allFinite() || !std::isfinite(theta_d) || !std::isfinite(plane_offset) || !std::isfinite(target)) return;
  // δ = (v − A_q x)/b_q − d with v linear in the integral (weight −p0).
  const double v = (target + plane_offset) * bq_ + (aq_ * x)(0);
  integral_ = -(v + p2_ * x(kHpPitchRate) + p1_ * (x(kHpPitch) - theta_d)) / p0_;
}

double PitchHold::step(const model::HeavePitchVector& x, double theta_d, double plane_offset) noexcept {
  if (!x.allFinite() || !std::isfinite(theta_d) || !std::isfinite(plane_offset)) return 0.0;
  const double e = x(kHpPitch) - theta_d;
  const double v = -p2_ * x(kHpPitchRate) - p1_ * e - p0_ * integral_;
  const double raw = (v - (aq_ * x)(0)) / bq_ - plane_offset;
  const double plane = std::clamp(raw, -limit_, limit_);
  if (plane == raw) integral_ += e * dt_;
  return plane;
}

}  // namespace divepilot::control
