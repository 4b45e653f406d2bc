// AUTOPILOT_HEALTH and EMCY_AUTOPILOT: the bit positions the message table documents, checked
// on the raw bytes, and the round trip through the device-side receivers.
#include <cstdint>
#include <string>

#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/drivers/autopilot_reports.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::hal;
using namespace divepilot::hal::drivers;

namespace {

std::uint64_t payload_bits(const CanFrame& f) {
  std::uint64_t v = 0;
  for (unsigned i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(f.data[i]) << (8U * i);
  return v;
}

}  // namespace

TEST_GROUP(AutopilotHealthFrame){};

TEST(AutopilotHealthFrame, LayoutIsTheDocumentedOne) {
  AutopilotHealthSender tx;
  AutopilotHealth h;
  h.faults = 0x4000'0001U;  // command_not_finite (30) and depth_stale (0)
  h.degraded = true;
  h.cause = 5;              // fault
  h.rejected = 2;           // not_armed
  h.mission_leg = 3;
  h.cause_fault = 0;        // depth_stale
  h.rejected_request = ModeRequestCode::kDepth;  // 3
  h.previous_mode = AutopilotMode::kDepth;       // 3
  CanFrame f{};
  CHECK(tx.encode(h, f).ok());
  UNSIGNED_LONGS_EQUAL(0x281, f.id);
  UNSIGNED_LONGS_EQUAL(8, f.dlc);
  const std::uint64_t expected = 0x4000'0001ULL | (1ULL << 32) | (5ULL << 33) | (2ULL << 37) | (3ULL << 41) |
                                 (0ULL << 49) | (3ULL << 56) | (3ULL << 60);
  CHECK_EQUAL(expected, payload_bits(f));
}

TEST(AutopilotHealthFrame, AllOnesFillsExactlySixtyFourBitsAndRoundTrips) {
  AutopilotHealthSender tx;
  AutopilotHealthReceiver rx;
  AutopilotHealth h;
  h.faults = 0xFFFF'FFFFU;
  h.degraded = true;
  h.cause = 15;
  h.rejected = 15;
  h.mission_leg = 255;
  h.cause_fault = can::kNoCauseFault;
  h.rejected_request = static_cast<ModeRequestCode>(15);
  h.previous_mode = AutopilotMode::kAbort;
  CanFrame f{};
  CHECK(tx.encode(h, f).ok());
  CHECK_EQUAL(~std::uint64_t{0} >> 1U, payload_bits(f));  // previous_mode 7 leaves only bit 63 clear
  ENUMS_EQUAL_INT(FrameStatus::kValid, rx.handle(f));
  const AutopilotHealth& g = rx.latest();
  UNSIGNED_LONGS_EQUAL(0xFFFF'FFFFU, g.faults);
  CHECK(g.degraded);
  UNSIGNED_LONGS_EQUAL(15, g.cause);
  UNSIGNED_LONGS_EQUAL(15, g.rejected);
  UNSIGNED_LONGS_EQUAL(255, g.mission_leg);
  UNSIGNED_LONGS_EQUAL(127, g.cause_fault);
  UNSIGNED_LONGS_EQUAL(15, static_cast<unsigned>(g.rejected_request));
  CHECK(g.previous_mode == AutopilotMode::kAbort);
}

TEST(AutopilotHealthFrame, IsInTheMessageSetEveryCycle) {
  CHECK(can::find_message(0x281) == &can::kAutopilotHealth);
  CHECK(can::kAutopilotHealth.rate.kind == can::RateKind::kEveryCycle);
  CHECK_FALSE(can::kAutopilotHealth.is_protected());
}

TEST_GROUP(AutopilotEmergencyFrame){};

TEST(AutopilotEmergencyFrame, CodeRegisterFaultIdAndCountInTheirBytes) {
  AutopilotEmergencySender tx;
  AutopilotEmergencyReceiver rx;
  // depth_stale (id 0, 0x8100 communication) raised for the third time: register generic + comm.
  const AutopilotEmergency e{{}, 0x8100, static_cast<std::uint8_t>(can::kErrorRegisterGeneric | can::kErrorRegisterCommunication), 0, 3};
  CanFrame f{};
  CHECK(tx.encode(e, f).ok());
  UNSIGNED_LONGS_EQUAL(0x081, f.id);
  UNSIGNED_LONGS_EQUAL(8, f.dlc);
  const std::uint8_t bytes[8] = {0x00, 0x81, 0x11, 0x00, 0x03, 0, 0, 0};
  for (unsigned i = 0; i < 8; ++i) UNSIGNED_LONGS_EQUAL_TEXT(bytes[i], f.data[i], "byte");
  ENUMS_EQUAL_INT(FrameStatus::kValid, rx.handle(f));
  UNSIGNED_LONGS_EQUAL(0x8100, rx.latest().error_code);
  UNSIGNED_LONGS_EQUAL(0x11, rx.latest().error_register);
  UNSIGNED_LONGS_EQUAL(0, rx.latest().fault_id);
  UNSIGNED_LONGS_EQUAL(3, rx.latest().times_raised);
}

TEST(AutopilotEmergencyFrame, ErrorResetIsCodeZero) {
  AutopilotEmergencySender tx;
  CanFrame f{};
  CHECK(tx.encode(AutopilotEmergency{{}, 0, 0, 0xFF, 0}, f).ok());
  const std::uint8_t bytes[8] = {0, 0, 0, 0xFF, 0, 0, 0, 0};
  for (unsigned i = 0; i < 8; ++i) UNSIGNED_LONGS_EQUAL_TEXT(bytes[i], f.data[i], "byte");
}

// Another node's EMCY keeps the generic layout (a 40-bit vendor field).
TEST(AutopilotEmergencyFrame, OnlyTheAutopilotsEmcyHasTheSplitVendorBytes) {
  CHECK(kAutopilotEmcy.signals.size() == 4);
  for (std::size_t i = 1; i < can::kEmergencies.size(); ++i) {
    UNSIGNED_LONGS_EQUAL(3, can::kEmergencies[i].signals.size());
    STRCMP_EQUAL("vendor_data", std::string(can::kEmergencies[i].signals[2].name).c_str());
  }
}
