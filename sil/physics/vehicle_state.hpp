#pragma once
// The longitudinal state every vehicle model shares, so the integrator, sensors, environment and
// CSV writer never depend on which model flies.

#include <Eigen/Core>

namespace divepilot::sil {

// [u, w, q, x, z, theta]: surge, heave (m/s), pitch rate (rad/s), earth-frame forward position and
// depth (m, z positive down), pitch (rad, positive nose-up). Body axes x forward, z down (SNAME).
using StateVector = Eigen::Matrix<double, 6, 1>;

namespace state_index {
inline constexpr int u = 0;
inline constexpr int w = 1;
inline constexpr int q = 2;
inline constexpr int x = 3;
inline constexpr int z = 4;
inline constexpr int theta = 5;
}  // namespace state_index

// What the actuators apply during one integration sub-step.
struct ActuatorOutputs {
  double plane_rad = 0.0;          // stern-plane angle; positive gives a nose-down moment (Prestero)
  double shaft_speed_rad_s = 0.0;  // propeller shaft speed
};

// What the environment adds during one integration sub-step. The water velocity is earth-frame
// (x along the vehicle's track, z down) and includes current and wave orbital velocity averaged
// over the hull; the loads are the wave excitation (Froude-Krylov + added mass of the orbital
// acceleration) in body axes.
struct EnvironmentLoads {
  double water_x_m_s = 0.0;
  double water_z_m_s = 0.0;
  double heave_force_N = 0.0;
  double pitch_moment_Nm = 0.0;
};

}  // namespace divepilot::sil
