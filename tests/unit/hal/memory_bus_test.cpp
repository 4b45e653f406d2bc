#include <array>
#include <chrono>
#include <cstdint>
#include <memory>

#include "divepilot/hal/can/error_frame.hpp"
#include "divepilot/hal/memory/lockstep_clock.hpp"
#include "divepilot/hal/memory/memory_bus.hpp"
#include "divepilot/hal/memory/memory_can_port.hpp"
#include "divepilot/hal/posix/monotonic_clock.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::hal;
using namespace divepilot::hal::memory;
using namespace std::chrono_literals;
namespace ef = divepilot::hal::can::error_frame;

namespace {
constexpr std::array<CanFilter, 1> kAll{{{0, 0}}};
CanFrame frame(std::uint32_t id, std::uint8_t first_byte = 0) {
  CanFrame f{};
  f.id = id;
  f.dlc = 1;
  f.data[0] = first_byte;
  return f;
}
}  // namespace

TEST_GROUP(MemoryBus) {
  LockstepClock clock{1s};
  MemoryBus bus;
};

TEST(MemoryBus, DeliversToEveryOtherPortInOrderNotToTheSender) {
  MemoryCanPort a{bus, clock, kAll};
  MemoryCanPort b{bus, clock, kAll};
  MemoryCanPort c{bus, clock, kAll};
  ENUMS_EQUAL_INT(SendStatus::kSent, a.send(frame(0x190, 1)));
  ENUMS_EQUAL_INT(SendStatus::kSent, a.send(frame(0x191, 2)));
  CanFrame got{};
  for (MemoryCanPort* p : {&b, &c}) {
    ENUMS_EQUAL_INT(ReceiveStatus::kFrame, p->receive(got, clock.now()));
    UNSIGNED_LONGS_EQUAL(0x190, got.id);
    ENUMS_EQUAL_INT(ReceiveStatus::kFrame, p->receive(got, clock.now()));
    UNSIGNED_LONGS_EQUAL(0x191, got.id);
    UNSIGNED_LONGS_EQUAL(2, got.data[0]);
  }
  ENUMS_EQUAL_INT(ReceiveStatus::kTimeout, a.receive(got, clock.now()));
  UNSIGNED_LONGS_EQUAL(2, a.statistics().tx_frames);
  UNSIGNED_LONGS_EQUAL(2, b.statistics().rx_frames);
}

TEST(MemoryBus, FiltersPassOnlyTheConfiguredIds) {
  const std::array<CanFilter, 2> mine{{{0x190, 0x7FF}, {0x200, 0x780}}};  // 0x190 and 0x200..0x27F
  MemoryCanPort tx{bus, clock, kAll};
  MemoryCanPort rx{bus, clock, mine};
  MemoryCanPort deaf{bus, clock, {}};
  for (std::uint32_t id : {0x18FU, 0x190U, 0x191U, 0x1FFU, 0x200U, 0x27FU, 0x280U}) (void)tx.send(frame(id));
  CanFrame got{};
  for (std::uint32_t id : {0x190U, 0x200U, 0x27FU}) {
    ENUMS_EQUAL_INT(ReceiveStatus::kFrame, rx.receive(got, clock.now()));
    UNSIGNED_LONGS_EQUAL(id, got.id);
  }
  ENUMS_EQUAL_INT(ReceiveStatus::kTimeout, rx.receive(got, clock.now()));
  ENUMS_EQUAL_INT(ReceiveStatus::kTimeout, deaf.receive(got, clock.now()));
}

// The autopilot's 26 filters fit; a list longer than SocketCAN's 32 is refused, not shortened.
TEST(MemoryBus, TheAutopilotsFiltersFitAndTooManyAreRefused) {
  static_assert(MemoryCanPort::kMaxFilters == 32);
  std::array<CanFilter, 32> full{};
  for (std::size_t i = 0; i < full.size(); ++i) full[i] = {static_cast<std::uint32_t>(0x100 + i), 0x7FF};
  MemoryCanPort ok{bus, clock, full};
  CHECK(ok.attached());
  std::array<CanFilter, 33> too_many{};
  MemoryCanPort refused{bus, clock, too_many};
  CHECK_FALSE(refused.attached());
}

