#pragma once
// What every control law is given each cycle, and when it is told to start afresh. One input
// for all laws, so a law needing more than the state error (a reference derivative, the heave
// velocity, a disturbance estimate) is added without touching the cycle that calls it.

#include <limits>

#include "model/dive_plane_model.hpp"
#include "model/heave_pitch_model.hpp"

namespace divepilot::control {

struct DepthReferenceInput {
  double z_m{0.0};          // the shaped reference zr (the set point itself without guidance)
  double rate_m_s{0.0};     // zr', zr'', zr''' (0 without guidance)
  double accel_m_s2{0.0};
  double jerk_m_s3{0.0};
};

struct LawInput {
  // The state the law flies on (measured or observed, per smc.state_source) minus the target:
  // [q, theta - theta_d, z - zd]; the depth error is 0 in PITCH style (PITCH, ABORT).
  model::StateVector error{model::StateVector::Zero()};
  // This cycle's measurements [q, theta, z]: NaN for a channel not measured (gyro lost, ...).
  model::StateVector measured{model::StateVector::Zero()};
  model::StateVector estimated{model::StateVector::Zero()};  // the observer's [q, theta, z]
  double heave_velocity_m_s{std::numeric_limits<double>::quiet_NaN()};  // w, NaN where not known
  double depth_rate_m_s{0.0};       // measured dz/dt (positive down)
  DepthReferenceInput reference{};
  double pitch_target_rad{0.0};     // theta_d
  bool depth_style{true};
  double previous_plane_rad{0.0};   // the plane flown over the last cycle (actuator model)
  double dt_s{0.02};
  // The 4-state estimate [w, q, theta, z] (the full-order observer's w with the state above), and
  // that observer's plane offset d (x' = A x + b (delta + d)); NaN and 0 with the 3-state observer.
  model::HeavePitchVector heave_pitch_state{model::HeavePitchVector::Constant(std::numeric_limits<double>::quiet_NaN())};
  double plane_offset_rad{0.0};
  // Speed through the water (autopilot/speed_estimate.hpp: the speed log's, else the rpm
  // estimate); NaN without either.
  double speed_m_s{std::numeric_limits<double>::quiet_NaN()};
};

}  // namespace divepilot::control
