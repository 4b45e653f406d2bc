#pragma once
// Closed-loop harness for the unit tests: the linear dive-plane model integrated by fixed-step RK4
// (4 sub-steps per cycle, plane angle held over the cycle as a ZOH servo would), and the step
// response figures the tests assert (settling time, overshoot, final error).

#include <algorithm>
#include <cmath>

#include "model/dive_plane_model.hpp"

namespace divepilot::test {

struct StepResponse {
  double settling_time_s{-1.0};  // last entry into the band (-1: never settled)
  double overshoot_pct{0.0};     // beyond the command, % of the step
  double final_error{0.0};       // z - z_cmd at the end
  double max_abs_state{0.0};
  bool diverged{false};
};

inline model::StateVector rk4(const model::DivePlaneModel& m, const model::StateVector& x,
                              double delta, double h) {
  const model::StateVector k1 = m.derivative(x, delta);
  const model::StateVector k2 = m.derivative(x + 0.5 * h * k1, delta);
  const model::StateVector k3 = m.derivative(x + 0.5 * h * k2, delta);
  const model::StateVector k4 = m.derivative(x + h * k3, delta);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

/// Flies `plant` from rest at z = 0 to the depth command. law(x_true, k) returns the plane angle
/// for cycle k (it sees the true state; observers inside the law use only what they need).
/// `band` is the settling band in length units around the command.
template <class Law>
StepResponse fly_depth_step(const model::DivePlaneModel& plant, double z_cmd, double duration_s,
                            double period_s, double band, Law&& law) {
  StepResponse r;
  model::StateVector x = model::StateVector::Zero();
  const int cycles = static_cast<int>(std::lround(duration_s / period_s));
  double max_z = 0.0;
  double last_outside = 0.0;
  for (int k = 0; k < cycles; ++k) {
    const double t = k * period_s;
    if (std::abs(x(2) - z_cmd) > band) last_outside = t + period_s;
    max_z = std::max(max_z, x(2));
    const double delta = law(x, k);
    for (int i = 0; i < 4; ++i) x = rk4(plant, x, delta, period_s / 4.0);
    r.max_abs_state = std::max(r.max_abs_state, x.cwiseAbs().maxCoeff());
    if (!x.allFinite() || r.max_abs_state > 1e4) {
      r.diverged = true;
      return r;
    }
  }
  r.final_error = x(2) - z_cmd;
  r.overshoot_pct = std::max(0.0, (max_z - z_cmd) / z_cmd * 100.0);
  r.settling_time_s = (last_outside < duration_s) ? last_outside : -1.0;
  return r;
}

}  // namespace divepilot::test
