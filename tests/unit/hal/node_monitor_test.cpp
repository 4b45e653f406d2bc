// Heartbeats and EMCYs of the watched nodes: decoded with the message table, stamped, counted,
// and never taken as a device's answer to SYNC.
#include <chrono>
#include <cstdint>

#include "divepilot/hal/drivers/autopilot_devices.hpp"
#include "divepilot/hal/drivers/node_monitor.hpp"
#include "divepilot/hal/drivers/sync_producer.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::hal;
using namespace divepilot::hal::drivers;
using namespace std::chrono_literals;

namespace {

CanFrame emcy(std::uint32_t id, std::uint16_t code, std::uint8_t reg, std::uint64_t vendor, Nanoseconds t) {
  CanFrame f{};
  f.id = id;
  f.dlc = 8;
  f.data[0] = static_cast<std::uint8_t>(code & 0xFFU);
  f.data[1] = static_cast<std::uint8_t>(code >> 8U);
  f.data[2] = reg;
  for (unsigned i = 0; i < 5; ++i) f.data[3 + i] = static_cast<std::uint8_t>((vendor >> (8U * i)) & 0xFFU);
  f.stamp = t;
  return f;
}

CanFrame stamped(CanFrame f, Nanoseconds t) {
  f.stamp = t;
  return f;
}

}  // namespace

TEST_GROUP(NodeMonitor){};

TEST(NodeMonitor, WatchesTheEightDeviceNodesInNodeSlotOrder) {
  UNSIGNED_LONGS_EQUAL(8, NodeMonitor::kNodeCount);
  const std::uint32_t heartbeat_ids[] = {0x710, 0x711, 0x720, 0x721, 0x730, 0x731, 0x712, 0x740};
  for (std::size_t i = 0; i < NodeMonitor::kNodeCount; ++i) {
    UNSIGNED_LONGS_EQUAL(heartbeat_ids[i], NodeMonitor::heartbeat_message(i).cob_id());
    UNSIGNED_LONGS_EQUAL(heartbeat_ids[i] - 0x700 + 0x080, NodeMonitor::emcy_message(i).cob_id());
  }
}

TEST(NodeMonitor, HeartbeatSetsStateAndStampOfItsNodeOnly) {
  NodeMonitor m;
  CHECK_FALSE(m.status(2).has_heartbeat);
  ENUMS_EQUAL_INT(FrameStatus::kValid,
                  m.handle(stamped(heartbeat_frame(can::Node::kSternServo, NmtState::kOperational), 1500ms)));
  const NodeStatus& servo = m.status(2);
  CHECK(servo.has_heartbeat);
  UNSIGNED_LONGS_EQUAL(5, servo.nmt_state);
  CHECK(servo.heartbeat_stamp == 1500ms);
  UNSIGNED_LONGS_EQUAL(1, m.counts(2).heartbeats);
  for (std::size_t i : {0U, 1U, 3U, 4U, 5U, 6U}) CHECK_FALSE(m.status(i).has_heartbeat);
  // A later pre-operational heartbeat replaces state and stamp.
  (void)m.handle(stamped(heartbeat_frame(can::Node::kSternServo, NmtState::kPreOperational), 2500ms));
  UNSIGNED_LONGS_EQUAL(127, m.status(2).nmt_state);
  CHECK(m.status(2).heartbeat_stamp == 2500ms);
}

TEST(NodeMonitor, EmergencyCarriesCodeRegisterAndVendorBytes) {
  NodeMonitor m;
  // Thruster (0x21): EMCY 0x0A1, 0x5000 device hardware, register bit0, vendor 0x0504030201.
  ENUMS_EQUAL_INT(FrameStatus::kValid, m.handle(emcy(0x0A1, 0x5000, 0x01, 0x0504030201ULL, 7s)));
  const NodeStatus& t = m.status(3);
  CHECK(t.has_emcy);
  UNSIGNED_LONGS_EQUAL(0x5000, t.emcy_code);
  UNSIGNED_LONGS_EQUAL(0x01, t.emcy_register);
  CHECK(t.emcy_vendor == 0x0504030201ULL);
  CHECK(t.emcy_stamp == 7s);
  CHECK_FALSE(t.has_heartbeat);
  // The error reset (code 0) is an EMCY too: it replaces the code and the stamp.
  (void)m.handle(emcy(0x0A1, 0x0000, 0x00, 0, 9s));
  UNSIGNED_LONGS_EQUAL(0, m.status(3).emcy_code);
  CHECK(m.status(3).emcy_stamp == 9s);
  UNSIGNED_LONGS_EQUAL(2, m.counts(3).emergencies);
}

