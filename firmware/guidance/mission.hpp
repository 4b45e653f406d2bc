#pragma once
// A configured mission: an ordered list of legs flown one after the other, each
// a depth, altitude or pitch set point with its thruster speed and an end condition:
//   duration       the leg lasts duration_s from its first cycle;
//   until_settled  the leg ends once the measured value has stayed within tolerance of the target
//                  for hold_s without a break, or at timeout_s after its start if it never does
//                  (then the mission moves on: a leg that cannot settle, e.g. against a current,
//                  must not hold the vehicle down for ever).
// Fixed capacity (std::array), no heap; the runner is a few comparisons per cycle. The mode
// manager owns the runner and turns its events into transitions (mission_leg, mission_end).

#include <array>
#include <cstdint>

namespace divepilot::guidance {

enum class LegKind : std::uint8_t { depth, altitude, pitch };
enum class LegEnd : std::uint8_t { duration, until_settled };

[[nodiscard]] constexpr const char* to_string(LegKind k) noexcept {
  switch (k) {
    case LegKind::depth: return "depth";
    case LegKind::altitude: return "altitude";
    case LegKind::pitch: return "pitch";
  }
  return "?";
}

struct MissionLeg {
  LegKind kind{LegKind::depth};
  double target{0.0};        // depth m (down), altitude m (over the seabed) or pitch rad (nose up)
  bool cruise{true};         // thruster at start.cruise_rpm; false: at rpm
  double rpm{0.0};
  LegEnd end{LegEnd::duration};
  double duration_s{0.0};
  double tolerance{0.5};     // m or rad, like the target
  double hold_s{5.0};
  double timeout_s{0.0};     // <= 0: no timeout
};

inline constexpr std::size_t kMaxMissionLegs = 32;

struct Mission {
  std::array<MissionLeg, kMaxMissionLegs> legs{};
  std::uint8_t count{0};

  [[nodiscard]] bool empty() const noexcept { return count == 0; }
};

class MissionRunner {
 public:
  enum class Event : std::uint8_t { none, next_leg, finished };

  /// Starts leg 1 of `mission` at time `now_s` (a mission without legs does not start).
  void start(const Mission& mission, double now_s) noexcept;
  void stop() noexcept { active_ = false; }

  /// One cycle. `error` is the measured value minus the leg's target in force (the same unit as
  /// the target; not finite: not measured this cycle, which breaks a settling hold). On next_leg
  /// the new leg has started at `now_s`; on finished the runner is stopped.
  Event step(double now_s, double error) noexcept;

  [[nodiscard]] bool active() const noexcept { return active_; }
  /// 1-based number of the leg in flight; 0 when no mission is flying.
  [[nodiscard]] std::uint8_t leg_number() const noexcept {
    return active_ ? static_cast<std::uint8_t>(index_ + 1U) : std::uint8_t{0};
  }
  [[nodiscard]] const MissionLeg& leg() const noexcept { return mission_->legs[index_]; }

 private:
  void begin_leg(std::uint8_t index, double now_s) noexcept;

  const Mission* mission_{nullptr};
  std::uint8_t index_{0};
  bool active_{false};
  double leg_start_s_{0.0};
  bool in_band_{false};
  double in_band_since_s_{0.0};
};

}  // namespace divepilot::guidance
