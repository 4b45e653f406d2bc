#pragma once
// REMUS 100's 4-state Jacobian at 1.54 m/s with the vehicle file's 308 N of buoyancy, x = [w, q,
// θ, z], as `divepilot-design --vehicle sil/vehicles/remus100.toml --speed 1.54` prints it (5
// decimals): open-loop unstable (a pitch pair at 0.39 ± 0.39j 1/s), depth-from-plane zeros
// -2.3178 and +7.1336 1/s. The firmware-side tests' copy, so they need no simulator.

#include "model/heave_pitch_model.hpp"

namespace divepilot::test {

inline model::HeavePitchModel remus100_jacobian_154() {
  model::HeavePitchModel m;
  m.a << -1.13918, 0.60431, 0.01324, 0.0,  //
      4.76480, -0.50376, -0.70556, 0.0,    //
      0.0, 1.0, 0.0, 0.0,                  //
      0.99853, 0.0, -1.54227, 0.0;
  m.b << -0.29730, -1.68206, 0.0, 0.0;
  m.speed_m_s = 1.54;
  m.min_speed_m_s = 1.31;  // +-15 %, as divepilot-design --emit-config states it
  m.max_speed_m_s = 1.77;
  return m;
}

// The table remus100-default.autopilot.toml flies: neutral ballast (B = W = 299 N) at 1500 rpm,
// 1.5463 m/s (divepilot-design --emit-config, full precision).
inline model::HeavePitchModel remus100_neutral_15463() {
  model::HeavePitchModel m;
  m.a << -1.1412230314064005, 0.60678798553019786, 0.013295953584097246, 0,  //
      4.78319023777079, -0.50587220744376749, -0.7055897343684201, 0,          //
      0, 1, 0, 0,                                                             //
      0.99854980804836568, 0, -1.5485456886232818, 0;
  m.b << -0.29973737214468593, -1.695849407632712, 0, 0;
  m.speed_m_s = 1.5463;
  m.min_speed_m_s = 1.3143549999999999;
  m.max_speed_m_s = 1.7782449999999999;
  return m;
}

}  // namespace divepilot::test
