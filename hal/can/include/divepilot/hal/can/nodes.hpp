#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace divepilot::hal::can {

struct NodeDefinition {
  std::string_view name;  // DBC node name
  std::uint8_t id;        // CANopen node id (1..127)
};

// Index into kNodes; receivers masks in the message table use bit (1 << index).
enum class Node : std::uint8_t {
  kAutopilot,
  kPressureSensor,
  kAttitudeSensor,
  kSternServo,
  kThruster,
  kEchoSounderDown,
  kEchoSounderAhead,
  kSpeedLog,
  kMissionComputer,
};

// Node ids are grouped by kind (0x1x sensors, 0x2x actuators, 0x3x sounders, 0x40 mission) so a
// candump line tells what sent it; all fit CANopen's 1..127.
inline constexpr std::array<NodeDefinition, 9> kNodes{{
    {"AUTOPILOT", 0x01},
    {"PRESSURE_SENSOR", 0x10},
    {"ATTITUDE_SENSOR", 0x11},
    {"STERN_SERVO", 0x20},
    {"THRUSTER", 0x21},
    {"ECHO_SOUNDER_DOWN", 0x30},
    {"ECHO_SOUNDER_AHEAD", 0x31},
    {"SPEED_LOG", 0x12},
    {"MISSION_COMPUTER", 0x40},
}};

[[nodiscard]] constexpr std::uint8_t node_id(Node n) noexcept {
  return kNodes[static_cast<std::uint8_t>(n)].id;
}
[[nodiscard]] constexpr std::uint8_t node_index(Node n) noexcept { return static_cast<std::uint8_t>(n); }
[[nodiscard]] constexpr std::uint32_t node_bit(Node n) noexcept {
  return std::uint32_t{1} << static_cast<std::uint8_t>(n);
}

}  // namespace divepilot::hal::can
