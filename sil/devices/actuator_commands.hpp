#pragma once
// The command side of the emulated stern-plane servo and thruster: STERN_SERVO_COMMAND and
// THRUSTER_COMMAND checked by hal's command receivers (CRC, alive counter, range) exactly like the
// real devices would, and turned into the Simulation's Commands. A command that does not come (or
// comes rejected) leaves the last good one in force, as a real servo holds its last set point;
// both cases are counted.

#include <cstdint>

#include "divepilot/hal/can_frame.hpp"
#include "divepilot/hal/drivers/stern_plane_servo.hpp"
#include "divepilot/hal/drivers/thruster.hpp"
#include "physics/simulation.hpp"

namespace divepilot::sil::devices {

struct CommandCounters {
  std::uint32_t plane_applied{0};    // cycles whose plane command arrived valid
  std::uint32_t rpm_applied{0};
  std::uint32_t plane_missing{0};    // cycles without a plane command frame: last one held
  std::uint32_t rpm_missing{0};
  std::uint32_t plane_rejected{0};   // frames refused by the receiver (CRC, counter, range)
  std::uint32_t rpm_rejected{0};
  std::uint32_t plane_unheard{0};    // frames a bus-off servo never received (fault bus_off)
  std::uint32_t rpm_unheard{0};
};

class ActuatorCommands {
 public:
  // `initial` holds until the first valid command (the actuators' initial state of the scenario).
  explicit ActuatorCommands(const Commands& initial) noexcept : commands_(initial) {}

  static constexpr hal::CanFilter plane_filter() noexcept { return PlaneReceiver::filter(); }
  static constexpr hal::CanFilter rpm_filter() noexcept { return RpmReceiver::filter(); }

  void begin_cycle() noexcept { arrived_ = 0; }
  // A bus-off node receives nothing: its command frames still end the cycle's wait (the
  // autopilot did send them) but are neither checked nor applied; the last command holds.
  void set_deaf(bool plane, bool rpm) noexcept {
    plane_deaf_ = plane;
    rpm_deaf_ = rpm;
  }
  // True if the frame was one of the two command frames (valid or not).
  bool handle(const hal::CanFrame& frame) noexcept;
  // Both command frames of this cycle arrived (a rejected frame counts: the autopilot did answer).
  [[nodiscard]] bool complete() const noexcept { return arrived_ == kBoth; }
  // Counts the commands that did not come this cycle.
  void end_cycle() noexcept;

  [[nodiscard]] const Commands& commands() const noexcept { return commands_; }
  [[nodiscard]] const CommandCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const hal::drivers::FrameStatistics& plane_statistics() const noexcept { return plane_.statistics(); }
  [[nodiscard]] const hal::drivers::FrameStatistics& rpm_statistics() const noexcept { return rpm_.statistics(); }

 private:
  using PlaneReceiver = hal::drivers::SternPlaneServoCommandReceiver;
  using RpmReceiver = hal::drivers::ThrusterCommandReceiver;
  static constexpr std::uint32_t kPlane = 1U;
  static constexpr std::uint32_t kRpm = 2U;
  static constexpr std::uint32_t kBoth = kPlane | kRpm;

  PlaneReceiver plane_{};
  RpmReceiver rpm_{};
  Commands commands_;
  std::uint32_t arrived_{0};
  bool plane_deaf_{false};
  bool rpm_deaf_{false};
  CommandCounters counters_{};
};

}  // namespace divepilot::sil::devices
