#pragma once
// Every device node divepilot-sim plays, as seen from the bus: what they send (sensor frames per
// SYNC, mission frames at 10 Hz, heartbeats at 1 Hz, and the EMCY and junk frames of scheduled
// faults) and what they listen to (SYNC, the two actuator commands, AUTOPILOT_STATUS, the
// autopilot's heartbeat). Frames are made by hal's device-side senders, so counters and CRCs are
// the ones the autopilot checks; the scenario's bus-level faults (bus_faults.hpp) act on them
// here. How time advances (lockstep or wall clock) is the business of LockstepEmulator /
// RealtimeEmulator around it.

#include <array>
#include <cstdint>
#include <optional>

#include "devices/actuator_commands.hpp"
#include "devices/bus_faults.hpp"
#include "devices/device_readings.hpp"
#include "devices/emulated_devices.hpp"
#include "devices/mission_player.hpp"
#include "divepilot/hal/can_port.hpp"
#include "divepilot/hal/drivers/attitude_sensor.hpp"
#include "divepilot/hal/drivers/echo_sounder.hpp"
#include "divepilot/hal/drivers/mission_link.hpp"
#include "divepilot/hal/drivers/pressure_sensor.hpp"
#include "divepilot/hal/drivers/speed_log.hpp"
#include "physics/scenario.hpp"
#include "physics/simulation.hpp"

namespace divepilot::sil::devices {

struct BusCounters {
  std::uint64_t syncs{0};
  std::uint32_t sync_gaps{0};          // SYNC counter jumps: cycles of the autopilot we never saw
  std::uint64_t frames_sent{0};
  std::uint32_t send_failures{0};      // queue full / link down / encode refused
  std::uint64_t status_frames{0};      // AUTOPILOT_STATUS received valid
  std::uint32_t status_rejected{0};
  std::uint64_t other_frames{0};
};

enum class Incoming : std::uint8_t {
  kSync,              // a well-formed SYNC (counter in last_sync())
  kCommand,           // a plane or rpm command (valid or rejected; ActuatorCommands has it)
  kStatus,            // AUTOPILOT_STATUS
  kAutopilotStopped,  // the autopilot's heartbeat says "stopped": it will send no more SYNC
  kOther,
};

class BusDevices {
 public:
  static constexpr std::size_t kFilterCount = 5;

  BusDevices(const Scenario& scenario, DeviceSet devices);

  // What divepilot-sim's port must be opened with.
  [[nodiscard]] static std::array<hal::CanFilter, kFilterCount> filters() noexcept;

  // Re-reads the device values from the simulation (after construction and after every step) and
  // applies the faults acting at the simulation's time.
  void sample(const Simulation& sim) noexcept;

  // The 10 Hz mission frames, 1 Hz heartbeats and fault event frames (EMCY, flood) due at control
  // step `step` (time t_s), then the sensor frames. The periodic frames go FIRST: the autopilot
  // stops collecting once every sensor frame is in, so a frame queued behind them would be read
  // in the next cycle on one back end and in this one on another, and lockstep logs would differ.
  void send_step_frames(std::int64_t step, double t_s, hal::CanPort& port) noexcept;
  void send_periodic_frames(std::int64_t step, double t_s, hal::CanPort& port) noexcept;
  void send_sensor_frames(hal::CanPort& port) noexcept;

  Incoming handle(const hal::CanFrame& frame) noexcept;

  [[nodiscard]] ActuatorCommands& commands() noexcept { return commands_; }
  [[nodiscard]] const ActuatorCommands& commands() const noexcept { return commands_; }
  [[nodiscard]] const DeviceReadings& readings() const noexcept { return readings_; }
  // What the devices send this step: the readings after the value faults.
  [[nodiscard]] const DeviceValues& values() const noexcept { return values_; }
  [[nodiscard]] const BusFaults& faults() const noexcept { return faults_; }
  [[nodiscard]] const MissionPlayer& mission() const noexcept { return mission_; }
  [[nodiscard]] const BusCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] std::optional<std::uint8_t> last_sync() const noexcept { return last_sync_; }
  [[nodiscard]] bool has_status() const noexcept { return status_.has_value(); }
  [[nodiscard]] std::optional<hal::AutopilotMode> reported_mode() const noexcept;
  [[nodiscard]] const hal::AutopilotStatus& last_status() const noexcept { return status_.latest(); }
  [[nodiscard]] DeviceSet devices() const noexcept { return devices_; }
  [[nodiscard]] std::int64_t mission_every() const noexcept { return mission_every_; }
  [[nodiscard]] std::int64_t heartbeat_every() const noexcept { return heartbeat_every_; }

 private:
  void send(const hal::CanFrame& f, hal::CanPort& port) noexcept;
  // A data frame of device d: not at all while it is stopped, through the frame faults otherwise.
  template <typename Sender, typename Value>
  void device_frame(Device d, Sender& sender, const Value& v, hal::CanPort& port) noexcept;

  DeviceSet devices_;
  DeviceReadings readings_;
  BusFaults faults_;
  DeviceValues values_{};
  double period_s_;
  ActuatorCommands commands_;
  MissionPlayer mission_;
  std::int64_t mission_every_;
  std::int64_t heartbeat_every_;

  hal::drivers::PressureSensorDevice pressure_{};
  hal::drivers::AttitudeSensorDevice attitude_{};
  hal::drivers::SternPlaneServoDevice servo_{};
  hal::drivers::ThrusterDevice thruster_{};
  hal::drivers::DownEchoSounderDevice echo_down_{};
  hal::drivers::AheadEchoSounderDevice echo_ahead_{};
  hal::drivers::SpeedLogDevice speed_log_{};
  hal::drivers::MissionSetpointSender setpoint_{};
  hal::drivers::MissionModeSender mode_{};
  hal::drivers::AutopilotStatusReceiver status_{};

  std::optional<std::uint8_t> last_sync_{};
  BusCounters counters_{};
};

}  // namespace divepilot::sil::devices
