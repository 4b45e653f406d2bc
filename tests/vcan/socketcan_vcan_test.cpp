#include <linux/can.h>
#include <linux/can/error.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <thread>

#include "divepilot/hal/can/error_frame.hpp"
#include "divepilot/hal/drivers/autopilot_devices.hpp"
#include "divepilot/hal/posix/monotonic_clock.hpp"
#include "divepilot/hal/socketcan/socketcan_port.hpp"

#include <CppUTest/TestHarness.h>

// Runs as root on vcan0 (tools/with-vcan provides it). Frames sent on one socket reach every other
// socket on the interface (vcan loopback), which is how two ports talk here.

using namespace divepilot::hal;
using namespace divepilot::hal::socketcan;
using namespace std::chrono_literals;
namespace ef = divepilot::hal::can::error_frame;

namespace {

constexpr const char* kIface = "vcan0";

CanFrame frame(std::uint32_t id, std::uint8_t dlc = 2, std::uint8_t fill = 0xA5) {
  CanFrame f{};
  f.id = id;
  f.dlc = dlc;
  for (std::uint8_t i = 0; i < dlc; ++i) f.data[i] = static_cast<std::uint8_t>(fill + i);
  return f;
}

void open_or_fail(SocketCanPort& port, std::span<const CanFilter> filters, SocketCanOptions options = {}) {
  const OpenStatus s = port.open(kIface, filters, options);
  CHECK_TEXT(s == OpenStatus::kOk, port.error_text());
}

// Sets vcan0 up or down the way `ip link set` does.
void set_link(bool up) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  CHECK(fd >= 0);
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, kIface, IFNAMSIZ - 1);
  CHECK(::ioctl(fd, SIOCGIFFLAGS, &ifr) == 0);
  if (up) {
    ifr.ifr_flags = static_cast<short>(ifr.ifr_flags | IFF_UP);
  } else {
    ifr.ifr_flags = static_cast<short>(ifr.ifr_flags & ~IFF_UP);
  }
  CHECK_TEXT(::ioctl(fd, SIOCSIFFLAGS, &ifr) == 0, "SIOCSIFFLAGS (needs root)");
  ::close(fd);
}

// A raw socket outside the HAL, to put frames on the bus that the HAL itself would refuse to send
// (error frames, extended ids): the kernel loops them back to the other sockets like a controller.
class RawInjector {
 public:
  RawInjector() {
    fd_ = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
    CHECK(fd_ >= 0);
    ifreq ifr{};
    std::strncpy(ifr.ifr_name, kIface, IFNAMSIZ - 1);
    CHECK(::ioctl(fd_, SIOCGIFINDEX, &ifr) == 0);
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    CHECK(::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0);
  }
  ~RawInjector() { ::close(fd_); }
  bool send(std::uint32_t can_id, std::array<std::uint8_t, 8> data = {}) {
    can_frame cf{};
    cf.can_id = can_id;
    cf.len = 8;
    std::memcpy(cf.data, data.data(), 8);
    return ::write(fd_, &cf, sizeof cf) == static_cast<ssize_t>(sizeof cf);
  }

 private:
  int fd_{-1};
};

}  // namespace

TEST_GROUP(VcanFilters) {
  posix::MonotonicClock clock;
};

TEST(VcanFilters, KernelFiltersPassOnlyTheConfiguredIds) {
  const std::array<CanFilter, 3> consumed{{{0x190, 0x7FF}, {0x1A0, 0x7FF}, {0x200, 0x780}}};
  SocketCanPort rx{clock};
  SocketCanPort tx{clock};
  open_or_fail(rx, consumed);
  open_or_fail(tx, {});
  for (std::uint32_t id : {0x080U, 0x18FU, 0x190U, 0x191U, 0x1A0U, 0x1FFU, 0x200U, 0x27FU, 0x280U, 0x7FFU}) {
    ENUMS_EQUAL_INT(SendStatus::kSent, tx.send(frame(id)));
  }
  RawInjector raw;
  CHECK(raw.send(CAN_EFF_FLAG | 0x190U));  // extended id with the same low bits: must not pass
  CHECK(raw.send(CAN_RTR_FLAG | 0x190U));  // remote frame: must not pass
  CanFrame got{};
  for (std::uint32_t id : {0x190U, 0x1A0U, 0x200U, 0x27FU}) {
    ENUMS_EQUAL_INT(ReceiveStatus::kFrame, rx.receive(got, clock.now() + 500ms));
    UNSIGNED_LONGS_EQUAL(id, got.id);
  }
  ENUMS_EQUAL_INT(ReceiveStatus::kTimeout, rx.receive(got, clock.now() + 100ms));
  ENUMS_EQUAL_INT(ReceiveStatus::kTimeout, tx.receive(got, clock.now() + 10ms));  // no filters: nothing
  UNSIGNED_LONGS_EQUAL(4, rx.statistics().rx_frames);
  UNSIGNED_LONGS_EQUAL(10, tx.statistics().tx_frames);
}

