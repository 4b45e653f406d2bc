#pragma once
// The PID cascade every peer autopilot flies (LSTS DUNE's depth and pitch controllers, MOOS-IvP
// pMarinePID, Fossen's PythonVehicleSimulator REMUS depth autopilot): an outer depth PID gives a
// pitch set point limited to +-max_pitch, an inner pitch PID (derivative on the measured pitch
// rate) gives the stern plane. The baseline the other laws are compared with.
//
// Signs: z is positive down and theta nose-up positive, so a vehicle below its depth target
// (z - zd > 0) needs nose up: theta_set = theta_d + outer(z - zd), all gains positive. The plane's
// nose-up direction is sign(b) of the design model (q' = ... + b delta), so the inner gains are
// positive magnitudes too, whatever the vehicle's plane convention.

#include "control/law_input.hpp"
#include "control/pid_cascade/pid.hpp"

namespace divepilot::control {

struct PidCascadeGains {
  PidGains depth{};                  // rad of pitch set point per m, per m s, per m/s of depth rate
  PidGains pitch{};                  // rad of plane per rad, per rad s, per rad/s of pitch rate
  double max_pitch_rad{0.3490658503988659};  // 20 deg: the outer loop's output limit
  double plane_limit_rad{0.4};
};

struct PidCascadeInput {
  double depth_error_m{0.0};         // z - zd (0 in PITCH style: the outer loop is then held)
  double depth_rate_m_s{0.0};        // measured dz/dt (positive down)
  double pitch_error_rad{0.0};       // theta - theta_d
  double pitch_rate_rad_s{0.0};      // measured q
  bool depth_style{true};            // false: hold theta_d (PITCH, ABORT), the outer loop frozen
};

class PidCascade {
 public:
  /// plane_sign: sign(b) of the design model, the plane direction that pitches nose up.
  PidCascade(const PidCascadeGains& gains, double plane_sign, double period_s) noexcept;

  /// The plane command, rad. Non-finite inputs give 0 (plane neutral) and leave the integrals.
  double step(const PidCascadeInput& in) noexcept;

  /// Bumpless transfer (a mode change, another law handing over): the integrals that make this
  /// cycle's outputs equal to the plane now flown and a pitch set point equal to the pitch now held.
  void reset(const PidCascadeInput& in, double plane_now_rad) noexcept;

  // The common law interface (control/law_input.hpp): the pitch rate of the state flown on,
  // the measured depth rate. The diagnostic is the pitch set point it asks for, theta_d + offset.
  double step(const LawInput& in) noexcept { return step(cascade_input(in)); }
  void reset(const LawInput& in, double plane_now_rad) noexcept { reset(cascade_input(in), plane_now_rad); }
  [[nodiscard]] double diagnostic() const noexcept { return pitch_offset_; }

  [[nodiscard]] double pitch_setpoint_offset_rad() const noexcept { return pitch_offset_; }
  [[nodiscard]] const Pid& depth_loop() const noexcept { return outer_; }
  [[nodiscard]] const Pid& pitch_loop() const noexcept { return inner_; }

 private:
  [[nodiscard]] static PidCascadeInput cascade_input(const LawInput& in) noexcept {
    return {in.error(model::kDepth), in.depth_rate_m_s, in.error(model::kPitch), in.error(model::kPitchRate),
            in.depth_style};
  }

  Pid outer_;
  Pid inner_;
  double sign_;
  double dt_;
  double pitch_offset_{0.0};  // outer output: theta_set - theta_d
};

}  // namespace divepilot::control
