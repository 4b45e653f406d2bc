#pragma once
// The controller a law of the redefined depth output flies (inverse_servo_law.hpp,
// integral_smc_law.hpp): its depth core (InverseServo or IntegralSmc) in DEPTH style, the pitch
// hold (pitch_hold.hpp) in PITCH style, both on the 4-state estimate [w, q, θ, z] the full-order
// observer gives (LawInput::heave_pitch_state). A change of style (the min-altitude climb inside a
// PITCH leg comes without a mode change) starts the incoming part from the plane flown, as a reset
// does. `offset_feedforward` (0 .. 1) is how much of the observer's plane offset d is subtracted
// from the command: 1 cancels the trim the observer has learnt, leaving the integral the residual.
// `plane_filter_s` (0: off) is a first-order low-pass on the command, exact ZOH, starting at the
// plane flown: the inversion's C A³ x carries the gyro's noise to the plane (on REMUS 100 the
// plane travelled 2.4-3.7x the PID baseline's on the robustness suite without it).

#include <cmath>

#include "control/law_input.hpp"
#include "control/nmp/pitch_hold.hpp"
#include "model/heave_pitch_model.hpp"

namespace divepilot::control {

template <class Core>
class RedefinedOutputLaw {
 public:
  RedefinedOutputLaw(const Core& depth, const PitchHold& pitch, double offset_feedforward, double plane_filter_s = 0.0,
                     double period_s = 0.02) noexcept
      : depth_(depth),
        pitch_(pitch),
        feedforward_(offset_feedforward),
        alpha_(plane_filter_s > 0.0 ? 1.0 - std::exp(-period_s / plane_filter_s) : 1.0) {}

  double step(const LawInput& in) noexcept {
    const model::HeavePitchVector& x = in.heave_pitch_state;
    const double d = feedforward_ * in.plane_offset_rad;
    const DepthReferenceInput& r = in.reference;
    if constexpr (requires(Core& c) { c.observe_plane(0.0); }) depth_.observe_plane(in.previous_plane_rad);
    if (in.depth_style != depth_style_) start(in, in.previous_plane_rad);
    const double u = in.depth_style ? depth_.step(x, r.z_m, r.rate_m_s, r.accel_m_s2, r.jerk_m_s3, d)
                                    : pitch_.step(x, in.pitch_target_rad, d);
    filtered_ += alpha_ * (u - filtered_);
    return filtered_;
  }

  void reset(const LawInput& in, double plane_now_rad) noexcept { start(in, plane_now_rad); }

  /// The depth core's (ξ̃1 or S); 0 in PITCH style.
  [[nodiscard]] double diagnostic() const noexcept { return depth_style_ ? depth_.diagnostic() : 0.0; }

 private:
  void start(const LawInput& in, double plane_now_rad) noexcept {
    const model::HeavePitchVector& x = in.heave_pitch_state;
    const double d = feedforward_ * in.plane_offset_rad;
    const DepthReferenceInput& r = in.reference;
    depth_style_ = in.depth_style;
    filtered_ = std::isfinite(plane_now_rad) ? plane_now_rad : 0.0;
    if (depth_style_) {
      depth_.reset_to(x, r.z_m, r.rate_m_s, r.accel_m_s2, r.jerk_m_s3, d, plane_now_rad);
    } else {
      pitch_.reset_to(x, in.pitch_target_rad, d, plane_now_rad);
    }
  }

  Core depth_;
  PitchHold pitch_;
  double feedforward_{1.0};
  double alpha_{1.0};     // the filter's step weight: 1 - e^(-T/tau), 1 when off
  double filtered_{0.0};  // the command last returned
  bool depth_style_{true};
};

}  // namespace divepilot::control
