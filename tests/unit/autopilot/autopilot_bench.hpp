#pragma once
// The whole core flown against Cristi1990's linear dive-plane model (tests/unit/control/closed_loop.hpp
// integrates it), fed through the same Inputs the app fills from CAN. The servo and thruster are
// ideal: they report what the core's actuator models predicted.

#include <cstdint>

#include "../control/closed_loop.hpp"
#include "autopilot/autopilot.hpp"
#include "model/heave_pitch_model.hpp"

namespace divepilot::test {

inline constexpr double kFoot = 0.3048;
inline constexpr double kPeriod = 0.02;

// Cristi1990 sec. VI nominal model in SI: the pitch dynamics are unit-free, U0 = 6 ft/s.
inline autopilot::AutopilotConfig cristi1990_config() {
  autopilot::AutopilotConfig c;
  c.cycle_period_s = kPeriod;
  c.model = model::DivePlaneModel{0.7, 0.03, -0.035, 6.0 * kFoot};
  c.params<control::SmcLaw>().poles = {0.0, -0.25, -0.27};
  c.params<control::SmcLaw>().gains = control::SlidingModeGains{4.0, 0.4, 0.4};
  c.stern_plane = control::SternPlaneServoParams{0.4, 0.0, 0.0, 1.0, 0.0};  // ideal servo
  c.start.mode = autopilot::Mode::depth;
  c.start.cruise_rpm = 500.0;
  c.envelope.max_depth_m = 100.0;
  // The linear plant is noiseless: a depth or pitch held exactly is not a stuck sensor here.
  c.health.depth_stuck_s = 0.0;
  c.health.attitude_stuck_s = 0.0;
  return c;
}

// x' = A x + b delta, RK4 over one cycle (4 sub-steps) with the plane held.
struct LinearPlant {
  model::DivePlaneModel m;
  model::StateVector x{model::StateVector::Zero()};
  void step(double delta, double dt) {
    for (int i = 0; i < 4; ++i) x = rk4(m, x, delta, dt / 4.0);
  }
};

// The 4-state plant x4' = A x4 + b delta on [w, q, theta, z] (model/heave_pitch_model.hpp), RK4
// the same way; `x` is its [q, theta, z], what sense() reads.
struct HeavePitchPlant {
  model::HeavePitchModel m;
  model::HeavePitchVector x4{model::HeavePitchVector::Zero()};
  model::StateVector x{model::StateVector::Zero()};
  void step(double delta, double dt) {
    const double h = dt / 4.0;
    for (int i = 0; i < 4; ++i) {
      auto f = [&](const model::HeavePitchVector& s) -> model::HeavePitchVector { return m.a * s + m.b * delta; };
      const model::HeavePitchVector k1 = f(x4), k2 = f(x4 + 0.5 * h * k1), k3 = f(x4 + 0.5 * h * k2), k4 = f(x4 + h * k3);
      x4 += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    x = model::StateVector{x4(model::kHpPitchRate), x4(model::kHpPitch), x4(model::kHpDepth)};
  }
  void set(const model::StateVector& s) {
    x = s;
    x4 << 0.0, s(0), s(1), s(2);
  }
};

inline void set_state(LinearPlant& p, const model::StateVector& s) { p.x = s; }
inline void set_state(HeavePitchPlant& p, const model::StateVector& s) { p.set(s); }

template <class Plant>
inline autopilot::Inputs sense(const Plant& p, const autopilot::AutopilotConfig& c, double t, std::uint32_t k,
                               bool gyro = true, const autopilot::Outputs* last = nullptr) {
  autopilot::Inputs in;
  in.time_s = t;
  in.cycle = k;
  in.pressure = {c.water.surface_pressure_pa + c.water.density_kg_m3 * c.water.gravity_m_s2 * p.x(2), 10.0, t};
  if (gyro) in.attitude = {p.x(1), p.x(0), t};
  in.servo = {last != nullptr ? last->plane_expected_rad : 0.0, t};
  in.thruster = {last != nullptr ? last->thruster_expected_rpm : 0.0, t};
  return in;
}

}  // namespace divepilot::test
