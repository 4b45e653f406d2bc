#pragma once

// What the autopilot says about itself beyond AUTOPILOT_STATUS: AUTOPILOT_HEALTH every cycle (all
// faults, the last transition and rejection) and EMCY_AUTOPILOT per raised fault. Both halves, so
// the simulator, bus monitors and tests decode them with the same table.

#include <cstdint>

#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/device_data.hpp"
#include "divepilot/hal/drivers/frame_channel.hpp"

namespace divepilot::hal::drivers {

inline constexpr const can::MessageDefinition& kAutopilotEmcy = can::kEmergencies[can::node_index(can::Node::kAutopilot)];

template <>
struct FrameMapping<AutopilotHealth> {
  static constexpr std::size_t kFaults = signal_index<can::kAutopilotHealth>("faults");
  static constexpr std::size_t kDegraded = signal_index<can::kAutopilotHealth>("degraded");
  static constexpr std::size_t kCause = signal_index<can::kAutopilotHealth>("cause");
  static constexpr std::size_t kRejected = signal_index<can::kAutopilotHealth>("rejected");
  static constexpr std::size_t kLeg = signal_index<can::kAutopilotHealth>("mission_leg");
  static constexpr std::size_t kCauseFault = signal_index<can::kAutopilotHealth>("cause_fault");
  static constexpr std::size_t kRequest = signal_index<can::kAutopilotHealth>("rejected_request");
  static constexpr std::size_t kPrevious = signal_index<can::kAutopilotHealth>("previous_mode");

  static void to_values(const AutopilotHealth& h, std::span<double> v) noexcept {
    v[kFaults] = static_cast<double>(h.faults);
    v[kDegraded] = h.degraded ? 1.0 : 0.0;
    v[kCause] = h.cause & 0x0FU;
    v[kRejected] = h.rejected & 0x0FU;
    v[kLeg] = h.mission_leg;
    v[kCauseFault] = h.cause_fault & 0x7FU;
    v[kRequest] = static_cast<double>(static_cast<std::uint8_t>(h.rejected_request) & 0x0FU);
    v[kPrevious] = static_cast<double>(static_cast<std::uint8_t>(h.previous_mode) & 0x07U);
  }
  static void from_values(std::span<const double> v, AutopilotHealth& h) noexcept {
    h.faults = static_cast<std::uint32_t>(v[kFaults]);
    h.degraded = v[kDegraded] != 0.0;
    h.cause = static_cast<std::uint8_t>(v[kCause]);
    h.rejected = static_cast<std::uint8_t>(v[kRejected]);
    h.mission_leg = static_cast<std::uint8_t>(v[kLeg]);
    h.cause_fault = static_cast<std::uint8_t>(v[kCauseFault]);
    h.rejected_request = static_cast<ModeRequestCode>(static_cast<std::uint8_t>(v[kRequest]));
    h.previous_mode = static_cast<AutopilotMode>(static_cast<std::uint8_t>(v[kPrevious]));
  }
};

template <>
struct FrameMapping<AutopilotEmergency> {
  static constexpr std::size_t kCode = signal_index<kAutopilotEmcy>("error_code");
  static constexpr std::size_t kRegister = signal_index<kAutopilotEmcy>("error_register");
  static constexpr std::size_t kFault = signal_index<kAutopilotEmcy>("fault_id");
  static constexpr std::size_t kTimes = signal_index<kAutopilotEmcy>("times_raised");

  static void to_values(const AutopilotEmergency& e, std::span<double> v) noexcept {
    v[kCode] = e.error_code;
    v[kRegister] = e.error_register;
    v[kFault] = e.fault_id;
    v[kTimes] = e.times_raised;
  }
  static void from_values(std::span<const double> v, AutopilotEmergency& e) noexcept {
    e.error_code = static_cast<std::uint16_t>(v[kCode]);
    e.error_register = static_cast<std::uint8_t>(v[kRegister]);
    e.fault_id = static_cast<std::uint8_t>(v[kFault]);
    e.times_raised = static_cast<std::uint8_t>(v[kTimes]);
  }
};

// Autopilot side.
using AutopilotHealthSender = FrameSender<AutopilotHealth, can::kAutopilotHealth>;
using AutopilotEmergencySender = FrameSender<AutopilotEmergency, kAutopilotEmcy>;
// Mission computer / monitor side.
using AutopilotHealthReceiver = FrameReceiver<AutopilotHealth, can::kAutopilotHealth>;
using AutopilotEmergencyReceiver = FrameReceiver<AutopilotEmergency, kAutopilotEmcy>;

}  // namespace divepilot::hal::drivers