TEST(MemoryBus, FramesAreStampedWithTheReceiversClockAtDelivery) {
  MemoryCanPort tx{bus, clock, kAll};
  MemoryCanPort rx{bus, clock, kAll};
  (void)tx.send(frame(0x100));
  clock.advance_by(20ms);
  (void)tx.send(frame(0x101));
  CanFrame got{};
  (void)rx.receive(got, clock.now());
  CHECK(got.stamp == 1s);
  (void)rx.receive(got, clock.now());
  CHECK(got.stamp == 1s + 20ms);
}

TEST(MemoryBus, FullReceiveRingDropsTheNewestAndCountsIt) {
  MemoryCanPort tx{bus, clock, kAll};
  MemoryCanPort rx{bus, clock, kAll};
  for (unsigned i = 0; i < MemoryCanPort::kRxCapacity + 5; ++i) {
    ENUMS_EQUAL_INT(SendStatus::kSent, tx.send(frame(0x100, static_cast<std::uint8_t>(i))));
  }
  UNSIGNED_LONGS_EQUAL(5, rx.statistics().rx_overflow);
  CanFrame got{};
  unsigned n = 0;
  while (rx.receive(got, clock.now()) == ReceiveStatus::kFrame) UNSIGNED_LONGS_EQUAL(n++, got.data[0]);
  UNSIGNED_LONGS_EQUAL(MemoryCanPort::kRxCapacity, n);
}

TEST(MemoryBus, FullTransmitQueueIsReportedCountedAndDoesNotBlock) {
  MemoryCanPort tx{bus, clock, kAll};
  MemoryCanPort rx{bus, clock, kAll};
  tx.fail_next_sends(2);
  ENUMS_EQUAL_INT(SendStatus::kQueueFull, tx.send(frame(0x100)));
  ENUMS_EQUAL_INT(SendStatus::kQueueFull, tx.send(frame(0x100)));
  ENUMS_EQUAL_INT(SendStatus::kSent, tx.send(frame(0x100)));
  UNSIGNED_LONGS_EQUAL(2, tx.statistics().tx_dropped);
  UNSIGNED_LONGS_EQUAL(1, tx.statistics().tx_frames);
}

TEST(MemoryBus, InvalidFramesAreRefused) {
  MemoryCanPort tx{bus, clock, kAll};
  ENUMS_EQUAL_INT(SendStatus::kInvalidFrame, tx.send(frame(0x800)));
  CanFrame f = frame(0x100);
  f.dlc = 9;
  ENUMS_EQUAL_INT(SendStatus::kInvalidFrame, tx.send(f));
}

TEST(MemoryBus, LinkDownAndUpAreReported) {
  MemoryCanPort tx{bus, clock, kAll};
  MemoryCanPort rx{bus, clock, kAll};
  ENUMS_EQUAL_INT(BusState::kErrorActive, rx.state());
  bus.set_link_up(false);
  ENUMS_EQUAL_INT(BusState::kLinkDown, rx.state());
  ENUMS_EQUAL_INT(SendStatus::kLinkDown, tx.send(frame(0x100)));
  UNSIGNED_LONGS_EQUAL(1, tx.statistics().tx_failed);
  CanFrame got{};
  ENUMS_EQUAL_INT(ReceiveStatus::kLinkDown, rx.receive(got, clock.now() + 1s));
  bus.set_link_up(true);
  ENUMS_EQUAL_INT(BusState::kErrorActive, rx.state());
  ENUMS_EQUAL_INT(SendStatus::kSent, tx.send(frame(0x100)));
}

