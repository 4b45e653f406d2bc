#pragma once
// Failsafe policy: what the autopilot does about the faults the health monitor
// reports. A pure function of (mode, active faults, faults raised this cycle, how long the mission
// computer has been silent, configuration): no state, so each reaction is a table row a test can
// check and a reader can audit. The mode manager carries the actions out; the monitor only
// reports (health_monitor.hpp).
//
// Faults are grouped into rules (kFailsafeRules); each rule has one configurable reaction
// ([failsafe] keys in the autopilot config, accepted values per rule). The defaults:
//   attitude lost          -> degrade   (fly on the observer from depth alone; Cristi1990 sec. V)
//   depth lost/implausible -> abort     (nothing else tells the law how deep it is)
//   plane jammed           -> abort, thrust abort.jammed_rpm
//   plane slow             -> degrade   (plain SMC: an adaptive law would learn the servo's lag)
//   plane feedback lost    -> degrade   (the jam check is blind; plain SMC, flagged)
//   thruster lost          -> abort by buoyancy (thrust 0, plane at the rise angle)
//   max depth (predicted)  -> abort
//   min altitude           -> climb     (depth target capped at z + altitude - min_altitude - margin)
//   altitude lost          -> surface   (only in ALTITUDE: the set point cannot be formed)
//   mission computer silent-> continue, then SURFACE after failsafe.mission_silent_continue_s
//   overruns               -> degrade   (plain SMC, the cheapest law)
//   bus off                -> abort     (no command reaches the actuators while it lasts, but
//                                        when the controller recovers the first commands must be
//                                        a rise, not the rest of a mission flown blind; the
//                                        status frame then says why)
// Faults in no rule (bus_error_passive, node_not_operational, device_emergency, setpoint_clipped,
// command_not_finite, mission_node_silent, speed_invalid) are logged and announced only; a lost speed
// log has its own fallback, the rpm estimate (autopilot/speed_estimate.hpp).

#include <array>
#include <cstdint>

#include "cycle/mode.hpp"
#include "cycle/transition.hpp"
#include "cycle/fault_id.hpp"

namespace divepilot::safety {

enum class Reaction : std::uint8_t {
  log = 0,                // report only (bench use; no action)
  degrade = 1,            // keep the mode on a reduced configuration (the rule says which)
  climb = 2,              // min altitude: cap the depth target above the seabed
  surface = 3,            // orderly SURFACE
  abort = 4,              // ABORT
  continue_then_surface = 5,  // mission computer silent: keep the leg, SURFACE after a delay
};

[[nodiscard]] constexpr const char* to_string(Reaction r) noexcept {
  switch (r) {
    case Reaction::log: return "log";
    case Reaction::degrade: return "degrade";
    case Reaction::climb: return "climb";
    case Reaction::surface: return "surface";
    case Reaction::abort: return "abort";
    case Reaction::continue_then_surface: return "continue";
  }
  return "?";
}
[[nodiscard]] constexpr std::uint8_t reaction_bit(Reaction r) noexcept {
  return static_cast<std::uint8_t>(1U << static_cast<unsigned>(r));
}

enum class FailsafeRule : std::uint8_t {
  attitude_lost,
  depth_lost,
  servo_jammed,
  servo_slow,
  servo_feedback_lost,
  thruster_lost,
  max_depth,
  min_altitude,
  altitude_lost,
  mission_silent,
  overruns,
  bus_off,
  count
};
inline constexpr std::size_t kFailsafeRuleCount = static_cast<std::size_t>(FailsafeRule::count);

struct FailsafeConfig {
  std::array<Reaction, kFailsafeRuleCount> reaction{
      Reaction::degrade,                // attitude_lost
      Reaction::abort,                  // depth_lost
      Reaction::abort,                  // servo_jammed
      Reaction::degrade,                // servo_slow
      Reaction::degrade,                // servo_feedback_lost
      Reaction::abort,                  // thruster_lost
      Reaction::abort,                  // max_depth
      Reaction::climb,                  // min_altitude
      Reaction::surface,                // altitude_lost
      Reaction::continue_then_surface,  // mission_silent
      Reaction::degrade,                // overruns
      Reaction::abort,                  // bus_off
  };
  // A leg in flight when the mission computer falls silent is finished this long after the
  // mission_silent fault is raised (which itself takes safety.mission_silent_s of silence).
  double mission_silent_continue_s{60.0};
  // ABORT without the gyro: the law at the rise pitch on the depth-only observer (false), or the
  // fixed nose-up plane (true) for a vehicle whose observer cannot be trusted in closed loop (the
  // REMUS configs: the reduced pitch model ignores heave, and SMC on its estimate diverges there).
  bool fixed_plane_without_gyro{false};

