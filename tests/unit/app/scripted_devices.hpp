#pragma once
// The device side of the bus for app tests, as divepilot-sim will be: answers each SYNC with the
// sensor frames (values set by the test), and decodes every command, status, health and EMCY
// frame with the HAL's device-side receivers, exactly as the real servo, thruster and mission
// computer would. The mission computer can stream a mode request every cycle (send_mode) or send
// one request frame once (request()); the nodes can send heartbeats and EMCYs.

#include <array>
#include <cstdint>

#include "divepilot/hal/can_port.hpp"
#include "divepilot/hal/device_data.hpp"
#include "divepilot/hal/drivers/attitude_sensor.hpp"
#include "divepilot/hal/drivers/autopilot_devices.hpp"
#include "divepilot/hal/drivers/autopilot_reports.hpp"
#include "divepilot/hal/drivers/echo_sounder.hpp"
#include "divepilot/hal/drivers/mission_link.hpp"
#include "divepilot/hal/drivers/node_monitor.hpp"
#include "divepilot/hal/drivers/pressure_sensor.hpp"
#include "divepilot/hal/drivers/speed_log.hpp"
#include "divepilot/hal/drivers/stern_plane_servo.hpp"
#include "divepilot/hal/drivers/sync_producer.hpp"
#include "divepilot/hal/drivers/thruster.hpp"

