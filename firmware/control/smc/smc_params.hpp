#pragma once
// The [smc] table: Cristi1990's sliding-mode law's poles and gains. Its plane limit is the
// autopilot's, which every law flies within.

#include "control/smc/sliding_mode_controller.hpp"
#include "core/poles.hpp"

namespace divepilot::control {

struct SmcParams {
  core::Poles<3> poles{0.0, -0.25, -0.27};  // one at zero (sliding_mode_design.hpp)
  SlidingModeGains gains{};
  // 0: Cristi1990's surface. < 0: the surface is designed on the model augmented with the depth
  // error's integral, with this fourth pole (design_sliding_mode_integral), 1/s.
  double integral_pole_per_s{0.0};
};

}  // namespace divepilot::control
