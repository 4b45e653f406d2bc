#include "control/sosm/sosm_rhnn.hpp"

#include <algorithm>
#include <cmath>

#include "control/sosm/cascade.hpp"

namespace divepilot::control {
namespace {

bool finite(double x) noexcept { return std::isfinite(x); }

}  // namespace

SosmRhnn::SosmRhnn(const SosmRhnnParams& p, const model::DivePlaneModel& m, const SosmLimits& limits) noexcept
    : p_(p), m_(m), lim_(limits), depth_(p.depth), pitch_(p.pitch), rate_(p.rate), observer_(p.observer) {}

void SosmRhnn::reset(const LawInput& in, double plane_now_rad) noexcept {
  depth_.reset();
  pitch_.reset();
  rate_.reset();
  i_z_ = i_theta_ = i_q_ = 0.0;
  observer_.reset(in.error(model::kPitchRate));
  observer_primed_ = finite(in.error(model::kPitchRate));
  d_hat_ = 0.0;
  bumpless_ = finite(plane_now_rad);
  bumpless_plane_ = plane_now_rad;
  plane_out_ = finite(plane_now_rad) ? plane_now_rad : 0.0;
}

double SosmRhnn::step(const LawInput& in) noexcept {
  const double q = in.error(model::kPitchRate);
  const double theta = in.error(model::kPitch) + in.pitch_target_rad;
  const double dt = in.dt_s;
  if (!finite(q) || !finite(theta) || !(dt > 0.0)) {
    plane_out_ = 0.0;  // the neutral plane is what is flown now: the filter goes on from it
    return 0.0;
  }
  const double w = finite(in.heave_velocity_m_s) ? in.heave_velocity_m_s : 0.0;
  const double u = finite(in.speed_m_s) && in.speed_m_s > 0.1 ? in.speed_m_s : m_.u0;

  // The composite disturbance of the pitch-rate channel, from the plane flown over the last cycle.
  if (p_.observer_on) {
    if (!observer_primed_) {
      observer_.reset(q);
      observer_primed_ = true;
    }
    const double model_rate = -m_.a1 * q - m_.a2 * theta + m_.b * in.previous_plane_rad;
    d_hat_ = observer_.update(q, model_rate, theta, dt);
  }

  // Outer loop, depth: the depth rate asked for, and the pitch that flies it.
  bool pitch_clipped = false;
  double sigma_z = 0.0;
  double e_z = 0.0;
  const bool depth = in.depth_style && finite(in.error(model::kDepth));
  theta_c_ = in.pitch_target_rad;
  if (depth) {
    e_z = in.error(model::kDepth);
    sigma_z = e_z + p_.c_depth * i_z_;
    const double z_rate = (finite(in.reference.rate_m_s) ? in.reference.rate_m_s : 0.0) - p_.c_depth * e_z +
                          depth_.rate(sigma_z);
    theta_c_ = cascade::pitch_for_depth_rate(z_rate, w, theta, u, lim_.max_pitch_rad, pitch_clipped);
  }

  // Outer loop, pitch: the pitch rate asked for.
  const double e_theta = theta - theta_c_;
  const double sigma_theta = e_theta + p_.c_pitch * i_theta_;
  q_c_ = -p_.c_pitch * e_theta + pitch_.rate(sigma_theta);
  bool rate_clipped = false;
  if (p_.max_pitch_rate_rad_s > 0.0 && std::fabs(q_c_) > p_.max_pitch_rate_rad_s) {
    q_c_ = std::copysign(p_.max_pitch_rate_rad_s, q_c_);
    rate_clipped = true;
  }

  // Inner loop: the plane that gives the pitch acceleration asked for, on the design model.
  const double e_q = q - q_c_;
  const double sigma_q = e_q + p_.c_rate * i_q_;
  if (bumpless_ && finite(m_.b) && m_.b != 0.0) {
    // The SOSM integrator that makes this cycle's plane the one flown now.
    const double wanted = m_.b * bumpless_plane_ - m_.a1 * q - m_.a2 * theta + d_hat_ + p_.c_rate * e_q;
    rate_.reset(wanted - (rate_.rate(sigma_q) - rate_.y()));
  }
  bumpless_ = false;
  const double q_dot = -p_.c_rate * e_q + rate_.rate(sigma_q);
  const double raw = (q_dot + m_.a1 * q + m_.a2 * theta - d_hat_) / m_.b;
  if (!finite(raw)) {
    plane_out_ = 0.0;
    return 0.0;
  }
  const double plane = std::clamp(raw, -lim_.plane_rad, lim_.plane_rad);
  const bool plane_clipped = plane != raw;

  // Integrators, after the outputs (this cycle's command used last cycle's integrals).
  const bool hold = plane_clipped;
  if (depth) {
    cascade::integrate(i_z_, e_z, dt, hold || pitch_clipped || rate_clipped);
    depth_.advance(sigma_z, dt, hold || pitch_clipped || rate_clipped);
  } else {
    i_z_ = 0.0;
    depth_.reset();
  }
  cascade::integrate(i_theta_, e_theta, dt, hold || rate_clipped);
  pitch_.advance(sigma_theta, dt, hold || rate_clipped);
  cascade::integrate(i_q_, e_q, dt, hold);
  rate_.advance(sigma_q, dt, hold);
  // The filter, exact for a command held over the cycle (as core::LowPass, at this cycle's dt).
  plane_out_ = p_.plane_filter_s > 0.0 ? plane_out_ - (plane - plane_out_) * std::expm1(-dt / p_.plane_filter_s)
                                       : plane;
  return plane_out_;
}

}  // namespace divepilot::control
