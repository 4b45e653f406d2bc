#pragma once
// The pitch the depth laws of the redefined output (inverse_servo.hpp, integral_smc.hpp) fly in
// PITCH style (a PITCH leg, the ABORT rise), on the same 4-state model x = [w, q, θ, z]. Pitch is
// minimum phase from the plane (relative degree 2, θ̈ = A_q x + b_q δ with A_q, b_q the pitch-rate
// row of the model), so it is inverted exactly, with integral action:
//     δ = (v − A_q x) / b_q,   v = −p2 q − p1 θ̃ − p0 ∫θ̃,   θ̃ = θ − θd,
// s³ + p2 s² + p1 s + p0 from three configured real poles. The zero dynamics are the heave's, with
// this δ substituted: w' = (a_ww − b_w a_qw / b_q) w + ..., stable for a torpedo-shaped vehicle
// (REMUS 100 at 1.54 m/s: −1.98 1/s, tests/unit/control/pitch_hold_test.cpp); init refuses a model where they are not. The integral holds
// while the plane is clipped. Allocation-free.

#include <array>

#include "core/design_status.hpp"
#include "model/heave_pitch_model.hpp"

namespace divepilot::control {

struct PitchHoldParams {
  std::array<double, 3> poles{-0.8, -1.0, -1.2};  // 1/s
  double plane_limit_rad{0.26};
};

class PitchHold {
 public:
  [[nodiscard]] core::DesignStatus init(const model::HeavePitchModel& m, const PitchHoldParams& p,
                                        double period_s) noexcept;
  /// The plane for the pitch target `theta_d`; a non-finite input gives 0, nothing integrated.
  double step(const model::HeavePitchVector& x, double theta_d, double plane_offset = 0.0) noexcept;
  void reset() noexcept { integral_ = 0.0; }
  /// Starts afresh with the integral set so that this step's inputs would fly `plane_now`.
  void reset_to(const model::HeavePitchVector& x, double theta_d, double plane_offset, double plane_now) noexcept;
  /// The zero dynamics' eigenvalue (the heave's, under this law), 1/s.
  [[nodiscard]] double zero_dynamics() const noexcept { return zero_; }

 private:
  model::HeavePitchRow aq_{model::HeavePitchRow::Zero()};
  double bq_{1.0};
  double p0_{0.0}, p1_{0.0}, p2_{0.0};
  double limit_{0.26};
  double dt_{0.02};
  double integral_{0.0};
  double zero_{0.0};
};

}  // namespace divepilot::control
