#pragma once
// The mode manager: the only place the mode changes. Once per cycle it takes,
// in this order of precedence, and acts on at most ONE of them, so every change has exactly one
// cause in the status frame and the log:
//   1. BOOT complete (designs done, first valid depth)  -> the start mode      (boot_complete)
//   2. a failsafe ABORT (safety/failsafe_policy)         -> ABORT               (fault, cause_fault)
//   3. a new mode request (one per request frame)        -> as judge_request()  (request)
//   4. a failsafe SURFACE (mission computer silent, altitude lost) -> SURFACE   (mission_silent/fault)
//   5. the configured mission's next leg or its end      -> leg mode / SURFACE  (mission_leg/mission_end)
//   6. SURFACE held at the surface for surfaced_hold_s   -> IDLE when configured (surfaced)
// A request that meets a higher-precedence change in the same cycle waits for the next cycle
// (judged then against the new mode) rather than being lost or making a second change.
//
// Requests (judge_request; the driver has checked CRC and counter):
//   disarm  ARMED, DEPTH/ALTITUDE/PITCH, SURFACE -> IDLE. Accepted at depth too: stopping the
//           propeller is the operator's call (entanglement, a diver at the vehicle) and a
//           disarmed, positively buoyant vehicle drifts up. ABORT -> IDLE only at the surface
//           (valid depth < surface_depth_m), else abort_latched: a failsafe is not cancelled
//           from the surface computer while the vehicle is still down.
//   arm     IDLE -> ARMED; fault_active without a valid depth, with a plane or thruster fault,
//           or with any fault the policy aborts on.
//   depth / pitch / altitude / start_mission   from ARMED, a mission mode or SURFACE (not_armed
//           from BOOT/IDLE, abort_latched from ABORT); fault_active with a blocking fault;
//           altitude needs a valid altitude (no_altitude); start_mission needs a configured
//           mission (no_mission) and only starts from ARMED (illegal_transition elsewhere).
//           A depth/pitch/altitude request leaves a running configured mission (operator
//           override) unless it equals the present mode.
//   surface ARMED or a mission mode -> SURFACE.   abort   ARMED, a mission mode, SURFACE -> ABORT.
// A request for the present mode changes nothing and is not a rejection. Every request in BOOT
// is refused (not_armed for the modes that need arming, illegal_transition for the rest).

#include <cstdint>

#include "cycle/mode.hpp"
#include "cycle/transition.hpp"
#include "guidance/mission.hpp"
#include "safety/failsafe_policy.hpp"
#include "cycle/fault_id.hpp"

namespace divepilot::autopilot {

struct ModeManagerConfig {
  Mode start_mode{Mode::idle};     // after BOOT: idle, armed, depth or pitch
  bool start_mission{false};       // after BOOT: fly the configured mission (start.mode = "mission")
  double surface_depth_m{0.5};     // shallower than this is "at the surface"
  double surfaced_hold_s{5.0};     // ... for this long ends SURFACE
  bool idle_when_surfaced{true};   // SURFACE -> IDLE at the surface (false: stay in SURFACE)
};

// What a request is judged against.
struct RequestContext {
  bool depth_valid{false};
  double depth_m{0.0};
  bool altitude_valid{false};
  safety::FaultSet faults{0};      // active
  safety::FaultSet blocking{0};    // active faults the policy aborts on (FailsafeActions::blocking)
  bool mission_configured{false};
  Mode first_leg_mode{Mode::depth};
  bool mission_active{false};      // the configured mission is flying now
  double surface_depth_m{0.5};
};

struct RequestVerdict {
  Mode target{Mode::boot};         // == the present mode with reason none: nothing to do
  RejectReason reason{RejectReason::none};
};

/// Faults that forbid arming besides the policy's blocking ones: a plane or thruster that does
/// not answer or does not follow.
inline constexpr safety::FaultSet kArmForbidding = safety::rule_faults(
    safety::FaultId::servo_stale, safety::FaultId::servo_jammed, safety::FaultId::servo_slow,
    safety::FaultId::servo_node_silent, safety::FaultId::thruster_stale, safety::FaultId::thruster_lost,
    safety::FaultId::thruster_node_silent);

[[nodiscard]] RequestVerdict judge_request(Mode mode, ModeRequest request, const RequestContext& ctx) noexcept;

[[nodiscard]] constexpr Mode mode_of(guidance::LegKind k) noexcept {
  switch (k) {
    case guidance::LegKind::depth: return Mode::depth;
    case guidance::LegKind::altitude: return Mode::altitude;
    case guidance::LegKind::pitch: return Mode::pitch;
  }
  return Mode::depth;
}

// Everything one cycle brings to the manager.
struct ModeCycleInput {
  double time_s{0.0};
  bool ready{false};               // designs done and a valid depth (leaves BOOT)
  ModeRequest request{ModeRequest::none};
  double request_stamp_s{-1.0};    // a new stamp is a new request frame
  RequestContext context{};
  safety::FailsafeActions failsafe{};
  double leg_error{0.0};           // measured - target of the leg in flight (MissionRunner::step)
};

struct ModeChange {
  Mode previous{Mode::boot};
  Mode mode{Mode::boot};
  TransitionCause cause{TransitionCause::none};
  safety::FaultId cause_fault{safety::FaultId::count};
  RejectReason rejected{RejectReason::none};
  ModeRequest rejected_request{ModeRequest::none};
  bool leg_started{false};         // a mission leg began this cycle (new set point)

  [[nodiscard]] bool changed() const noexcept { return previous != mode; }
};

class ModeManager {
 public:
  /// `mission` must outlive the manager (it is the config's).
  void init(const ModeManagerConfig& config, const guidance::Mission& mission) noexcept;

  [[nodiscard]] ModeChange step(const ModeCycleInput& in) noexcept;

  [[nodiscard]] Mode mode() const noexcept { return mode_; }
  [[nodiscard]] const guidance::MissionRunner& mission() const noexcept { return runner_; }

 private:
  void enter(ModeChange& c, Mode m, TransitionCause cause, safety::FaultId fault) noexcept;

  ModeManagerConfig config_{};
  const guidance::Mission* mission_{nullptr};
  guidance::MissionRunner runner_{};
  Mode mode_{Mode::boot};
  double last_request_stamp_s_{-1.0};
  bool at_surface_{false};
  double at_surface_since_s_{0.0};
};

}  // namespace divepilot::autopilot