TEST_GROUP(VcanFrames) {
  posix::MonotonicClock clock;
};

TEST(VcanFrames, FramesArriveIntactWithStampsOnThePortClock) {
  const std::array<CanFilter, 1> all{{{0, 0}}};
  SocketCanPort rx{clock};
  SocketCanPort tx{clock};
  open_or_fail(rx, all);
  open_or_fail(tx, {});
  for (std::uint8_t dlc = 0; dlc <= 8; ++dlc) {
    const Nanoseconds before = clock.now();
    ENUMS_EQUAL_INT(SendStatus::kSent, tx.send(frame(0x100U + dlc, dlc, static_cast<std::uint8_t>(dlc * 16))));
    CanFrame got{};
    ENUMS_EQUAL_INT(ReceiveStatus::kFrame, rx.receive(got, clock.now() + 500ms));
    const Nanoseconds after = clock.now();
    UNSIGNED_LONGS_EQUAL(0x100U + dlc, got.id);
    UNSIGNED_LONGS_EQUAL(dlc, got.dlc);
    for (std::uint8_t i = 0; i < dlc; ++i) UNSIGNED_LONGS_EQUAL(dlc * 16 + i, got.data[i]);
    // Kernel stamp mapped onto CLOCK_MONOTONIC; allow 2 ms for the REALTIME/MONOTONIC sampling skew.
    CHECK(got.stamp >= before - 2ms);
    CHECK(got.stamp <= after);
  }
}

// SO_TIMESTAMPNS: the stamp is when the frame arrived, not when we read it.
TEST(VcanFrames, KernelStampShowsTimeSpentInTheSocketQueue) {
  const std::array<CanFilter, 1> all{{{0, 0}}};
  SocketCanPort rx{clock};
  SocketCanPort rx_clock{clock};
  SocketCanPort tx{clock};
  open_or_fail(rx, all);
  open_or_fail(rx_clock, all, {TimestampSource::kClock});
  open_or_fail(tx, {});
  const Nanoseconds sent = clock.now();
  ENUMS_EQUAL_INT(SendStatus::kSent, tx.send(frame(0x123)));
  // The frame waits in the queue on purpose (this sleep is the thing measured, not a guess at
  // anyone's readiness); the margins leave room for a guest descheduled on a loaded host.
  std::this_thread::sleep_for(300ms);
  CanFrame got{};
  ENUMS_EQUAL_INT(ReceiveStatus::kFrame, rx.receive(got, clock.now() + 500ms));
  const Nanoseconds read_at = clock.now();
  CHECK(read_at - got.stamp >= 300ms);
  CHECK(got.stamp - sent < 200ms);
  ENUMS_EQUAL_INT(ReceiveStatus::kFrame, rx_clock.receive(got, clock.now() + 500ms));
  CHECK(got.stamp >= read_at);  // the port clock at read time
}

TEST(VcanFrames, ReceiveWaitsForTheDeadlineAndNoLonger) {
  SocketCanPort rx{clock};
  const std::array<CanFilter, 1> all{{{0, 0}}};
  open_or_fail(rx, all);
  CanFrame got{};
  const Nanoseconds t0 = clock.now();
  ENUMS_EQUAL_INT(ReceiveStatus::kTimeout, rx.receive(got, t0 + 50ms));
  const Nanoseconds waited = clock.now() - t0;
  CHECK(waited >= 50ms);
  CHECK(waited < 5s);  // returns at its deadline, not never (the bound leaves room for a loaded host)
  ENUMS_EQUAL_INT(ReceiveStatus::kTimeout, rx.receive(got, t0));  // past deadline: a poll, no wait
}

// The kernel drops what does not fit the socket's receive buffer and says so in SO_RXQ_OVFL.
TEST(VcanFrames, ReceiveQueueOverflowIsCounted) {
  const std::array<CanFilter, 1> all{{{0, 0}}};
  SocketCanPort rx{clock};
  SocketCanPort tx{clock};
  open_or_fail(rx, all);
  open_or_fail(tx, {});
  std::uint32_t sent = 0;
  for (int i = 0; i < 20000; ++i) {
    if (tx.send(frame(0x321, 8)) == SendStatus::kSent) ++sent;
  }
  CanFrame got{};
  while (rx.receive(got, clock.now() + 20ms) == ReceiveStatus::kFrame) {
  }
  // The kernel stamps each queued frame with the drop count at the time it was queued, so the
  // losses become visible with the first frame queued after them.
  ENUMS_EQUAL_INT(SendStatus::kSent, tx.send(frame(0x322, 8)));
  ++sent;
  ENUMS_EQUAL_INT(ReceiveStatus::kFrame, rx.receive(got, clock.now() + 500ms));
  const CanStatistics s = rx.statistics();
  const std::string counts = "sent " + std::to_string(sent) + " dropped at send " + std::to_string(tx.statistics().tx_dropped) +
                             " received " + std::to_string(s.rx_frames) + " overflow " + std::to_string(s.rx_overflow);
  CHECK_TEXT(s.rx_overflow > 0, counts.c_str());
  // Every frame sent was either read or counted as lost (vcan delivers synchronously).
  UNSIGNED_LONGS_EQUAL(sent, s.rx_frames + s.rx_overflow);
  UNSIGNED_LONGS_EQUAL(20001, sent + tx.statistics().tx_dropped);
}

