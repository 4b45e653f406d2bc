#include "safety/failsafe_policy.hpp"

#include <bit>

namespace divepilot::safety {

using autopilot::Mode;
using autopilot::TransitionCause;

FaultId naming_fault(FaultSet candidates, FaultSet raised) noexcept {
  const FaultSet fresh = candidates & raised;
  const FaultSet pick = fresh != 0U ? fresh : candidates;
  if (pick == 0U) return FaultId::count;
  return static_cast<FaultId>(std::countr_zero(pick));
}

FailsafeActions decide(const PolicyInput& in, const FailsafeConfig& config) noexcept {
  FailsafeActions a;
  FaultSet abort_set = 0;    // active faults calling for ABORT in this mode
  FaultSet surface_set = 0;  // ... for SURFACE (cause: fault)
  bool silent_surface = false;
  for (std::size_t i = 0; i < kFailsafeRuleCount; ++i) {
    const auto rule = static_cast<FailsafeRule>(i);
    const FaultSet hit = in.active & kFailsafeRules[i].faults;
    if (hit == 0U) continue;
    const Reaction r = config.of(rule);
    switch (rule) {
      case FailsafeRule::altitude_lost:
        // Only ALTITUDE needs the echo sounder to form its set point; elsewhere min altitude
        // just stops being checked, which the fault announces.
        if (in.mode != Mode::altitude) break;
        if (r == Reaction::abort) abort_set |= hit;
        if (r == Reaction::surface) surface_set |= hit;
        break;
      case FailsafeRule::mission_silent:
        // A configured mission flies without the mission computer.
        if (in.mission_from_config) break;
        if (r == Reaction::abort) abort_set |= hit;
        if (r == Reaction::surface ||
            (r == Reaction::continue_then_surface && in.mission_silent_for_s >= config.mission_silent_continue_s)) {
          silent_surface = true;
        }
        break;
      default:
        if (r == Reaction::abort) {
          abort_set |= hit;
          a.blocking |= hit;
        } else if (r == Reaction::surface) {
          surface_set |= hit;
        } else if (r == Reaction::degrade) {
          if (rule == FailsafeRule::attitude_lost) {
            a.use_observer = true;
          } else {
            a.use_fallback_law = true;  // servo slow, plane feedback lost, overruns
          }
        } else if (r == Reaction::climb) {
          a.min_altitude_climb = true;
        }
        break;
    }
  }

  const FaultSet thruster = info(FailsafeRule::thruster_lost).faults;
  if ((in.active & thruster) != 0U) {
    a.thrust = AbortThrust::none;  // rise on buoyancy alone
  } else if (has(in.active, FaultId::servo_jammed)) {
    a.thrust = AbortThrust::jammed;
  }
  // Without the gyro the law still has the depth-only observer's pitch (unless the configuration
  // distrusts it); only with the depth gone too is there nothing to close a loop on.
  const bool gyro_lost = (in.active & info(FailsafeRule::attitude_lost).faults) != 0U;
  if (gyro_lost && (config.fixed_plane_without_gyro || (in.active & info(FailsafeRule::depth_lost).faults) != 0U)) {
    a.plane = AbortPlane::fixed;
  }

  if (flying(in.mode) && abort_set != 0U) {
    a.abort = true;
    a.abort_fault = naming_fault(abort_set, in.raised);
  } else if (in.mode == Mode::depth || in.mode == Mode::altitude || in.mode == Mode::pitch) {
    if (surface_set != 0U) {
      a.surface = true;
      a.surface_cause = TransitionCause::fault;
      a.surface_fault = naming_fault(surface_set, in.raised);
    } else if (silent_surface) {
      a.surface = true;
      a.surface_cause = TransitionCause::mission_silent;
      a.surface_fault = FaultId::mission_silent;
    }
  }
  return a;
}

}  // namespace divepilot::safety
