#pragma once
// The state a depth reference asks of the vehicle, for a law that tracks it rather than
// regulating to it. Cristi1990's law regulates x = [q, theta - theta_d, z - zr] to zero with
// theta_d = 0 in DEPTH style, so while the reference moves the surface fights the pitch the dive
// needs: measured 1.86 m of lag behind the command generator's 10 -> 15 m change on REMUS 100
// (faults/gyro-loss-120s.toml with the gyro kept, random seed 1), 0.06 m for inverse_servo.
//
// A steady dive at zr' has a pitch theta = k_theta zr' and a plane delta = k_delta zr' (its trim).
// On the 3-state model (z' = -U0 theta, q' = -a1 q - a2 theta + b delta) k_theta = -1/U0 and
// k_delta = -a2/(b U0). It has no heave: on REMUS 100 the 4-state model [w, q, theta, z] (q = 0,
// w' = 0, q' = 0, z' = zr') gives k_theta = -0.676 s/m (3-state -0.647) and k_delta = 0.149 rad s/m
// (3-state 0.260: the Munk moment of the heave the dive makes offsets most of the restoring
// moment), so where it is known the 4-state model's trim is used. Quasi-static beyond that:
// q_r = k_theta zr'', q_r' = k_theta zr''', and the plane adds what the 3-state model's pitch
// dynamics need for them, (q_r' + a1 q_r)/b (an exact inversion of the 4-state model would run
// its unstable zero dynamics: Chockalingam).

#include <cmath>

#include "control/law_input.hpp"
#include "control/smc/sliding_mode_design.hpp"
#include "model/heave_pitch_model.hpp"

namespace divepilot::control {

struct DiveTrim {
  double theta_per_rate{0.0};  // k_theta, rad per (length unit/s)
  double plane_per_rate{0.0};  // k_delta
};

/// The 3-state design model's trim; zero without the z' = -U0 theta row or plane effectiveness.
[[nodiscard]] inline DiveTrim dive_trim(const SlidingModeDesign& d) noexcept {
  const double dz_dtheta = d.a(model::kDepth, model::kPitch);  // -U0
  const double b = d.b(model::kPitchRate);
  if (!(dz_dtheta != 0.0) || !(b != 0.0)) return {};
  const double k_theta = 1.0 / dz_dtheta;
  return {k_theta, -d.a(model::kPitchRate, model::kPitch) * k_theta / b};
}

/// The 4-state model's trim; false where it has none (a singular or non-finite system). At init.
[[nodiscard]] bool dive_trim(const model::HeavePitchModel& m, DiveTrim& out) noexcept;

struct ReferenceState {
  model::StateVector offset{model::StateVector::Zero()};  // [q_r, theta_r, 0]: subtract from the error
  double plane_rad{0.0};                                   // delta_ff
};

/// Zero offset and plane for a non-finite reference or a design without plane effectiveness.
[[nodiscard]] inline ReferenceState reference_state(const SlidingModeDesign& d, const DiveTrim& trim,
                                                    const DepthReferenceInput& r) noexcept {
  ReferenceState out;
  const double b = d.b(model::kPitchRate);
  if (!(b != 0.0) || !std::isfinite(r.rate_m_s) || !std::isfinite(r.accel_m_s2) || !std::isfinite(r.jerk_m_s3)) {
    return out;
  }
  const double q_r = trim.theta_per_rate * r.accel_m_s2;
  const double q_r_dot = trim.theta_per_rate * r.jerk_m_s3;
  out.offset = model::StateVector{q_r, trim.theta_per_rate * r.rate_m_s, 0.0};
  out.plane_rad = trim.plane_per_rate * r.rate_m_s + (q_r_dot - d.a(model::kPitchRate, model::kPitchRate) * q_r) / b;
  return out;
}

}  // namespace divepilot::control