TEST_GROUP(VcanErrors) {
  posix::MonotonicClock clock;
};

// vcan has no controller, but an error frame written by another socket is delivered through the
// kernel's error-frame path (CAN_RAW_ERR_FILTER), exactly as a controller's would be.
TEST(VcanErrors, ErrorFramesAreCountedByClassAndBusStateReported) {
  const std::array<CanFilter, 1> all{{{0, 0}}};
  SocketCanPort port{clock};
  open_or_fail(port, all);
  RawInjector raw;
  std::array<std::uint8_t, 8> d{};
  CHECK(raw.send(CAN_ERR_FLAG | CAN_ERR_LOSTARB, d));
  d[1] = CAN_ERR_CRTL_TX_PASSIVE;
  CHECK(raw.send(CAN_ERR_FLAG | CAN_ERR_CRTL, d));
  CHECK(raw.send(0x190));  // a data frame after the errors, so receive() returns
  CanFrame got{};
  ENUMS_EQUAL_INT(ReceiveStatus::kFrame, port.receive(got, clock.now() + 500ms));
  UNSIGNED_LONGS_EQUAL(0x190, got.id);
  ENUMS_EQUAL_INT(BusState::kErrorPassive, port.state());
  d[1] = 0;
  CHECK(raw.send(CAN_ERR_FLAG | CAN_ERR_BUSOFF, d));
  ENUMS_EQUAL_INT(ReceiveStatus::kTimeout, port.receive(got, clock.now() + 100ms));
  ENUMS_EQUAL_INT(BusState::kBusOff, port.state());
  const CanStatistics s = port.statistics();
  UNSIGNED_LONGS_EQUAL(3, s.error_frames);
  UNSIGNED_LONGS_EQUAL(1, s.errors.lost_arbitration);
  UNSIGNED_LONGS_EQUAL(1, s.errors.error_passive);
  UNSIGNED_LONGS_EQUAL(1, s.errors.bus_off);
  UNSIGNED_LONGS_EQUAL(1, s.rx_frames);
}

TEST_GROUP(VcanLink) {
  posix::MonotonicClock clock;
  void teardown() override { set_link(true); }
};

TEST(VcanLink, InterfaceDownAndUpAreReported) {
  const std::array<CanFilter, 1> all{{{0, 0}}};
  SocketCanPort rx{clock};
  SocketCanPort tx{clock};
  open_or_fail(rx, all);
  open_or_fail(tx, {});
  ENUMS_EQUAL_INT(BusState::kErrorActive, rx.state());

  set_link(false);
  ENUMS_EQUAL_INT(BusState::kLinkDown, rx.state());
  ENUMS_EQUAL_INT(BusState::kLinkDown, tx.state());
  ENUMS_EQUAL_INT(SendStatus::kLinkDown, tx.send(frame(0x100)));
  UNSIGNED_LONGS_EQUAL(1, tx.statistics().tx_failed);
  CanFrame got{};
  ENUMS_EQUAL_INT(ReceiveStatus::kLinkDown, rx.receive(got, clock.now() + 200ms));  // sk_err = ENETDOWN

  set_link(true);
  ENUMS_EQUAL_INT(BusState::kErrorActive, rx.state());
  ENUMS_EQUAL_INT(SendStatus::kSent, tx.send(frame(0x101)));
  ENUMS_EQUAL_INT(ReceiveStatus::kFrame, rx.receive(got, clock.now() + 500ms));
  UNSIGNED_LONGS_EQUAL(0x101, got.id);
}

TEST(VcanLink, OpeningAnInterfaceThatIsDownSucceedsAndReportsDown) {
  set_link(false);
  SocketCanPort port{clock};
  open_or_fail(port, {});
  ENUMS_EQUAL_INT(BusState::kLinkDown, port.state());
  set_link(true);
  ENUMS_EQUAL_INT(BusState::kErrorActive, port.state());
}

