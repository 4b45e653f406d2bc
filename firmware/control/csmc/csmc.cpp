#include "control/csmc/csmc.hpp"

#include <algorithm>
#include <cmath>

#include "control/sosm/cascade.hpp"

namespace divepilot::control {
namespace {

double sgn(double x) noexcept { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace

Csmc::Csmc(const CsmcParams& p, const model::DivePlaneModel& m, const SosmLimits& limits) noexcept
    : p_(p), m_(m), lim_(limits) {}

void Csmc::reset(const LawInput& /*in*/, double /*plane_now_rad*/) noexcept {
  // A switching law has no smooth state to carry over: the plane jumps to ±limit anyway.
  i_z_ = i_theta_ = i_q_ = 0.0;
  sigma_q_ = 0.0;
}

double Csmc::step(const LawInput& in) noexcept {
  const double q = in.error(model::kPitchRate);
  const double theta = in.error(model::kPitch) + in.pitch_target_rad;
  const double dt = in.dt_s;
  if (!std::isfinite(q) || !std::isfinite(theta) || !(dt > 0.0)) return 0.0;
  const double w = std::isfinite(in.heave_velocity_m_s) ? in.heave_velocity_m_s : 0.0;
  const double u = std::isfinite(in.speed_m_s) && in.speed_m_s > 0.1 ? in.speed_m_s : m_.u0;

  const bool depth = in.depth_style && std::isfinite(in.error(model::kDepth));
  bool pitch_clipped = false;
  double e_z = 0.0;
  theta_c_ = in.pitch_target_rad;
  if (depth) {
    e_z = in.error(model::kDepth);
    const double sigma_z = e_z + p_.c_depth * i_z_;
    const double z_rate = (std::isfinite(in.reference.rate_m_s) ? in.reference.rate_m_s : 0.0) -
                          p_.c_depth * e_z - p_.k_depth_m_s * sgn(sigma_z);
    theta_c_ = cascade::pitch_for_depth_rate(z_rate, w, theta, u, lim_.max_pitch_rad, pitch_clipped);
  }
  const double e_theta = theta - theta_c_;
  const double sigma_theta = e_theta + p_.c_pitch * i_theta_;
  const double q_c = -p_.c_pitch * e_theta - p_.k_pitch_rad_s * sgn(sigma_theta);
  const double e_q = q - q_c;
  sigma_q_ = e_q + p_.c_rate * i_q_;
  const double equivalent = (-p_.c_rate * e_q + m_.a1 * q + m_.a2 * theta) / m_.b;
  const double raw = equivalent - p_.k_rate_rad_s2 * sgn(sigma_q_) / m_.b;
  if (!std::isfinite(raw)) return 0.0;
  const double plane = std::clamp(raw, -lim_.plane_rad, lim_.plane_rad);
  // Anti-windup on the equivalent control: the switching term saturates the plane by design
  // (bang-bang), so holding the integrals on the clipped command would keep them at 0 for good.
  const bool hold = std::fabs(equivalent) > lim_.plane_rad;
  if (depth) {
    cascade::integrate(i_z_, e_z, dt, hold || pitch_clipped);
  } else {
    i_z_ = 0.0;
  }
  cascade::integrate(i_theta_, e_theta, dt, hold);
  cascade::integrate(i_q_, e_q, dt, hold);
  return plane;
}

}  // namespace divepilot::control