TEST(MemoryBus, ErrorFramesAreCountedByClassAndDriveTheBusState) {
  MemoryCanPort port{bus, clock, kAll};
  std::array<std::uint8_t, 8> d{};
  port.inject_error_frame(ef::kLostArbitration, d);
  port.inject_error_frame(ef::kProtocol | ef::kBusError, d);
  port.inject_error_frame(ef::kNoAck, d);
  d[1] = ef::kCtrlTxWarning;
  port.inject_error_frame(ef::kController, d);
  ENUMS_EQUAL_INT(BusState::kErrorWarning, port.state());
  d[1] = ef::kCtrlTxPassive;
  port.inject_error_frame(ef::kController, d);
  ENUMS_EQUAL_INT(BusState::kErrorPassive, port.state());
  d[1] = 0;
  port.inject_error_frame(ef::kBusOff, d);
  ENUMS_EQUAL_INT(BusState::kBusOff, port.state());
  d[1] = ef::kCtrlActive;
  port.inject_error_frame(ef::kController, d);  // no way back from bus-off except a restart
  ENUMS_EQUAL_INT(BusState::kBusOff, port.state());
  port.inject_error_frame(ef::kRestarted, d);
  ENUMS_EQUAL_INT(BusState::kErrorActive, port.state());

  const CanStatistics s = port.statistics();
  UNSIGNED_LONGS_EQUAL(8, s.error_frames);
  UNSIGNED_LONGS_EQUAL(1, s.errors.lost_arbitration);
  UNSIGNED_LONGS_EQUAL(1, s.errors.protocol);
  UNSIGNED_LONGS_EQUAL(1, s.errors.bus_error);
  UNSIGNED_LONGS_EQUAL(1, s.errors.no_ack);
  UNSIGNED_LONGS_EQUAL(3, s.errors.controller);
  UNSIGNED_LONGS_EQUAL(1, s.errors.error_warning);
  UNSIGNED_LONGS_EQUAL(1, s.errors.error_passive);
  UNSIGNED_LONGS_EQUAL(1, s.errors.bus_off);
  UNSIGNED_LONGS_EQUAL(1, s.errors.restarted);
  UNSIGNED_LONGS_EQUAL(0, s.rx_frames);  // error frames never reach receive()
}

TEST(MemoryBus, ErrorPassiveRecoversToErrorActive) {
  MemoryCanPort port{bus, clock, kAll};
  std::array<std::uint8_t, 8> d{};
  d[1] = ef::kCtrlRxPassive;
  port.inject_error_frame(ef::kController, d);
  ENUMS_EQUAL_INT(BusState::kErrorPassive, port.state());
  d[1] = ef::kCtrlActive;
  port.inject_error_frame(ef::kController, d);
  ENUMS_EQUAL_INT(BusState::kErrorActive, port.state());
}

TEST(MemoryBus, BusHoldsAtMostKMaxPorts) {
  std::array<std::unique_ptr<MemoryCanPort>, MemoryBus::kMaxPorts + 1> ports;
  for (auto& p : ports) p = std::make_unique<MemoryCanPort>(bus, clock, kAll);
  for (std::size_t i = 0; i < MemoryBus::kMaxPorts; ++i) CHECK(ports[i]->attached());
  CHECK_FALSE(ports.back()->attached());
  ENUMS_EQUAL_INT(SendStatus::kError, ports.back()->send(frame(0x100)));
}

TEST_GROUP(Clocks){};

TEST(Clocks, LockstepSleepJumpsToTheDeadlineAndNeverGoesBack) {
  LockstepClock c{100ms};
  CHECK(c.now() == 100ms);
  c.sleep_until(120ms);
  CHECK(c.now() == 120ms);
  c.sleep_until(110ms);  // an overrun: returns at once, time stays
  CHECK(c.now() == 120ms);
  c.advance_by(5ms);
  CHECK(c.now() == 125ms);
}

TEST(Clocks, MonotonicSleepUntilAnAbsoluteTime) {
  posix::MonotonicClock c;
  const Nanoseconds t0 = c.now();
  CHECK(t0 > Nanoseconds{0});
  c.sleep_until(t0 + 5ms);
  CHECK(c.now() >= t0 + 5ms);
  const Nanoseconds t1 = c.now();
  c.sleep_until(t0);  // past: immediate
  CHECK(c.now() - t1 < 5ms);
}
