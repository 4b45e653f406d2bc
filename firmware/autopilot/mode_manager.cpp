#include "autopilot/mode_manager.hpp"

namespace divepilot::autopilot {
namespace {

constexpr double kTimeSlack_s = 1e-6;  // cycle times are sums of the period (see guidance/mission.cpp)

bool mission_mode(Mode m) noexcept { return m == Mode::depth || m == Mode::altitude || m == Mode::pitch; }
bool unarmed(Mode m) noexcept { return m == Mode::boot || m == Mode::idle; }

}  // namespace

RequestVerdict judge_request(Mode mode, ModeRequest request, const RequestContext& ctx) noexcept {
  const auto reject = [mode](RejectReason r) { return RequestVerdict{mode, r}; };
  const auto go = [](Mode m) { return RequestVerdict{m, RejectReason::none}; };
  if (static_cast<std::uint8_t>(request) >= kModeRequestCount) return reject(RejectReason::unknown_request);
  switch (request) {
    case ModeRequest::none:
      return go(mode);
    case ModeRequest::disarm:
      if (mode == Mode::boot) return reject(RejectReason::illegal_transition);
      if (mode == Mode::abort && !(ctx.depth_valid && ctx.depth_m < ctx.surface_depth_m)) {
        return reject(RejectReason::abort_latched);
      }
      return go(Mode::idle);
    case ModeRequest::arm:
      if (mode == Mode::armed) return go(mode);
      if (mode == Mode::abort) return reject(RejectReason::abort_latched);
      if (mode != Mode::idle) return reject(RejectReason::illegal_transition);
      if (!ctx.depth_valid || (ctx.faults & kArmForbidding) != 0U || ctx.blocking != 0U) {
        return reject(RejectReason::fault_active);
      }
      return go(Mode::armed);
    case ModeRequest::depth:
    case ModeRequest::altitude:
    case ModeRequest::pitch: {
      const Mode target = request == ModeRequest::depth      ? Mode::depth
                          : request == ModeRequest::altitude ? Mode::altitude
                                                             : Mode::pitch;
      if (unarmed(mode)) return reject(RejectReason::not_armed);
      if (mode == Mode::abort) return reject(RejectReason::abort_latched);
      if (mode == target) return go(mode);
      if (ctx.blocking != 0U) return reject(RejectReason::fault_active);
      if (target == Mode::altitude && !ctx.altitude_valid) return reject(RejectReason::no_altitude);
      return go(target);
    }
    case ModeRequest::surface:
      if (unarmed(mode)) return reject(RejectReason::not_armed);
      if (mode == Mode::abort) return reject(RejectReason::abort_latched);
      return go(Mode::surface);
    case ModeRequest::abort:
      if (unarmed(mode)) return reject(RejectReason::not_armed);
      return go(Mode::abort);
    case ModeRequest::start_mission:
      if (unarmed(mode)) return reject(RejectReason::not_armed);
      if (mode == Mode::abort) return reject(RejectReason::abort_latched);
      if (ctx.mission_active) return go(mode);  // already flying it
      if (mode != Mode::armed) return reject(RejectReason::illegal_transition);
      if (!ctx.mission_configured) return reject(RejectReason::no_mission);
      if (ctx.blocking != 0U) return reject(RejectReason::fault_active);
      if (ctx.first_leg_mode == Mode::altitude && !ctx.altitude_valid) return reject(RejectReason::no_altitude);
      return go(ctx.first_leg_mode);
  }
  return reject(RejectReason::unknown_request);
}

void ModeManager::init(const ModeManagerConfig& config, const guidance::Mission& mission) noexcept {
  config_ = config;
  mission_ = &mission;
  runner_ = guidance::MissionRunner{};
  mode_ = Mode::boot;
  last_request_stamp_s_ = -1.0;
  at_surface_ = false;
  at_surface_since_s_ = 0.0;
}

void ModeManager::enter(ModeChange& c, Mode m, TransitionCause cause, safety::FaultId fault) noexcept {
  mode_ = m;
  c.mode = m;
  c.cause = cause;
  c.cause_fault = fault;
  at_surface_ = false;
}

ModeChange ModeManager::step(const ModeCycleInput& in) noexcept {
  using safety::FaultId;
  ModeChange c;
  c.previous = mode_;
  c.mode = mode_;
  const double now = in.time_s;
  const Mode first_leg = mission_->empty() ? Mode::depth : mode_of(mission_->legs[0].kind);

  // 1. Boot.
  if (mode_ == Mode::boot && in.ready) {
    if (config_.start_mission && !mission_->empty()) {
      runner_.start(*mission_, now);
      c.leg_started = true;
      enter(c, first_leg, TransitionCause::boot_complete, FaultId::count);
    } else {
      enter(c, config_.start_mode, TransitionCause::boot_complete, FaultId::count);
    }
  }
  // 2. Failsafe ABORT (the policy only asks for it from a flying mode).
  if (!c.changed() && in.failsafe.abort && mode_ != Mode::abort) {
    runner_.stop();
    enter(c, Mode::abort, TransitionCause::fault, in.failsafe.abort_fault);
  }
  // 3. A new request frame; it waits a cycle behind a change of higher precedence.
  const bool new_request = in.request_stamp_s >= 0.0 && in.request_stamp_s != last_request_stamp_s_;
  if (new_request && !c.changed()) {
    last_request_stamp_s_ = in.request_stamp_s;
    RequestContext ctx = in.context;
    ctx.mission_configured = !mission_->empty();
    ctx.first_leg_mode = first_leg;
    ctx.mission_active = runner_.active();
    ctx.surface_depth_m = config_.surface_depth_m;
    const RequestVerdict v = judge_request(mode_, in.request, ctx);
    if (v.reason != RejectReason::none) {
      c.rejected = v.reason;
      c.rejected_request = in.request;
    } else if (v.target != mode_) {
      runner_.stop();
      if (in.request == ModeRequest::start_mission) {
        runner_.start(*mission_, now);
        c.leg_started = true;
      }
      enter(c, v.target, TransitionCause::request, FaultId::count);
    }
  }
  // 4. Failsafe SURFACE.
  if (!c.changed() && in.failsafe.surface && mission_mode(mode_)) {
    runner_.stop();
    enter(c, Mode::surface, in.failsafe.surface_cause, in.failsafe.surface_fault);
  }
  // 5. The configured mission.
  if (!c.changed() && runner_.active() && mission_mode(mode_)) {
    switch (runner_.step(now, in.leg_error)) {
      case guidance::MissionRunner::Event::next_leg: {
        c.leg_started = true;
        const Mode m = mode_of(runner_.leg().kind);
        if (m != mode_) enter(c, m, TransitionCause::mission_leg, FaultId::count);
        break;
      }
      case guidance::MissionRunner::Event::finished:
        enter(c, Mode::surface, TransitionCause::mission_end, FaultId::count);
        break;
      case guidance::MissionRunner::Event::none:
        break;
    }
  }
  // 6. Surfaced.
  if (mode_ == Mode::surface && !c.changed()) {
    const bool at = in.context.depth_valid && in.context.depth_m < config_.surface_depth_m;
    if (at && !at_surface_) at_surface_since_s_ = now;
    at_surface_ = at;
    if (at && config_.idle_when_surfaced && now - at_surface_since_s_ + kTimeSlack_s >= config_.surfaced_hold_s) {
      enter(c, Mode::idle, TransitionCause::surfaced, FaultId::count);
    }
  }
  return c;
}

}  // namespace divepilot::autopilot