TEST(NodeMonitor, MalformedFramesAreCountedAndChangeNothing) {
  NodeMonitor m;
  CanFrame hb = heartbeat_frame(can::Node::kPressureSensor, NmtState::kOperational);
  hb.dlc = 2;
  ENUMS_EQUAL_INT(FrameStatus::kMalformed, m.handle(hb));
  hb.dlc = 1;
  hb.data[0] = 0x85;  // bit 7: outside the 0..127 NMT states
  ENUMS_EQUAL_INT(FrameStatus::kMalformed, m.handle(hb));
  CanFrame e = emcy(0x090, 0x8130, 0x11, 0, 1s);
  e.dlc = 4;
  ENUMS_EQUAL_INT(FrameStatus::kMalformed, m.handle(e));
  UNSIGNED_LONGS_EQUAL(3, m.counts(0).malformed);
  CHECK_FALSE(m.status(0).has_heartbeat);
  CHECK_FALSE(m.status(0).has_emcy);
}

TEST(NodeMonitor, OtherIdsAreNotMineIncludingTheAutopilotsOwn) {
  NodeMonitor m;
  ENUMS_EQUAL_INT(FrameStatus::kNotMine, m.handle(heartbeat_frame(can::Node::kAutopilot, NmtState::kOperational)));
  ENUMS_EQUAL_INT(FrameStatus::kNotMine, m.handle(emcy(0x081, 0x8100, 0x11, 0, 0s)));
  ENUMS_EQUAL_INT(FrameStatus::kNotMine, m.handle(emcy(0x190, 0, 0, 0, 0s)));
}

TEST_GROUP(AutopilotDevicesNodes){};

// Heartbeats and EMCYs are asynchronous: a node that sent only its heartbeat has not answered
// the SYNC, so the cycle still waits for its PDO (or its deadline).
TEST(AutopilotDevicesNodes, HeartbeatsAndEmergenciesDoNotCompleteTheCycle) {
  AutopilotDevices dev;
  dev.begin_cycle();
  for (can::Node n : NodeMonitor::kWatched) {
    ENUMS_EQUAL_INT(FrameStatus::kValid, dev.handle(heartbeat_frame(n, NmtState::kOperational)));
    const std::uint32_t emcy_id = 0x080U + can::node_id(n);
    ENUMS_EQUAL_INT(FrameStatus::kValid, dev.handle(emcy(emcy_id, 0x8100, 0x11, 0, 0s)));
  }
  CHECK_FALSE(dev.cycle_complete());
  UNSIGNED_LONGS_EQUAL(AutopilotDevices::kAllDevices, dev.missing_this_cycle());
  UNSIGNED_LONGS_EQUAL(0, dev.unknown_frames());
  for (std::size_t i = 0; i < NodeMonitor::kNodeCount; ++i) {
    CHECK(dev.nodes.status(i).has_heartbeat);
    UNSIGNED_LONGS_EQUAL(0x8100, dev.nodes.status(i).emcy_code);
  }
}

TEST(AutopilotDevicesNodes, EveryWatchedIdPassesTheFiltersAndJunkDoesNot) {
  const auto filters = AutopilotDevices::filters();
  auto accepted = [&](std::uint32_t id) {
    for (const CanFilter& f : filters) {
      if (f.accepts(id)) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < NodeMonitor::kNodeCount; ++i) {
    CHECK(accepted(NodeMonitor::heartbeat_message(i).cob_id()));
    CHECK(accepted(NodeMonitor::emcy_message(i).cob_id()));
  }
  CHECK_FALSE(accepted(0x701));  // the autopilot's own heartbeat
  CHECK_FALSE(accepted(0x081));  // and its own EMCY
  CHECK_FALSE(accepted(0x713));  // a node nobody configured
  CHECK_FALSE(accepted(0x7FF));
}
