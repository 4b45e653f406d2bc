#include "guidance/mission.hpp"

#include <cmath>

namespace divepilot::guidance {
namespace {
// Cycle times are sums of the period: a duration of exactly N periods must end on cycle N, not
// N + 1 because the sum came out a few ulps short.
constexpr double kTimeSlack_s = 1e-6;
}  // namespace

void MissionRunner::start(const Mission& mission, double now_s) noexcept {
  mission_ = &mission;
  active_ = !mission.empty();
  if (active_) begin_leg(0, now_s);
}

void MissionRunner::begin_leg(std::uint8_t index, double now_s) noexcept {
  index_ = index;
  leg_start_s_ = now_s;
  in_band_ = false;
  in_band_since_s_ = now_s;
}

MissionRunner::Event MissionRunner::step(double now_s, double error) noexcept {
  if (!active_) return Event::none;
  const MissionLeg& l = leg();
  const double elapsed = now_s - leg_start_s_;
  bool done = false;
  if (l.end == LegEnd::duration) {
    done = elapsed + kTimeSlack_s >= l.duration_s;
  } else {
    const bool inside = std::isfinite(error) && std::fabs(error) <= l.tolerance;
    if (inside && !in_band_) in_band_since_s_ = now_s;
    in_band_ = inside;
    done = (inside && now_s - in_band_since_s_ + kTimeSlack_s >= l.hold_s) ||
           (l.timeout_s > 0.0 && elapsed + kTimeSlack_s >= l.timeout_s);
  }
  if (!done) return Event::none;
  if (index_ + 1U >= mission_->count) {
    active_ = false;
    return Event::finished;
  }
  begin_leg(static_cast<std::uint8_t>(index_ + 1U), now_s);
  return Event::next_leg;
}

}  // namespace divepilot::guidance
