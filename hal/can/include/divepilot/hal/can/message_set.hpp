#pragma once

// THE divepilot CAN message set: the single source of truth from which the codecs, the drivers'
// range checks, the DBC export (tools/can/divepilot.dbc) and the bus-load budget are all derived.
// Classic CAN 2.0A, 11-bit COB-IDs from the CANopen predefined connection set, little-endian signals.
// Editing this file changes the DBC: run `divepilot-dbc --out tools/can/divepilot.dbc`.

#include <array>
#include <cstdint>

#include "divepilot/hal/can/message_definition.hpp"
#include "divepilot/hal/can/nodes.hpp"

namespace divepilot::hal::can {

namespace detail {
inline constexpr std::uint32_t kAllDevices =
    node_bit(Node::kPressureSensor) | node_bit(Node::kAttitudeSensor) | node_bit(Node::kSternServo) |
    node_bit(Node::kThruster) | node_bit(Node::kEchoSounderDown) | node_bit(Node::kEchoSounderAhead) |
    node_bit(Node::kSpeedLog) | node_bit(Node::kMissionComputer);
inline constexpr std::uint32_t kSyncConsumers = kAllDevices & ~node_bit(Node::kMissionComputer);
// Bit 0 of every device status byte: the device itself says this measurement is not valid.
}  // namespace detail

// Device status byte, common to every sensor and actuator feedback frame.
inline constexpr std::uint8_t kStatusInvalid = 0x01;   // the measurement must not be used
inline constexpr std::uint8_t kStatusDegraded = 0x02;  // usable, but the device reports a problem

// AUTOPILOT_STATUS.mode uses hal::AutopilotMode's numbering, MISSION_MODE.mode_request hal::ModeRequestCode's.

// ---- network management ----------------------------------------------------------------------
inline constexpr std::array<SignalDefinition, 2> kNmtSignals{{
    {"command", 0, 8, false, 1, 0, 0, 255, "", SignalRole::kData, "CiA 301: 1 start, 2 stop, 128 pre-op, 129 reset node, 130 reset comm"},
    {"target_node", 8, 8, false, 1, 0, 0, 127, "", SignalRole::kData, "0 = all nodes"},
}};
inline constexpr std::array<ValueName, 5> kNmtValues{{
    {"command", 1, "start"}, {"command", 2, "stop"}, {"command", 128, "pre_operational"},
    {"command", 129, "reset_node"}, {"command", 130, "reset_communication"},
}};
inline constexpr MessageDefinition kNmt{
    "NMT", FunctionCode::kNmt, 0, node_index(Node::kAutopilot), detail::kAllDevices, 2, kOnEvent,
    kNmtSignals, "Network management from the autopilot (NMT master)", kNmtValues};

// SYNC carries the CiA 301 counter (1..240, then back to 1) so devices and logs can tell which cycle a
// frame answers; the SIL answers each SYNC with that cycle's sensor frames.
inline constexpr std::array<SignalDefinition, 1> kSyncSignals{{
    {"counter", 0, 8, false, 1, 0, 1, 240, "", SignalRole::kData, "CiA 301 SYNC counter, 1..240 wrapping to 1"},
}};
inline constexpr MessageDefinition kSync{
    "SYNC", FunctionCode::kSync, 0, node_index(Node::kAutopilot), detail::kSyncConsumers, 1, kEveryCycle,
    kSyncSignals, "Cycle start, produced by the autopilot"};

// ---- autopilot -------------------------------------------------------------------------------
// AUTOPILOT_STATUS.faults is a SUMMARY: one bit per group of the 32 faults of
// firmware/cycle/fault_id.hpp (a bit is set while any fault of its group is active), so a
// listener that reads only the status frame still knows which part of the vehicle is in trouble;
// AUTOPILOT_HEALTH carries every fault. The app maps fault -> group (firmware/app/fault_summary.hpp).
//   bit 0 depth       depth_stale, depth_frame_errors, depth_out_of_range, depth_jump, depth_stuck
//   bit 1 attitude    attitude_stale, attitude_frame_errors, attitude_jump, attitude_stuck
//   bit 2 servo       servo_stale, servo_jammed, servo_slow
//   bit 3 thruster    thruster_stale, thruster_lost, speed_invalid (the speed it gives)
//   bit 4 altitude    altitude_invalid
//   bit 5 mission     mission_silent (the mission computer's set points / requests)
//   bit 6 network     *_node_silent (heartbeat timeouts), node_not_operational
//   bit 7 bus         bus_off, bus_error_passive
//   bit 8 timing      overruns
//   bit 9 envelope    max_depth, min_altitude, setpoint_clipped
//   bit 10 command    command_not_finite
//   bit 11 emergency  device_emergency (a device sent a non-zero EMCY)
enum class StatusFaultGroup : std::uint8_t {
  kDepth, kAttitude, kServo, kThruster, kAltitude, kMission, kNetwork, kBus, kTiming, kEnvelope, kCommand, kEmergency, kCount
};
static_assert(static_cast<unsigned>(StatusFaultGroup::kCount) == 12, "AUTOPILOT_STATUS.faults has 12 bits");

inline constexpr std::array<SignalDefinition, 6> kAutopilotStatusSignals{{
    {"mode", 0, 4, false, 1, 0, 0, 7, "", SignalRole::kData, "Active mode"},
    {"faults", 4, 12, false, 1, 0, 0, 4095, "", SignalRole::kData,
     "Fault groups: bit0 depth, 1 attitude, 2 servo, 3 thruster/speed, 4 altitude, 5 mission link, 6 network (heartbeats/NMT), 7 bus, "
     "8 timing, 9 envelope, 10 command, 11 device emergency"},
    {"cycle_counter", 16, 8, false, 1, 0, 0, 255, "", SignalRole::kData, "Low byte of the cycle counter"},
    {"depth", 24, 16, false, 0.01, 0, 0, 655.35, "m", SignalRole::kData, "Estimated depth, positive down"},
    {"pitch", 40, 16, true, 0.0001, 0, -3.1416, 3.1416, "rad", SignalRole::kData, "Estimated pitch, nose up positive"},
    {"altitude", 56, 8, false, 0.5, 0, 0, 127.5, "m", SignalRole::kData, "Estimated altitude over the seabed"},
}};
inline constexpr std::array<ValueName, 8> kModeValues{{
    {"mode", 0, "boot"}, {"mode", 1, "idle"}, {"mode", 2, "armed"}, {"mode", 3, "depth"},
    {"mode", 4, "altitude"}, {"mode", 5, "pitch"}, {"mode", 6, "surface"}, {"mode", 7, "abort"},
}};
inline constexpr MessageDefinition kAutopilotStatus{
    "AUTOPILOT_STATUS", FunctionCode::kTpdo1, node_id(Node::kAutopilot), node_index(Node::kAutopilot),
    node_bit(Node::kMissionComputer), 8, kEveryCycle, kAutopilotStatusSignals,
    "Autopilot status, sent after the commands every cycle", kModeValues};

// AUTOPILOT_HEALTH (TPDO2 of the autopilot), every cycle after AUTOPILOT_STATUS: the whole fault
// set and the latest transition and rejection, so a monitor that missed the one cycle in which
// they happened still reads why. 64 bits, all used:
//   0..31   faults            FaultSet: bit n = FaultId n (firmware/cycle/fault_id.hpp)
//   32      degraded          running on a reduced configuration
//   33..36  cause             TransitionCause of the LAST mode change (sticky)
//   37..40  rejected          RejectReason of the last refused request (sticky until a request is accepted)
//   41..48  mission_leg       1-based leg of the configured mission, 0 none
//   49..55  cause_fault       FaultId behind the last change when cause = fault; 127 none
//   56..59  rejected_request  the ModeRequest that was refused
//   60..63  previous_mode     the mode before the last change
inline constexpr std::uint8_t kNoCauseFault = 127;
inline constexpr std::array<SignalDefinition, 8> kAutopilotHealthSignals{{
    {"faults", 0, 32, false, 1, 0, 0, 4294967295.0, "", SignalRole::kData, "Active faults, bit n = FaultId n (firmware/cycle/fault_id.hpp)"},
    {"degraded", 32, 1, false, 1, 0, 0, 1, "", SignalRole::kData, "Running on a reduced configuration"},
    {"cause", 33, 4, false, 1, 0, 0, 15, "", SignalRole::kData, "Cause of the last mode change (TransitionCause)"},
    {"rejected", 37, 4, false, 1, 0, 0, 15, "", SignalRole::kData, "Reason the last mode request was refused (RejectReason)"},
    {"mission_leg", 41, 8, false, 1, 0, 0, 255, "", SignalRole::kData, "1-based leg of the configured mission; 0 none"},
    {"cause_fault", 49, 7, false, 1, 0, 0, 127, "", SignalRole::kData, "FaultId of the last change when cause = fault; 127 none"},
    {"rejected_request", 56, 4, false, 1, 0, 0, 15, "", SignalRole::kData, "The refused mode request (hal::ModeRequestCode)"},
    {"previous_mode", 60, 4, false, 1, 0, 0, 7, "", SignalRole::kData, "Mode before the last change"},
}};
inline constexpr std::array<ValueName, 33> kAutopilotHealthValues{{
    {"cause", 0, "none"}, {"cause", 1, "boot_complete"}, {"cause", 2, "request"}, {"cause", 3, "mission_leg"},
    {"cause", 4, "mission_end"}, {"cause", 5, "fault"}, {"cause", 6, "mission_silent"}, {"cause", 7, "surfaced"},
    {"rejected", 0, "none"}, {"rejected", 1, "unknown_request"}, {"rejected", 2, "not_armed"},
    {"rejected", 3, "illegal_transition"}, {"rejected", 4, "fault_active"}, {"rejected", 5, "abort_latched"},
    {"rejected", 6, "no_mission"}, {"rejected", 7, "no_altitude"},
    {"rejected_request", 0, "none"}, {"rejected_request", 1, "disarm"}, {"rejected_request", 2, "arm"},
    {"rejected_request", 3, "depth"}, {"rejected_request", 4, "altitude"}, {"rejected_request", 5, "pitch"},
    {"rejected_request", 6, "surface"}, {"rejected_request", 7, "abort"}, {"rejected_request", 8, "start_mission"},
    {"previous_mode", 0, "boot"}, {"previous_mode", 1, "idle"}, {"previous_mode", 2, "armed"}, {"previous_mode", 3, "depth"},
    {"previous_mode", 4, "altitude"}, {"previous_mode", 5, "pitch"}, {"previous_mode", 6, "surface"},
    {"previous_mode", 7, "abort"},
}};
inline constexpr MessageDefinition kAutopilotHealth{
    "AUTOPILOT_HEALTH", FunctionCode::kTpdo2, node_id(Node::kAutopilot), node_index(Node::kAutopilot),
    node_bit(Node::kMissionComputer), 8, kEveryCycle, kAutopilotHealthSignals,
    "Autopilot health: every fault, the last transition and the last rejection; every cycle after the status",
    kAutopilotHealthValues};

// ---- sensors (TPDO1, answer every SYNC) --------------------------------------------------------
inline constexpr std::array<SignalDefinition, 3> kPressureSignals{{
    {"pressure", 0, 32, false, 1, 0, 0, 20'000'000, "Pa", SignalRole::kData, "Absolute pressure (about 2000 m of sea water)"},
    {"temperature", 32, 16, true, 0.01, 0, -5, 45, "degC", SignalRole::kData, "Water temperature at the sensor"},
    {"status", 48, 8, false, 1, 0, 0, 255, "", SignalRole::kData, "bit0 invalid, bit1 degraded"},
}};
inline constexpr MessageDefinition kPressure{
    "PRESSURE", FunctionCode::kTpdo1, node_id(Node::kPressureSensor), node_index(Node::kPressureSensor),
    node_bit(Node::kAutopilot), 7, kEveryCycle, kPressureSignals, "Pressure (depth) sensor"};

inline constexpr std::array<SignalDefinition, 4> kAttitudeSignals{{
    {"pitch_rate", 0, 16, true, 0.0001, 0, -3, 3, "rad/s", SignalRole::kData, "q, nose up positive"},
    {"pitch", 16, 16, true, 0.0001, 0, -3.1416, 3.1416, "rad", SignalRole::kData, "theta, nose up positive"},
    {"roll_rate", 32, 16, true, 0.0001, 0, -3, 3, "rad/s", SignalRole::kData, "p, starboard down positive"},
    {"status", 48, 8, false, 1, 0, 0, 255, "", SignalRole::kData, "bit0 invalid, bit1 degraded"},
}};
inline constexpr MessageDefinition kAttitude{
    "ATTITUDE", FunctionCode::kTpdo1, node_id(Node::kAttitudeSensor), node_index(Node::kAttitudeSensor),
    node_bit(Node::kAutopilot), 7, kEveryCycle, kAttitudeSignals, "Pitch gyro / attitude sensor"};

// The two echo sounders: ECHO_SOUNDER_DOWN (node 0x30, COB-ID 0x1B0) looks straight down in the
// body, so its range is the altitude (1/cos(pitch) longer over a flat seabed when pitched);
// ECHO_SOUNDER_AHEAD (node 0x31, COB-ID 0x1B1) is tilted forward of body-down by its beam angle
// (the autopilot's sensors.echo_ahead.beam_angle_deg) and sees the seabed ahead. Until issue 16
// they were named ECHO_SOUNDER_FWD (0x30) and ECHO_SOUNDER_AFT (0x31), the wrong way round:
// measured, 0x30 carries the down beam. The names changed; the ids and the bytes on the wire (what
// the fitted sounders send) did not.
inline constexpr std::array<SignalDefinition, 3> kEchoSounderSignals{{
    {"range", 0, 16, false, 0.01, 0, 0, 200, "m", SignalRole::kData, "Range to the seabed along the beam"},
    {"quality", 16, 8, false, 1, 0, 0, 100, "%", SignalRole::kData, "Return quality; 0 = no bottom lock"},
    {"status", 24, 8, false, 1, 0, 0, 255, "", SignalRole::kData, "bit0 invalid, bit1 degraded"},
}};
inline constexpr MessageDefinition kEchoSounderDown{
    "ECHO_SOUNDER_DOWN", FunctionCode::kTpdo1, node_id(Node::kEchoSounderDown),
    node_index(Node::kEchoSounderDown), node_bit(Node::kAutopilot), 4, kEveryCycle, kEchoSounderSignals,
    "Downward echo sounder: straight-down beam (altitude under the vehicle)"};
inline constexpr MessageDefinition kEchoSounderAhead{
    "ECHO_SOUNDER_AHEAD", FunctionCode::kTpdo1, node_id(Node::kEchoSounderAhead),
    node_index(Node::kEchoSounderAhead), node_bit(Node::kAutopilot), 4, kEveryCycle, kEchoSounderSignals,
    "Forward-looking echo sounder: beam tilted ahead of body-down by its beam angle (seabed ahead)"};

// A speed log (DVL water track, electromagnetic or paddle-wheel log): the vehicle's forward
// speed through the water, which guidance and the speed-dependent terms need and the shaft rpm
// only estimates (it does not see a fouled hull, a changed trim or a current-induced drag change).
inline constexpr std::array<SignalDefinition, 2> kSpeedLogSignals{{
    {"speed", 0, 16, true, 0.001, 0, -10, 10, "m/s", SignalRole::kData, "Forward speed through the water (surge relative to the water)"},
    {"status", 16, 8, false, 1, 0, 0, 255, "", SignalRole::kData, "bit0 invalid, bit1 degraded"},
}};
inline constexpr MessageDefinition kSpeedLog{
    "SPEED_LOG", FunctionCode::kTpdo1, node_id(Node::kSpeedLog), node_index(Node::kSpeedLog),
    node_bit(Node::kAutopilot), 3, kEveryCycle, kSpeedLogSignals, "Speed log (speed through the water)"};

// ---- actuators: feedback (TPDO1 of the device) and commands (RPDO1 of the device) -------------
inline constexpr std::array<SignalDefinition, 3> kSternServoStatusSignals{{
    {"angle", 0, 16, true, 0.0001, 0, -0.6, 0.6, "rad", SignalRole::kData, "Measured stern-plane angle, trailing edge down positive"},
    {"current", 16, 16, false, 0.001, 0, 0, 20, "A", SignalRole::kData, "Motor current"},
    {"status", 32, 8, false, 1, 0, 0, 255, "", SignalRole::kData, "bit0 invalid, bit1 degraded"},
}};
inline constexpr MessageDefinition kSternServoStatus{
    "STERN_SERVO_STATUS", FunctionCode::kTpdo1, node_id(Node::kSternServo), node_index(Node::kSternServo),
    node_bit(Node::kAutopilot), 5, kEveryCycle, kSternServoStatusSignals, "Stern-plane servo feedback"};

inline constexpr std::array<SignalDefinition, 3> kSternServoCommandSignals{{
    {"angle_command", 0, 16, true, 0.0001, 0, -0.6, 0.6, "rad", SignalRole::kData, "Commanded stern-plane angle"},
    {"alive_counter", 16, 4, false, 1, 0, 0, 15, "", SignalRole::kAliveCounter, "+1 per frame, mod 16"},
    {"crc", 24, 8, false, 1, 0, 0, 255, "", SignalRole::kCrc, "CRC-8 SAE J1850 over COB-ID (LE, 2 bytes) + bytes 0..dlc-2"},
}};
inline constexpr MessageDefinition kSternServoCommand{
    "STERN_SERVO_COMMAND", FunctionCode::kRpdo1, node_id(Node::kSternServo), node_index(Node::kAutopilot),
    node_bit(Node::kSternServo), 4, kEveryCycle, kSternServoCommandSignals, "Stern-plane angle command"};

inline constexpr std::array<SignalDefinition, 3> kThrusterStatusSignals{{
    {"speed", 0, 16, true, 1, 0, -3000, 3000, "rpm", SignalRole::kData, "Measured shaft speed"},
    {"current", 16, 16, false, 0.01, 0, 0, 100, "A", SignalRole::kData, "Motor current"},
    {"status", 32, 8, false, 1, 0, 0, 255, "", SignalRole::kData, "bit0 invalid, bit1 degraded"},
}};
inline constexpr MessageDefinition kThrusterStatus{
    "THRUSTER_STATUS", FunctionCode::kTpdo1, node_id(Node::kThruster), node_index(Node::kThruster),
    node_bit(Node::kAutopilot), 5, kEveryCycle, kThrusterStatusSignals, "Thruster feedback"};

inline constexpr std::array<SignalDefinition, 3> kThrusterCommandSignals{{
    {"speed_command", 0, 16, true, 1, 0, -3000, 3000, "rpm", SignalRole::kData, "Commanded shaft speed"},
    {"alive_counter", 16, 4, false, 1, 0, 0, 15, "", SignalRole::kAliveCounter, "+1 per frame, mod 16"},
    {"crc", 24, 8, false, 1, 0, 0, 255, "", SignalRole::kCrc, "CRC-8 SAE J1850 over COB-ID (LE, 2 bytes) + bytes 0..dlc-2"},
}};
inline constexpr MessageDefinition kThrusterCommand{
    "THRUSTER_COMMAND", FunctionCode::kRpdo1, node_id(Node::kThruster), node_index(Node::kAutopilot),
    node_bit(Node::kThruster), 4, kEveryCycle, kThrusterCommandSignals, "Thruster speed command"};

// ---- mission computer -> autopilot (RPDO1/RPDO2 of the autopilot) -------------------------------
inline constexpr std::array<SignalDefinition, 5> kMissionSetpointSignals{{
    {"depth_setpoint", 0, 16, false, 0.01, 0, 0, 655.35, "m", SignalRole::kData, "Depth set point, positive down"},
    {"altitude_setpoint", 16, 16, false, 0.01, 0, 0, 200, "m", SignalRole::kData, "Altitude set point over the seabed"},
    {"speed_setpoint", 32, 8, false, 0.02, 0, 0, 5, "m/s", SignalRole::kData, "Forward speed set point"},
    {"alive_counter", 40, 4, false, 1, 0, 0, 15, "", SignalRole::kAliveCounter, "+1 per frame, mod 16"},
    {"crc", 48, 8, false, 1, 0, 0, 255, "", SignalRole::kCrc, "CRC-8 SAE J1850 over COB-ID (LE, 2 bytes) + bytes 0..dlc-2"},
}};
inline constexpr MessageDefinition kMissionSetpoint{
    "MISSION_SETPOINT", FunctionCode::kRpdo1, node_id(Node::kAutopilot), node_index(Node::kMissionComputer),
    node_bit(Node::kAutopilot), 7, fixed_hz(10), kMissionSetpointSignals, "Set points from the mission computer"};

inline constexpr std::array<SignalDefinition, 4> kMissionModeSignals{{
    {"mode_request", 0, 4, false, 1, 0, 0, 8, "", SignalRole::kData, "Requested mode change (hal::ModeRequestCode)"},
    {"pitch_setpoint", 8, 16, true, 0.0001, 0, -0.7, 0.7, "rad", SignalRole::kData, "Pitch set point for pitch mode"},
    {"alive_counter", 24, 4, false, 1, 0, 0, 15, "", SignalRole::kAliveCounter, "+1 per frame, mod 16"},
    {"crc", 32, 8, false, 1, 0, 0, 255, "", SignalRole::kCrc, "CRC-8 SAE J1850 over COB-ID (LE, 2 bytes) + bytes 0..dlc-2"},
}};
inline constexpr std::array<ValueName, 9> kModeRequestValues{{
    {"mode_request", 0, "none"}, {"mode_request", 1, "disarm"}, {"mode_request", 2, "arm"},
    {"mode_request", 3, "depth"}, {"mode_request", 4, "altitude"}, {"mode_request", 5, "pitch"},
    {"mode_request", 6, "surface"}, {"mode_request", 7, "abort"}, {"mode_request", 8, "start_mission"},
}};
inline constexpr MessageDefinition kMissionMode{
    "MISSION_MODE", FunctionCode::kRpdo2, node_id(Node::kAutopilot), node_index(Node::kMissionComputer),
    node_bit(Node::kAutopilot), 5, fixed_hz(10), kMissionModeSignals, "Mode request from the mission computer",
    kModeRequestValues};

// ---- every node: heartbeat (1 Hz) and emergency (on event) ---------------------------------------
inline constexpr std::array<SignalDefinition, 1> kHeartbeatSignals{{
    {"nmt_state", 0, 8, false, 1, 0, 0, 127, "", SignalRole::kData, "CiA 301 NMT state"},
}};
inline constexpr std::array<ValueName, 4> kHeartbeatValues{{
    {"nmt_state", 0, "boot_up"}, {"nmt_state", 4, "stopped"}, {"nmt_state", 5, "operational"},
    {"nmt_state", 127, "pre_operational"},
}};
inline constexpr std::array<SignalDefinition, 3> kEmcySignals{{
    {"error_code", 0, 16, false, 1, 0, 0, 65535, "", SignalRole::kData, "CiA 301 emergency error code (0 = reset)"},
    {"error_register", 16, 8, false, 1, 0, 0, 255, "", SignalRole::kData, "CiA 301 object 0x1001"},
    {"vendor_data", 24, 40, false, 1, 0, 0, 1099511627775.0, "", SignalRole::kData, "Device specific"},
}};
// The autopilot's own EMCY: one per raised fault, the CiA 301 code of firmware/cycle/fault_id.hpp,
// and the vendor bytes split into the fault id (byte 3) and how often it was raised (byte 4,
// saturating at 255); an error reset (code 0) when the last fault cleared. Bytes 5..7 are 0.
inline constexpr std::uint8_t kErrorRegisterGeneric = 0x01;        // CiA 301 0x1001 bit 0: any error
inline constexpr std::uint8_t kErrorRegisterCommunication = 0x10;  // bit 4: communication (0x81xx/0x82xx codes)
inline constexpr std::uint8_t kErrorRegisterManufacturer = 0x80;   // bit 7: manufacturer specific (0xFFxx: envelope)
inline constexpr std::array<SignalDefinition, 4> kAutopilotEmcySignals{{
    {"error_code", 0, 16, false, 1, 0, 0, 65535, "", SignalRole::kData, "CiA 301 emergency error code (0 = reset)"},
    {"error_register", 16, 8, false, 1, 0, 0, 255, "", SignalRole::kData,
     "CiA 301 object 0x1001 of the active faults: bit0 generic, bit4 communication, bit7 manufacturer (envelope)"},
    {"fault_id", 24, 8, false, 1, 0, 0, 255, "", SignalRole::kData, "FaultId (firmware/cycle/fault_id.hpp); 255 with the error reset"},
    {"times_raised", 32, 8, false, 1, 0, 0, 255, "", SignalRole::kData, "How often this fault was raised so far (saturates at 255)"},
}};

namespace detail {
constexpr std::uint32_t heartbeat_receivers(Node n) {
  return n == Node::kAutopilot ? node_bit(Node::kMissionComputer) : node_bit(Node::kAutopilot);
}
constexpr MessageDefinition heartbeat(std::string_view name, Node n) {
  return {name, FunctionCode::kHeartbeat, node_id(n), node_index(n), heartbeat_receivers(n), 1, fixed_hz(1),
          kHeartbeatSignals, "NMT heartbeat", kHeartbeatValues};
}
constexpr MessageDefinition emcy(std::string_view name, Node n) {
  if (n == Node::kAutopilot) {
    return {name, FunctionCode::kEmcy, node_id(n), node_index(n), heartbeat_receivers(n), 8, kOnEvent,
            kAutopilotEmcySignals, "Emergency of the autopilot: one per raised fault, error reset when all cleared"};
  }
  return {name, FunctionCode::kEmcy, node_id(n), node_index(n), heartbeat_receivers(n), 8, kOnEvent,
          kEmcySignals, "Emergency"};
}
}  // namespace detail

inline constexpr std::array<MessageDefinition, kNodes.size()> kHeartbeats{{
    detail::heartbeat("HEARTBEAT_AUTOPILOT", Node::kAutopilot),
    detail::heartbeat("HEARTBEAT_PRESSURE_SENSOR", Node::kPressureSensor),
    detail::heartbeat("HEARTBEAT_ATTITUDE_SENSOR", Node::kAttitudeSensor),
    detail::heartbeat("HEARTBEAT_STERN_SERVO", Node::kSternServo),
    detail::heartbeat("HEARTBEAT_THRUSTER", Node::kThruster),
    detail::heartbeat("HEARTBEAT_ECHO_SOUNDER_DOWN", Node::kEchoSounderDown),
    detail::heartbeat("HEARTBEAT_ECHO_SOUNDER_AHEAD", Node::kEchoSounderAhead),
    detail::heartbeat("HEARTBEAT_SPEED_LOG", Node::kSpeedLog),
    detail::heartbeat("HEARTBEAT_MISSION_COMPUTER", Node::kMissionComputer),
}};
inline constexpr std::array<MessageDefinition, kNodes.size()> kEmergencies{{
    detail::emcy("EMCY_AUTOPILOT", Node::kAutopilot),
    detail::emcy("EMCY_PRESSURE_SENSOR", Node::kPressureSensor),
    detail::emcy("EMCY_ATTITUDE_SENSOR", Node::kAttitudeSensor),
    detail::emcy("EMCY_STERN_SERVO", Node::kSternServo),
    detail::emcy("EMCY_THRUSTER", Node::kThruster),
    detail::emcy("EMCY_ECHO_SOUNDER_DOWN", Node::kEchoSounderDown),
    detail::emcy("EMCY_ECHO_SOUNDER_AHEAD", Node::kEchoSounderAhead),
    detail::emcy("EMCY_SPEED_LOG", Node::kSpeedLog),
    detail::emcy("EMCY_MISSION_COMPUTER", Node::kMissionComputer),
}};

// Every frame on the bus, grouped (management, autopilot out, sensors, commands, mission, heartbeats,
// emergencies); the DBC and the bus load iterate this.
inline constexpr std::array<const MessageDefinition*, 15 + 2 * kNodes.size()> kMessageSet{{
    &kNmt, &kSync, &kAutopilotStatus, &kAutopilotHealth, &kPressure, &kAttitude, &kSternServoStatus, &kThrusterStatus,
    &kEchoSounderDown, &kEchoSounderAhead, &kSpeedLog, &kMissionSetpoint, &kSternServoCommand, &kThrusterCommand,
    &kMissionMode,
    &kHeartbeats[0], &kHeartbeats[1], &kHeartbeats[2], &kHeartbeats[3],
    &kHeartbeats[4], &kHeartbeats[5], &kHeartbeats[6], &kHeartbeats[7], &kHeartbeats[8],
    &kEmergencies[0], &kEmergencies[1], &kEmergencies[2], &kEmergencies[3],
    &kEmergencies[4], &kEmergencies[5], &kEmergencies[6], &kEmergencies[7], &kEmergencies[8],
}};

[[nodiscard]] constexpr const MessageDefinition* find_message(std::uint32_t cob_id) noexcept {
  for (const auto* m : kMessageSet) {
    if (m->cob_id() == cob_id) return m;
  }
  return nullptr;
}

}  // namespace divepilot::hal::can
