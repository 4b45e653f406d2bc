#include <array>
#include <chrono>
#include <cstdint>
#include <thread>

#include "divepilot/hal/memory/memory_bus.hpp"
#include "divepilot/hal/memory/memory_can_port.hpp"
#include "divepilot/hal/posix/monotonic_clock.hpp"

#include <CppUTest/TestHarness.h>

// Needs a second thread: built only natively, because qemu-aarch64 7.2 on our build machines hangs
// in thread creation (see tests/unit/hal/CMakeLists.txt).

using namespace divepilot::hal;
using namespace divepilot::hal::memory;
using namespace std::chrono_literals;

namespace {
constexpr std::array<CanFilter, 1> kAll{{{0, 0}}};
}  // namespace

TEST_GROUP(MemoryBusThreads) {
  MemoryBus bus;
};

// The deadline is on the port's clock: with a lockstep clock that is at or past it, receive never
// waits; with a wall clock it waits for a frame from another thread and returns it promptly.
TEST(MemoryBusThreads, ReceiveWaitsUntilAFrameOrTheDeadline) {
  posix::MonotonicClock wall;
  MemoryCanPort tx{bus, wall, kAll};
  MemoryCanPort rx{bus, wall, kAll};
  CanFrame got{};
  const Nanoseconds t0 = wall.now();
  ENUMS_EQUAL_INT(ReceiveStatus::kTimeout, rx.receive(got, t0 + 30ms));
  CHECK(wall.now() - t0 >= 30ms);

  std::thread sender{[&] {
    std::this_thread::sleep_for(20ms);
    CanFrame f{};
    f.id = 0x190;
    f.dlc = 1;
    f.data[0] = 7;
    (void)tx.send(f);
  }};
  const Nanoseconds t1 = wall.now();
  ENUMS_EQUAL_INT(ReceiveStatus::kFrame, rx.receive(got, t1 + 2s));
  sender.join();
  UNSIGNED_LONGS_EQUAL(7, got.data[0]);
  CHECK(wall.now() - t1 < 1s);
  CHECK(got.stamp >= t1 + 15ms);
}

