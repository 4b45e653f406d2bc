#include "devices/emulated_devices.hpp"

#include <array>

namespace divepilot::sil::devices {
namespace {

struct Entry {
  Device device;
  const char* name;
  hal::can::Node node;
};

constexpr std::array<Entry, static_cast<std::size_t>(Device::kCount)> kEntries{{
    {Device::kPressure, "pressure", hal::can::Node::kPressureSensor},
    {Device::kAttitude, "attitude", hal::can::Node::kAttitudeSensor},
    {Device::kSternServo, "stern-servo", hal::can::Node::kSternServo},
    {Device::kThruster, "thruster", hal::can::Node::kThruster},
    {Device::kEchoDown, "echo-down", hal::can::Node::kEchoSounderDown},
    {Device::kEchoAhead, "echo-ahead", hal::can::Node::kEchoSounderAhead},
    {Device::kSpeedLog, "speed-log", hal::can::Node::kSpeedLog},
    {Device::kMission, "mission", hal::can::Node::kMissionComputer},
}};

}  // namespace

std::optional<Device> device_from_name(std::string_view name) noexcept {
  for (const Entry& e : kEntries) {
    if (name == e.name) return e.device;
  }
  return std::nullopt;
}

const char* device_name(Device d) noexcept { return kEntries[static_cast<std::size_t>(d)].name; }

const char* device_names_list() noexcept {
  return "pressure, attitude, stern-servo, thruster, echo-down, echo-ahead, speed-log, mission";
}

hal::can::Node device_node(Device d) noexcept { return kEntries[static_cast<std::size_t>(d)].node; }

}  // namespace divepilot::sil::devices
