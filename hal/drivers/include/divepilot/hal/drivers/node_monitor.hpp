#pragma once

// The autopilot's view of the other nodes' network management: their heartbeats (0x700 + id,
// CiA 301 NMT state, 1 Hz) and their emergency frames (0x080 + id). Decoded with the message
// table (kHeartbeats, kEmergencies) and stamped; judging timeouts and states is the core's
// (safety/health_monitor). These frames are not answers to SYNC: they never complete a cycle.

#include <array>
#include <cstddef>
#include <cstdint>

#include "divepilot/hal/can/message_codec.hpp"
#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/can_frame.hpp"
#include "divepilot/hal/device_data.hpp"
#include "divepilot/hal/drivers/frame_status.hpp"

namespace divepilot::hal::drivers {

class NodeMonitor {
 public:
  // The watched nodes, in the order of the core's autopilot::NodeSlot (the app asserts it).
  static constexpr std::array<can::Node, 8> kWatched{
      can::Node::kPressureSensor, can::Node::kAttitudeSensor,  can::Node::kSternServo,
      can::Node::kThruster,       can::Node::kEchoSounderDown, can::Node::kEchoSounderAhead,
      can::Node::kSpeedLog,       can::Node::kMissionComputer};
  static constexpr std::size_t kNodeCount = kWatched.size();
  // One exact filter per heartbeat and per EMCY id: exact ids keep junk (a frame flood) out in
  // the kernel, and 16 stay well inside SocketCanPort::kMaxFilters.
  static constexpr std::size_t kFilterCount = 2 * kNodeCount;

  struct Counts {
    std::uint32_t heartbeats{0};
    std::uint32_t emergencies{0};
    std::uint32_t malformed{0};  // wrong DLC or an NMT state outside 0..127
  };

  [[nodiscard]] static constexpr std::array<CanFilter, kFilterCount> filters() noexcept {
    std::array<CanFilter, kFilterCount> f{};
    for (std::size_t i = 0; i < kNodeCount; ++i) {
      f[i] = {heartbeat_message(i).cob_id(), CanFrame::kStandardIdMask};
      f[kNodeCount + i] = {emcy_message(i).cob_id(), CanFrame::kStandardIdMask};
    }
    return f;
  }

  // kValid for a decoded heartbeat or EMCY of a watched node, kMalformed (counted) for a bad one,
  // kNotMine for any other id.
  FrameStatus handle(const CanFrame& frame) noexcept {
    for (std::size_t i = 0; i < kNodeCount; ++i) {
      if (frame.id == heartbeat_message(i).cob_id()) return heartbeat(i, frame);
      if (frame.id == emcy_message(i).cob_id()) return emergency(i, frame);
    }
    return FrameStatus::kNotMine;
  }

  [[nodiscard]] const NodeStatus& status(std::size_t slot) const noexcept { return nodes_[slot]; }
  [[nodiscard]] const Counts& counts(std::size_t slot) const noexcept { return counts_[slot]; }

  [[nodiscard]] static constexpr const can::MessageDefinition& heartbeat_message(std::size_t slot) noexcept {
    return can::kHeartbeats[can::node_index(kWatched[slot])];
  }
  [[nodiscard]] static constexpr const can::MessageDefinition& emcy_message(std::size_t slot) noexcept {
    return can::kEmergencies[can::node_index(kWatched[slot])];
  }

 private:
  FrameStatus heartbeat(std::size_t i, const CanFrame& frame) noexcept {
    std::array<double, can::kMaxSignalsPerMessage> v{};
    if (!can::decode(heartbeat_message(i), frame, v).ok()) return malformed(i);
    NodeStatus& n = nodes_[i];
    n.nmt_state = static_cast<std::uint8_t>(v[0]);
    n.heartbeat_stamp = frame.stamp;
    n.has_heartbeat = true;
    ++counts_[i].heartbeats;
    return FrameStatus::kValid;
  }

  FrameStatus emergency(std::size_t i, const CanFrame& frame) noexcept {
    std::array<double, can::kMaxSignalsPerMessage> v{};
    if (!can::decode(emcy_message(i), frame, v).ok()) return malformed(i);
    NodeStatus& n = nodes_[i];
    n.emcy_code = static_cast<std::uint16_t>(v[kCode]);
    n.emcy_register = static_cast<std::uint8_t>(v[kRegister]);
    n.emcy_vendor = static_cast<std::uint64_t>(v[kVendor]);
    n.emcy_stamp = frame.stamp;
    n.has_emcy = true;
    ++counts_[i].emergencies;
    return FrameStatus::kValid;
  }

  FrameStatus malformed(std::size_t i) noexcept {
    ++counts_[i].malformed;
    return FrameStatus::kMalformed;
  }

  static constexpr std::size_t kCode = 0;
  static constexpr std::size_t kRegister = 1;
  static constexpr std::size_t kVendor = 2;
  static_assert(can::kEmcySignals[kCode].name == "error_code" && can::kEmcySignals[kRegister].name == "error_register" &&
                can::kEmcySignals[kVendor].name == "vendor_data");
  static_assert(can::kHeartbeatSignals[0].name == "nmt_state");

  std::array<NodeStatus, kNodeCount> nodes_{};
  std::array<Counts, kNodeCount> counts_{};
};

}  // namespace divepilot::hal::drivers
