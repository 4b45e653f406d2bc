#pragma once
// The flight the tests of the redefined-output laws (inverse_servo_test.cpp, integral_smc_test.cpp)
// fly them on: REMUS 100's 4-state Jacobian (remus100_jacobian.hpp) itself, with the exact state.

#include <cmath>

#include <CppUTest/TestHarness.h>

#include "guidance/command_generator.hpp"
#include "model/heave_pitch_model.hpp"
#include "remus100_jacobian.hpp"

namespace divepilot::test {

inline constexpr double kDt = 0.02;

struct Flight {
  double final_z{0.0};
  double wrong_way_m{0.0};      // the largest excursion above the start while diving, m
  double late_amplitude{0.0};   // max |z − zr| over the last 60 s
  double mean_plane_late{0.0};  // the plane's mean over the last 60 s
};

// 10 -> 15 m from rest under the 4th-order command generator (λ 1 rad/s, 0.5 m/s), on the linear
// model with a plane offset d0 (a trim the law does not know) and a heave disturbance
// a sin(ω t) (m/s², a wave's heave force per unit mass). 180 s; the plant by Euler at 1 ms.
// `Law`: step(x, zr, żr, z̈r, zr⃛) -> plane.
template <class Law>
Flight fly_step(Law& law, double d0, double a, double w) {
  const model::HeavePitchModel m = remus100_jacobian_154();
  guidance::CommandGenerator gen;
  CHECK(gen.init({1.0, 0.5, kDt}, 10.0).ok());
  model::HeavePitchVector x = model::HeavePitchVector::Zero();
  x(model::kHpDepth) = 10.0;
  Flight f;
  int late = 0;
  for (int k = 0; k * kDt < 180.0; ++k) {
    const double t = k * kDt;
    const guidance::DepthReference& r = gen.step(15.0);
    const double plane = law.step(x, r.z_m, r.rate_m_s, r.accel_m_s2, r.jerk_m_s3);
    for (int i = 0; i < 20; ++i) {
      const double tt = t + i * 1e-3;
      model::HeavePitchVector xdot = m.a * x + m.b * (plane + d0);
      xdot(model::kHpHeave) += a * std::sin(w * tt);
      x += xdot * 1e-3;
    }
    f.wrong_way_m = std::fmax(f.wrong_way_m, 10.0 - x(model::kHpDepth));
    if (t >= 120.0) {
      f.late_amplitude = std::fmax(f.late_amplitude, std::fabs(x(model::kHpDepth) - r.z_m));
      f.mean_plane_late += plane;
      ++late;
    }
  }
  f.final_z = x(model::kHpDepth);
  f.mean_plane_late /= late;
  return f;
}

}  // namespace divepilot::test