namespace divepilot::test {

struct ScriptedDevices {
  // What the devices report (the test sets these).
  hal::PressureReading pressure{{}, 101'325.0 + 1025.0 * 9.80665 * 12.0, 11.5, 0};
  hal::AttitudeReading attitude{{}, 0.0125, -0.05, 0.002, 0};
  hal::SternServoFeedback servo{{}, 0.031, 1.25, 0};
  bool servo_follows_command{true};
  hal::ThrusterFeedback thruster{{}, 1180.0, 7.5, 0};
  hal::EchoSounderReading echo_down{{}, 18.5, 90.0, 0};
  hal::EchoSounderReading echo_ahead{{}, 19.25, 85.0, 0};
  hal::SpeedLogReading speed_log{{}, 1.25, 0};
  // Which of them answer (bit per AutopilotDevices::Device).
  static constexpr std::uint32_t kAllDevices = hal::drivers::AutopilotDevices::kAllDevices;
  std::uint32_t answering{kAllDevices};
  // Mission computer: sent with the sensor frames when set.
  bool send_setpoint{false};
  hal::MissionSetpoints setpoint{{}, 15.0, 10.0, 1.5};
  bool send_mode{false};
  hal::MissionModeRequest mode{{}, hal::ModeRequestCode::kDepth, 0.0};
  // A streaming mission computer that arms first: for the first arm_syncs SYNCs the stream asks
  // for arm (from IDLE -> ARMED; in ARMED a no-op), then for `mode`. Under the mode manager a
  // mission mode is refused (not_armed) until the vehicle is armed.
  std::uint32_t arm_syncs{0};
  // One request frame with the next SYNC answer (then nothing), as an operator's command.
  bool one_shot_pending{false};
  hal::MissionModeRequest one_shot{{}, hal::ModeRequestCode::kNone, 0.0};
  // Heartbeats (CiA 301, 1 Hz): with the first SYNC answer and every 50th after it (50 Hz
  // cycle), every node whose device answers (slot i = Device i; slot 7, the mission computer,
  // while mission_heartbeat) sends one in `heartbeat_state`, as the simulator's nodes do, so the
  // core's heartbeat monitors see a healthy network. A device left out of `answering` falls
  // silent on both. extra_heartbeats: one more heartbeat per set slot bit with the next answer.
  bool node_heartbeats{true};
  bool mission_heartbeat{true};
  std::uint32_t heartbeat_every{50};
  hal::drivers::NmtState heartbeat_state{hal::drivers::NmtState::kOperational};
  std::uint32_t extra_heartbeats{0};
  std::uint32_t heartbeats_sent{0};
  // One EMCY from a watched node with the next SYNC answer.
  bool emcy_pending{false};
  std::size_t emcy_slot{0};
  std::uint16_t emcy_code{0};

  hal::drivers::PressureSensorDevice pressure_tx;
  hal::drivers::AttitudeSensorDevice attitude_tx;
  hal::drivers::SternPlaneServoDevice servo_tx;
  hal::drivers::ThrusterDevice thruster_tx;
  hal::drivers::DownEchoSounderDevice echo_down_tx;
  hal::drivers::AheadEchoSounderDevice echo_ahead_tx;
  hal::drivers::SpeedLogDevice speed_log_tx;
  hal::drivers::MissionSetpointSender setpoint_tx;
  hal::drivers::MissionModeSender mode_tx;

  hal::drivers::SternPlaneServoCommandReceiver servo_commands;
  hal::drivers::ThrusterCommandReceiver thruster_commands;
  hal::drivers::AutopilotStatusReceiver status;
  hal::drivers::AutopilotHealthReceiver health;
  hal::drivers::AutopilotEmergencyReceiver emergency;

  std::uint32_t syncs{0};
  std::uint32_t servo_frames{0};
  std::uint32_t thruster_frames{0};
  std::uint32_t status_frames{0};
  std::uint32_t health_frames{0};
  std::uint32_t health_after_status{0};  // health frames that came right after a status frame
  std::uint32_t previous_id{0xFFFF'FFFFU};
  std::uint32_t emcy_frames{0};
  std::uint32_t emcy_resets{0};
  std::array<hal::AutopilotEmergency, 64> emcy_log{};  // the first 64 EMCYs, in order
  std::uint32_t heartbeats{0};
  std::uint8_t last_heartbeat_state{0xFF};
  std::uint32_t other_frames{0};

  template <typename Sender, typename Value>
  static void put(hal::CanPort& port, Sender& tx, const Value& v) noexcept {
    hal::CanFrame f{};
    if (tx.encode(v, f).ok()) (void)port.send(f);
  }

  // Set points and mode requests go out before the sensor frames: the cycle stops collecting once
  // every sensor has answered, so frames sent after the last sensor frame land in this cycle or
  // the next depending on scheduling, and two lockstep runs would not log the same bits.
  void request(hal::ModeRequestCode code, double pitch_rad = 0.0) noexcept {
    one_shot = {{}, code, pitch_rad};
    one_shot_pending = true;
  }

  void answer_sync(hal::CanPort& port) noexcept {
    ++syncs;
    if (send_setpoint) put(port, setpoint_tx, setpoint);
    if (send_mode) {
      put(port, mode_tx, syncs <= arm_syncs ? hal::MissionModeRequest{{}, hal::ModeRequestCode::kArm, 0.0} : mode);
    }
    if (one_shot_pending) {
      put(port, mode_tx, one_shot);
      one_shot_pending = false;
    }
    std::uint32_t beating = extra_heartbeats;
    extra_heartbeats = 0;
    if (node_heartbeats && heartbeat_every > 0U && (syncs - 1U) % heartbeat_every == 0U) {
      beating |= (answering & kAllDevices) | (mission_heartbeat ? 0x80U : 0U);
    }
    for (std::size_t i = 0; i < hal::drivers::NodeMonitor::kNodeCount; ++i) {
      if ((beating & (1U << i)) != 0U) {
        (void)port.send(hal::drivers::heartbeat_frame(hal::drivers::NodeMonitor::kWatched[i], heartbeat_state));
        ++heartbeats_sent;
      }
    }
    if (emcy_pending) {
      hal::CanFrame f{};
      f.id = hal::drivers::NodeMonitor::emcy_message(emcy_slot).cob_id();
      f.dlc = 8;
      f.data[0] = static_cast<std::uint8_t>(emcy_code & 0xFFU);
      f.data[1] = static_cast<std::uint8_t>(emcy_code >> 8U);
      f.data[2] = emcy_code != 0U ? 0x01 : 0x00;
      (void)port.send(f);
      emcy_pending = false;
    }
    if ((answering & 0x01U) != 0U) put(port, pressure_tx, pressure);
    if ((answering & 0x02U) != 0U) put(port, attitude_tx, attitude);
    if ((answering & 0x04U) != 0U) put(port, servo_tx, servo);
    if ((answering & 0x08U) != 0U) put(port, thruster_tx, thruster);
    if ((answering & 0x10U) != 0U) put(port, echo_down_tx, echo_down);
    if ((answering & 0x20U) != 0U) put(port, echo_ahead_tx, echo_ahead);
    if ((answering & 0x40U) != 0U) put(port, speed_log_tx, speed_log);
  }

  /// Reads everything queued on `port`; answers each SYNC at once.
  void service(hal::CanPort& port) noexcept {
    hal::CanFrame in{};
    while (port.receive(in, hal::Nanoseconds{0}) == hal::ReceiveStatus::kFrame) handle(port, in);
  }

  /// One frame from the autopilot: SYNC is answered at once, everything else is counted.
  void handle(hal::CanPort& port, const hal::CanFrame& in) noexcept {
    if (hal::drivers::sync_counter(in)) {
      answer_sync(port);
    } else if (servo_commands.handle(in) != hal::drivers::FrameStatus::kNotMine) {
      ++servo_frames;
      // An ideal servo: the next feedback reports the commanded angle, so the autopilot's
      // jammed/slow-plane monitors see a healthy fin.
      if (servo_follows_command) servo.angle_rad = servo_commands.latest().angle_rad;
    } else if (thruster_commands.handle(in) != hal::drivers::FrameStatus::kNotMine) {
      ++thruster_frames;
    } else if (status.handle(in) != hal::drivers::FrameStatus::kNotMine) {
      ++status_frames;
    } else if (health.handle(in) != hal::drivers::FrameStatus::kNotMine) {
      ++health_frames;
      if (previous_id == hal::can::kAutopilotStatus.cob_id()) ++health_after_status;
    } else if (emergency.handle(in) != hal::drivers::FrameStatus::kNotMine) {
      if (emcy_frames < emcy_log.size()) emcy_log[emcy_frames] = emergency.latest();
      ++emcy_frames;
      if (emergency.latest().error_code == 0U) ++emcy_resets;
    } else if (in.id == 0x701U && in.dlc == 1U) {
      ++heartbeats;
      last_heartbeat_state = in.data[0];
    } else {
      ++other_frames;
    }
    previous_id = in.id;
  }
};

}  // namespace divepilot::test
