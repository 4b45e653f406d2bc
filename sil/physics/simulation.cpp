#include "physics/simulation.hpp"

#include <algorithm>
#include <cmath>

#include "physics/free_surface.hpp"
#include "physics/rk4.hpp"

namespace divepilot::sil {

WaveHull wave_hull_of(const VehicleDescription& d) {
  WaveHull h;
  if (d.kind != "remus100") return h;
  const Remus100Parameters& p = d.remus100;
  h.length_m = p.length_m;
  h.sectional_mass_kg_m = (p.buoyancy_N / 9.81 - p.Zwdot) / p.length_m;
  return h;
}

Simulation::Simulation(const Scenario& s)
    : vehicle_(make_vehicle(s.vehicle)),
      servo_(s.servo, s.initial_plane_rad),
      thruster_(s.thruster, s.initial_rpm),
      actuator_faults_(s.faults),
      waves_(s.waves, wave_hull_of(s.vehicle)),
      wave_phasors_(waves_.make_phasors()),
      hull_diameter_m_(s.vehicle.kind == "remus100" ? s.vehicle.remus100.diameter_m : 0.0),
      current_(s.current),
      seabed_(s.seabed),
      sensors_(s.sensors),
      state_(s.initial_state),
      dt_(1.0 / s.control_rate_hz),
      substeps_(s.substeps) {
  sensors_.update(0.0, 0.0, sensor_truth(), seabed_);
}

SensorTruth Simulation::sensor_truth() const noexcept {
  SensorTruth t;
  t.vehicle = vehicle_->output(state_);
  const double th = state_[state_index::theta];
  t.water_speed_m_s = state_[state_index::u] - (current_.x_m_s() * std::cos(th) - current_.z_m_s() * std::sin(th));
  t.plane_rad = servo_.angle_rad();
  t.rpm = thruster_.rpm();
  return t;
}

void Simulation::step(const Commands& cmd) noexcept {
  using namespace state_index;
  const double t0 = t_;
  actuator_faults_.apply(t0, servo_, thruster_);
  current_.step(dt_);
  // Waves once per control step with a first-order hold: the encounter periods (> 1.3 s) are
  // long against 20 ms, so the hold error is ≲ (ω_e·dt)²/2 = 0.3 % at ω_e = 4 rad/s.
  if (waves_.active()) {
    const VehicleOutputs o = vehicle_->output(state_);
    const double xr = state_[u] * std::cos(state_[theta]) + state_[w] * std::sin(state_[theta]);
    // Linear wave kinematics hold below the surface only (e^{−kz} grows above it); a hull breaking
    // the surface feels the loads in proportion to what is still submerged (free_surface.hpp).
    wave_ = waves_.loads(wave_phasors_, t0, state_[x], std::max(state_[z], 0.0), state_[theta], xr, o.depth_rate_m_s);
    const double f = submerged_fraction(state_[z], hull_diameter_m_);
    if (f < 1.0) {
      for (EnvironmentLoads* l : {&wave_.value, &wave_.rate}) {
        l->heave_force_N *= f;
        l->pitch_moment_Nm *= f;
        l->water_x_m_s *= f;
        l->water_z_m_s *= f;
      }
    }
  }
  const double h = dt_ / substeps_;
  for (int k = 0; k < substeps_; ++k) {
    const double ts = t0 + k * h;
    const double plane_start = servo_.angle_rad();
    const double rpm_start = thruster_.rpm();
    servo_.step(cmd.plane_rad, h);
    thruster_.step(cmd.rpm, h);
    // Mid-sub-step actuator values (trapezoid): second order, like RK4's treatment of the state.
    ActuatorOutputs act;
    act.plane_rad = 0.5 * (plane_start + servo_.angle_rad());
    act.shaft_speed_rad_s = 0.5 * (rpm_start + thruster_.rpm()) * (2.0 * 3.141592653589793 / 60.0);
    const double cx = current_.x_m_s(), cz = current_.z_m_s();
    rk4_step(state_, ts, h, [&](double tau, const StateVector& s) {
      const double dt = tau - t0;
      EnvironmentLoads env;
      env.water_x_m_s = cx + wave_.value.water_x_m_s + wave_.rate.water_x_m_s * dt;
      env.water_z_m_s = cz + wave_.value.water_z_m_s + wave_.rate.water_z_m_s * dt;
      env.heave_force_N = wave_.value.heave_force_N + wave_.rate.heave_force_N * dt;
      env.pitch_moment_Nm = wave_.value.pitch_moment_Nm + wave_.rate.pitch_moment_Nm * dt;
      return vehicle_->derivative(s, act, env);
    });
  }
  ++steps_;
  t_ = static_cast<double>(steps_) * dt_;
  sensors_.update(t_, dt_, sensor_truth(), seabed_);
}

}  // namespace divepilot::sil
