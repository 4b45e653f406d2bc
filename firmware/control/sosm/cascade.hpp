#pragma once
// What Yang2016's two laws (sosm_rhnn.hpp, csmc/csmc.hpp) share on their cascade depth -> pitch ->
// pitch rate -> plane: the kinematic inversion that turns a depth rate into a pitch, and the
// integral step of their integral surfaces under anti-windup.

#include <algorithm>
#include <cmath>

namespace divepilot::control {

// The autopilot's limits both cascades respect (LawContext).
struct SosmLimits {
  double plane_rad{0.4};
  double max_pitch_rad{0.3490658503988659};
};

}  // namespace divepilot::control

namespace divepilot::control::cascade {

/// The pitch that flies the depth rate `z_rate` (positive down) at speed `u`, from the kinematics
/// ż = w cos θ − u sin θ (θ nose-up positive): asin((w cos θ − ż) / u), within ±max_pitch.
/// `clipped`: the limit was reached (the loop's integrators must not wind further).
[[nodiscard]] inline double pitch_for_depth_rate(double z_rate, double w, double theta, double u,
                                                 double max_pitch_rad, bool& clipped) noexcept {
  const double s = (w * std::cos(theta) - z_rate) / u;
  const double s_max = std::sin(max_pitch_rad);
  clipped = std::fabs(s) > s_max;
  return std::asin(std::clamp(s, -s_max, s_max));
}

/// One integral step that may only unwind while `hold` (an output downstream is saturated).
inline void integrate(double& integral, double e, double dt, bool hold) noexcept {
  if (!hold || e * integral < 0.0) integral += e * dt;
}

}  // namespace divepilot::control::cascade
