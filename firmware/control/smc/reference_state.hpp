#pragma once
// The state a depth reference asks of the 3-state model, for a law that tracks it rather than
// regulating to it. Cristi1990's law regulates x = [q, theta - theta_d, z - zr] to zero with
// theta_d = 0 in DEPTH style, so while the reference moves the surface fights the pitch the dive
// needs: measured 1.86 m of lag behind the command generator's 10 -> 15 m change on REMUS 100
// (faults/gyro-loss-120s.toml with the gyro kept, random seed 1), 0.06 m for inverse_servo.
//
// With z' = -U0 theta and theta' = q (model/dive_plane_model.hpp), the reference's derivatives
// fix the rest of the state: theta_r = -zr'/U0, q_r = -zr''/U0, q_r' = -zr'''/U0. The sliding
// condition on sigma = s^T (x - x_r) then needs, beside the law's own terms on x - x_r, the plane
//   delta_ff = (s^T b)^-1 s^T (x_r' - A x_r) = (q_r' + a1 q_r + a2 theta_r) / b
// (the plane that makes the model follow x_r exactly: x_r' - A x_r has only its q row).

#include <cmath>

#include "control/law_input.hpp"
#include "control/smc/sliding_mode_design.hpp"

namespace divepilot::control {

struct ReferenceState {
  model::StateVector offset{model::StateVector::Zero()};  // [q_r, theta_r, 0]: subtract from the error
  double plane_rad{0.0};                                   // delta_ff
};

/// Zero offset and plane for a non-finite reference or a model without the z' = -U0 theta row.
[[nodiscard]] inline ReferenceState reference_state(const SlidingModeDesign& d, const DepthReferenceInput& r) noexcept {
  ReferenceState out;
  const double dz_dtheta = d.a(model::kDepth, model::kPitch);  // -U0
  if (!(dz_dtheta != 0.0) || !std::isfinite(r.rate_m_s) || !std::isfinite(r.accel_m_s2) || !std::isfinite(r.jerk_m_s3)) {
    return out;
  }
  const double theta_r = r.rate_m_s / dz_dtheta;
  const double q_r = r.accel_m_s2 / dz_dtheta;
  const double q_r_dot = r.jerk_m_s3 / dz_dtheta;
  const model::StateVector x_r{q_r, theta_r, 0.0};
  const model::StateVector x_r_dot{q_r_dot, q_r, r.rate_m_s};
  // The depth itself does not enter A (its column is zero), so zr is left out of x_r here.
  const double s_t_b = d.s.dot(d.b);
  if (!(s_t_b != 0.0)) return out;
  out.offset = x_r;
  out.plane_rad = d.s.dot(x_r_dot - d.a * x_r) / s_t_b;
  return out;
}

}  // namespace divepilot::control
