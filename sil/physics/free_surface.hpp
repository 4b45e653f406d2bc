#pragma once
// The free surface, as far as a vehicle that reaches it needs one: the fraction of the hull still
// under water. The hull of diameter D is taken as a slab through its axis, so the fraction falls
// linearly from 1 at CB depth +D/2 to 0 at −D/2 (a circular section would give a smooth S-curve;
// the equilibrium it floats at differs by a few centimetres). Buoyancy and the wave loads scale
// with it, so an aborting vehicle comes to rest on the surface instead of flying out of it. Waves
// breaking over a floating hull, wave-making resistance and the added mass's surface effect are
// not modelled.

#include <algorithm>

namespace divepilot::sil {

[[nodiscard]] inline double submerged_fraction(double cb_depth_m, double diameter_m) noexcept {
  if (diameter_m <= 0.0) return 1.0;
  return std::clamp(0.5 + cb_depth_m / diameter_m, 0.0, 1.0);
}

}  // namespace divepilot::sil