TEST(VcanLink, MissingInterfaceGivesOneClearLine) {
  SocketCanPort port{clock};
  ENUMS_EQUAL_INT(OpenStatus::kNoSuchInterface, port.open("vcan9", {}));
  STRCMP_EQUAL("vcan9: no such CAN interface; create it with `ip link add dev vcan9 type vcan && ip link set up vcan9`, "
               "or run under tools/with-vcan",
               port.error_text());
}

TEST(VcanLink, NonCanInterfaceIsRefused) {
  SocketCanPort port{clock};
  ENUMS_EQUAL_INT(OpenStatus::kNotCan, port.open("lo", {}));
  CHECK(std::string(port.error_text()).rfind("lo: not a CAN interface", 0) == 0);
}

TEST_GROUP(VcanCycle) {
  posix::MonotonicClock clock;
};

// The autopilot's drivers over the real kernel: its port opened with AutopilotDevices::filters(),
// a device port answering each SYNC with the seven sensor/feedback frames plus traffic the autopilot
// must not see (other nodes' commands, heartbeats); every cycle completes with valid readings.
TEST(VcanCycle, AutopilotDevicesCompleteEveryCycleOverSocketCan) {
  using namespace divepilot::hal::drivers;
  AutopilotDevices ap;
  const auto filters = ap.filters();
  SocketCanPort ap_port{clock};
  open_or_fail(ap_port, filters);
  const std::array<CanFilter, 1> all{{{0, 0}}};
  SocketCanPort sim_port{clock};
  open_or_fail(sim_port, all);
  PressureSensorDevice pressure;
  AttitudeSensorDevice attitude;
  SternPlaneServoDevice servo;
  ThrusterDevice thruster;
  DownEchoSounderDevice echo_down;
  AheadEchoSounderDevice echo_ahead;
  SpeedLogDevice speed_log;
  SternPlaneServoCommandReceiver servo_commands;
  constexpr int kCycles = 20;
  for (int k = 0; k < kCycles; ++k) {
    ENUMS_EQUAL_INT(SendStatus::kSent, ap_port.send(ap.sync.next()));
    ap.begin_cycle();
    CanFrame in{};
    CanFrame f{};
    // The device side: wait for this cycle's SYNC, answer it.
    while (sim_port.receive(in, clock.now() + 500ms) == ReceiveStatus::kFrame) {
      if (sync_counter(in)) break;
      (void)servo_commands.handle(in);
    }
    CHECK(sync_counter(in).has_value());
    CHECK(pressure.encode({{}, 150'000.0 + k, 11.0, 0}, f).ok());
    (void)sim_port.send(f);
    (void)sim_port.send(heartbeat_frame(divepilot::hal::can::Node::kPressureSensor, NmtState::kOperational));
    CHECK(attitude.encode({{}, 0.01, 0.02, 0.03, 0}, f).ok());
    (void)sim_port.send(f);
    CHECK(servo.encode({{}, 0.05, 1.0, 0}, f).ok());
    (void)sim_port.send(f);
    CHECK(thruster.encode({{}, 1000.0, 5.0, 0}, f).ok());
    (void)sim_port.send(f);
    CHECK(echo_down.encode({{}, 12.0, 80.0, 0}, f).ok());
    (void)sim_port.send(f);
    CHECK(echo_ahead.encode({{}, 13.0, 80.0, 0}, f).ok());
    (void)sim_port.send(f);
    CHECK(speed_log.encode({{}, 1.5, 0}, f).ok());
    (void)sim_port.send(f);
    // The autopilot side: collect, then command.
    while (!ap.cycle_complete() && ap_port.receive(f, clock.now() + 500ms) == ReceiveStatus::kFrame) (void)ap.handle(f);
    CHECK(ap.cycle_complete());
    CHECK(ap.stern_servo.encode({{}, 0.01 * k}, f).ok());
    ENUMS_EQUAL_INT(SendStatus::kSent, ap_port.send(f));
  }
  CanFrame in{};
  while (sim_port.receive(in, clock.now() + 100ms) == ReceiveStatus::kFrame) (void)servo_commands.handle(in);
  UNSIGNED_LONGS_EQUAL(kCycles, ap.pressure.statistics().valid);
  UNSIGNED_LONGS_EQUAL(kCycles, ap.echo_ahead.statistics().valid);
  UNSIGNED_LONGS_EQUAL(kCycles, ap.speed_log.statistics().valid);
  UNSIGNED_LONGS_EQUAL(0, ap.unknown_frames());  // heartbeats never passed the kernel filter
  DOUBLES_EQUAL(150'000.0 + kCycles - 1, ap.pressure.latest().pressure_pa, 0.5);
  UNSIGNED_LONGS_EQUAL(kCycles, servo_commands.statistics().valid);
  UNSIGNED_LONGS_EQUAL(0, servo_commands.statistics().rejected());
}