  [[nodiscard]] constexpr Reaction of(FailsafeRule r) const noexcept {
    return reaction[static_cast<std::size_t>(r)];
  }
  constexpr void set(FailsafeRule r, Reaction v) noexcept { reaction[static_cast<std::size_t>(r)] = v; }
};

template <class... F>
[[nodiscard]] constexpr FaultSet rule_faults(F... f) noexcept {
  return (FaultSet{0} | ... | bit(f));
}

// One rule: its config key under [failsafe], the faults it covers, the reactions it accepts.
struct FailsafeRuleInfo {
  const char* key;
  FaultSet faults;
  std::uint8_t accepted;  // reaction_bit()s
};

inline constexpr std::array<FailsafeRuleInfo, kFailsafeRuleCount> kFailsafeRules{{
    {"attitude_lost",
     rule_faults(FaultId::attitude_stale, FaultId::attitude_frame_errors, FaultId::attitude_jump,
                 FaultId::attitude_stuck, FaultId::attitude_node_silent),
     static_cast<std::uint8_t>(reaction_bit(Reaction::degrade) | reaction_bit(Reaction::abort))},
    {"depth_lost",
     rule_faults(FaultId::depth_stale, FaultId::depth_frame_errors, FaultId::depth_out_of_range,
                 FaultId::depth_jump, FaultId::depth_stuck, FaultId::pressure_node_silent),
     static_cast<std::uint8_t>(reaction_bit(Reaction::abort) | reaction_bit(Reaction::log))},
    {"servo_jammed", bit(FaultId::servo_jammed),
     static_cast<std::uint8_t>(reaction_bit(Reaction::abort) | reaction_bit(Reaction::log))},
    {"servo_slow", bit(FaultId::servo_slow),
     static_cast<std::uint8_t>(reaction_bit(Reaction::degrade) | reaction_bit(Reaction::abort) |
                               reaction_bit(Reaction::log))},
    {"servo_feedback_lost", rule_faults(FaultId::servo_stale, FaultId::servo_node_silent),
     static_cast<std::uint8_t>(reaction_bit(Reaction::degrade) | reaction_bit(Reaction::abort) |
                               reaction_bit(Reaction::log))},
    {"thruster_lost", rule_faults(FaultId::thruster_lost, FaultId::thruster_stale, FaultId::thruster_node_silent),
     static_cast<std::uint8_t>(reaction_bit(Reaction::abort) | reaction_bit(Reaction::log))},
    {"max_depth", bit(FaultId::max_depth),
     static_cast<std::uint8_t>(reaction_bit(Reaction::abort) | reaction_bit(Reaction::surface))},
    {"min_altitude", bit(FaultId::min_altitude),
     static_cast<std::uint8_t>(reaction_bit(Reaction::climb) | reaction_bit(Reaction::abort) |
                               reaction_bit(Reaction::log))},
    {"altitude_lost", rule_faults(FaultId::altitude_invalid, FaultId::echo_node_silent),
     static_cast<std::uint8_t>(reaction_bit(Reaction::surface) | reaction_bit(Reaction::abort))},
    {"mission_silent", bit(FaultId::mission_silent),
     static_cast<std::uint8_t>(reaction_bit(Reaction::continue_then_surface) | reaction_bit(Reaction::surface) |
                               reaction_bit(Reaction::abort))},
    {"overruns", bit(FaultId::overruns),
     static_cast<std::uint8_t>(reaction_bit(Reaction::degrade) | reaction_bit(Reaction::abort) |
                               reaction_bit(Reaction::log))},
    {"bus_off", bit(FaultId::bus_off),
     static_cast<std::uint8_t>(reaction_bit(Reaction::abort) | reaction_bit(Reaction::log))},
}};

[[nodiscard]] constexpr const FailsafeRuleInfo& info(FailsafeRule r) noexcept {
  return kFailsafeRules[static_cast<std::size_t>(r)];
}

struct PolicyInput {
  autopilot::Mode mode{autopilot::Mode::boot};
  FaultSet active{0};
  FaultSet raised{0};                // this cycle (names the cause when several are active)
  double mission_silent_for_s{0.0};  // how long mission_silent has been active (0: not active)
  bool mission_from_config{false};   // a configured mission is flying: it needs no mission computer
};

// How ABORT drives the thruster and the plane, from every active fault (not only the first):
// a thruster lost after a depth abort still makes the rise a buoyant one.
enum class AbortThrust : std::uint8_t { rise, jammed, none };  // abort.rpm, abort.jammed_rpm, 0
// The law at the rise pitch (on the gyro, or on the depth-only observer without it), or with
// neither gyro nor depth a fixed nose-up plane (abort.fallback_plane_deg).
enum class AbortPlane : std::uint8_t { pitch_law, fixed };

struct FailsafeActions {
  bool abort{false};                 // enter ABORT now (only from a flying mode, see decide())
  FaultId abort_fault{FaultId::count};
  bool surface{false};               // enter SURFACE now
  autopilot::TransitionCause surface_cause{autopilot::TransitionCause::none};
  FaultId surface_fault{FaultId::count};
  AbortThrust thrust{AbortThrust::rise};
  AbortPlane plane{AbortPlane::pitch_law};
  // Degradations in force (Outputs::degraded is their OR).
  bool use_observer{false};          // the law flies on the depth-only observer
  bool use_fallback_law{false};      // failsafe.fallback_law (the plain SMC by default) instead of autopilot.law
  bool min_altitude_climb{false};    // the depth target is capped above the seabed
  // Active faults whose rule is abort (mode-independent rules only): the mode manager will not
  // arm or start a mission mode with any of them, since the policy would abort at once.
  FaultSet blocking{0};

  [[nodiscard]] bool degraded() const noexcept { return use_observer || use_fallback_law || min_altitude_climb; }
};

/// Flying modes: those the policy may leave for ABORT or SURFACE (BOOT, IDLE and ARMED hold the
/// plane neutral at zero thrust; there a blocking fault refuses the requests instead).
[[nodiscard]] constexpr bool flying(autopilot::Mode m) noexcept {
  return m == autopilot::Mode::depth || m == autopilot::Mode::altitude || m == autopilot::Mode::pitch ||
         m == autopilot::Mode::surface;
}

[[nodiscard]] FailsafeActions decide(const PolicyInput& in, const FailsafeConfig& config) noexcept;

/// The fault that names a reaction among `candidates`: the lowest-numbered one raised this cycle,
/// else the lowest-numbered active one; FaultId::count when the set is empty.
[[nodiscard]] FaultId naming_fault(FaultSet candidates, FaultSet raised) noexcept;

}  // namespace divepilot::safety
