#pragma once
// Which device nodes divepilot-sim plays on the bus. All by default; `--no-device NAME` leaves one
// to somebody else (the python-can pressure-sensor peer, a real device on a bench).

#include <cstdint>
#include <optional>
#include <string_view>

#include "divepilot/hal/can/nodes.hpp"

namespace divepilot::sil::devices {

enum class Device : std::uint8_t {
  kPressure, kAttitude, kSternServo, kThruster, kEchoDown, kEchoAhead, kSpeedLog, kMission, kCount
};

class DeviceSet {
 public:
  static constexpr std::uint32_t kAllMask = (1U << static_cast<unsigned>(Device::kCount)) - 1U;

  [[nodiscard]] static constexpr DeviceSet all() noexcept { return DeviceSet{kAllMask}; }
  [[nodiscard]] constexpr bool has(Device d) const noexcept { return (mask_ & bit(d)) != 0U; }
  constexpr void remove(Device d) noexcept { mask_ &= ~bit(d); }
  [[nodiscard]] constexpr std::uint32_t mask() const noexcept { return mask_; }

 private:
  explicit constexpr DeviceSet(std::uint32_t m) noexcept : mask_{m} {}
  static constexpr std::uint32_t bit(Device d) noexcept { return 1U << static_cast<unsigned>(d); }
  std::uint32_t mask_;
};

// The command-line names: pressure, attitude, stern-servo, thruster, echo-down, echo-ahead,
// speed-log, mission.
[[nodiscard]] std::optional<Device> device_from_name(std::string_view name) noexcept;
[[nodiscard]] const char* device_name(Device d) noexcept;
// "pressure, attitude, ..." for --help and error messages.
[[nodiscard]] const char* device_names_list() noexcept;
// The CANopen node the device answers as (its heartbeat id is 0x700 + node id).
[[nodiscard]] hal::can::Node device_node(Device d) noexcept;

}  // namespace divepilot::sil::devices
