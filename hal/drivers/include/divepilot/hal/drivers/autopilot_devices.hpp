#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "divepilot/hal/can_frame.hpp"
#include "divepilot/hal/drivers/attitude_sensor.hpp"
#include "divepilot/hal/drivers/echo_sounder.hpp"
#include "divepilot/hal/drivers/lockstep_marker.hpp"
#include "divepilot/hal/drivers/autopilot_reports.hpp"
#include "divepilot/hal/drivers/mission_link.hpp"
#include "divepilot/hal/drivers/node_monitor.hpp"
#include "divepilot/hal/drivers/pressure_sensor.hpp"
#include "divepilot/hal/drivers/speed_log.hpp"
#include "divepilot/hal/drivers/stern_plane_servo.hpp"
#include "divepilot/hal/drivers/sync_producer.hpp"
#include "divepilot/hal/drivers/thruster.hpp"

namespace divepilot::hal::drivers {

// Every driver the autopilot node owns, with what the cycle needs around them:
//   filters()            the ids to open the CAN port with (kernel filters on SocketCAN): the seven
//                        sensor/feedback frames, the two mission frames, and the heartbeat and
//                        EMCY of each watched node;
//   begin_cycle()        after sending SYNC;
//   handle(frame)        for each received frame until cycle_complete() or the deadline;
//   missing_this_cycle() which per-cycle frames did not come (a bit per Device), for the fault log.
// The autopilot's own outgoing reports (health, EMCY) are encoded by `health` and `emergency`.
class AutopilotDevices {
 public:
  enum class Device : std::uint8_t {
    kPressure, kAttitude, kSternServo, kThruster, kEchoDown, kEchoAhead, kSpeedLog, kCount
  };
  static constexpr std::uint32_t kAllDevices = (1U << static_cast<unsigned>(Device::kCount)) - 1U;
  static constexpr std::size_t kDeviceFilterCount = 9;
  // + the SIL harness's lockstep marker (lockstep_marker.hpp)
  static constexpr std::size_t kFilterCount = kDeviceFilterCount + NodeMonitor::kFilterCount + 1;  // 26

  [[nodiscard]] static constexpr std::array<CanFilter, kFilterCount> filters() noexcept {
    const std::array<CanFilter, kDeviceFilterCount> devices{
        PressureSensorDriver::filter(),
        AttitudeSensorDriver::filter(),
        SternPlaneServoDriver::filter(),
        ThrusterDriver::filter(),
        DownEchoSounderDriver::filter(),
        AheadEchoSounderDriver::filter(),
        SpeedLogDriver::filter(),
        FrameReceiver<MissionSetpoints, can::kMissionSetpoint>::filter(),
        FrameReceiver<MissionModeRequest, can::kMissionMode>::filter()};
    const auto nmt = NodeMonitor::filters();
    std::array<CanFilter, kFilterCount> all{};
    for (std::size_t i = 0; i < devices.size(); ++i) all[i] = devices[i];
    for (std::size_t i = 0; i < nmt.size(); ++i) all[devices.size() + i] = nmt[i];
    all[kFilterCount - 1] = CanFilter{kLockstepMarkerId, CanFrame::kStandardIdMask};
    return all;
  }

  void begin_cycle() noexcept {
    arrived_ = 0;
    marker_ = std::nullopt;
  }

  // A rejected frame still counts as arrived (the device answered; the reading stays old and the
  // driver's counters say why), so a bad frame does not make the cycle wait for the deadline.
  // Heartbeats, EMCYs and mission frames never count as an answer: they are not sent per SYNC,
  // so a node that only sends its heartbeat has not answered.
  FrameStatus handle(const CanFrame& frame) noexcept;

  /// The devices a cycle waits for and reports missing (default: every one). A device the vehicle
  /// does not have (the speed log without safety.speed_log.fitted) must not hold every cycle to
  /// its deadline nor count as a missed frame in every one.
  void expect(std::uint32_t devices) noexcept { expected_ = devices & kAllDevices; }
  [[nodiscard]] static constexpr std::uint32_t bit(Device d) noexcept { return 1U << static_cast<unsigned>(d); }

  [[nodiscard]] bool cycle_complete() const noexcept { return (arrived_ & expected_) == expected_; }
  /// The SIL harness said it sent everything for the SYNC with this counter (lockstep only).
  [[nodiscard]] bool marker_closes(std::uint8_t sync_counter) const noexcept { return marker_ == sync_counter; }
  [[nodiscard]] std::uint32_t missing_this_cycle() const noexcept { return expected_ & ~arrived_; }
  [[nodiscard]] std::uint32_t unknown_frames() const noexcept { return unknown_frames_; }

  PressureSensorDriver pressure{};
  AttitudeSensorDriver attitude{};
  SternPlaneServoDriver stern_servo{};
  ThrusterDriver thruster{};
  DownEchoSounderDriver echo_down{};
  AheadEchoSounderDriver echo_ahead{};
  SpeedLogDriver speed_log{};
  MissionLinkDriver mission{};
  NodeMonitor nodes{};
  SyncProducer sync{};
  AutopilotHealthSender health{};
  AutopilotEmergencySender emergency{};

 private:
  void mark(Device d) noexcept { arrived_ |= 1U << static_cast<unsigned>(d); }

  std::uint32_t arrived_{0};
  std::uint32_t expected_{kAllDevices};
  std::optional<std::uint8_t> marker_{};
  std::uint32_t unknown_frames_{0};
};

}  // namespace divepilot::hal::drivers
