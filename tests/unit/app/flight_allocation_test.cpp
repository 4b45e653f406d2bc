// After start-up the whole cycle -- HAL drivers, codecs, Autopilot::step, the
// frames out and the log push -- allocates nothing, over 10^4 cycles on the memory bus against a
// scripted device side that answers every SYNC and decodes every command.
// The window also covers the nodes' heartbeats and EMCYs coming in, AUTOPILOT_HEALTH
// every cycle, and the autopilot's own EMCYs: the gyro falls silent for 15 cycles every 500, so
// attitude_stale is raised and cleared 20 times (20 fault EMCYs and 20 error resets).
//
// Two counters: CppUTest's new-allocator hook (Debian's libCppUTest defines the global operator
// new itself and routes it through the current allocator, so a replacement operator new of ours
// would clash) sees every operator new/new[]; and, where tests/unit/alloc is present, its
// malloc-level counter sees everything else (malloc from C code, stdio buffers, ...).
//
// "No lock the logging thread can hold": the only object the cycle shares with the logging thread
// is the SpscRing, whose two indices are atomics that are lock-free on this target (asserted
// below, so a platform where they are not fails to compile). The memory bus has a mutex of its
// own, which the logging thread never touches.
#include <atomic>
#include <optional>
#include <cstddef>

#include "app/spsc_ring.hpp"
#include "flight_rig.hpp"
#include "cycle/fault_id.hpp"

#include "allocation_scope.hpp"

#include <CppUTest/TestHarness.h>

#if defined(DIVEPILOT_HAVE_MALLOC_COUNTER)
#include "allocation_counter.hpp"
#endif

static_assert(std::atomic<std::size_t>::is_always_lock_free, "the log ring's indices must be lock-free");

using namespace divepilot;

namespace {

// CppUTest's allocators (tests/support/allocation_scope.hpp) and, when the malloc-level
// counter of tests/unit/alloc is compiled in, glibc's malloc family too.
struct Counters {
  std::optional<test::AllocationScope> cpputest;
  std::size_t cpputest_allocations{0};
  long mallocs{0};

  void start() {
    cpputest.emplace();
#if defined(DIVEPILOT_HAVE_MALLOC_COUNTER)
    test::allocation_counter::start();
#endif
  }
  void stop() {
#if defined(DIVEPILOT_HAVE_MALLOC_COUNTER)
    mallocs = test::allocation_counter::stop();
#endif
    cpputest->stop();
    cpputest_allocations = cpputest->count();
  }
};

}  // namespace

TEST_GROUP(FlightCycleAllocation){};

TEST(FlightCycleAllocation, TenThousandCyclesAllocateNothing) {
  hal::memory::LockstepClock clock;
  test::FlightRig rig{clock};
  CHECK(rig.ok);
  rig.devices.send_setpoint = true;
  rig.devices.send_mode = true;
  constexpr int kCycles = 10'000;
  app::CycleRecord popped{};
  std::size_t records = 0;

  Counters counters;
  counters.start();
  constexpr int kEvery = 500;
  constexpr int kSilent = 15;  // 0.3 s: three times the 0.1 s staleness limit
  for (int k = 0; k < kCycles; ++k) {
    rig.devices.answering = (k % kEvery) >= 100 && (k % kEvery) < 100 + kSilent ? (test::ScriptedDevices::kAllDevices & ~0x02U) : test::ScriptedDevices::kAllDevices;
    if (k % 1000 == 7) {  // an echo sounder's error reset: decoded and stamped, no fault
      rig.devices.emcy_pending = true;
      rig.devices.emcy_slot = 5;
      rig.devices.emcy_code = 0;
    }
    (void)rig.step();
    // The logging thread's side, minus the file: keeps the ring from filling, so every push stores.
    while (rig.ring->pop(popped)) ++records;
  }
  rig.cycle->send_stop();
  rig.devices.service(rig.device_port);
  counters.stop();

  UNSIGNED_LONGS_EQUAL(0, counters.cpputest_allocations);
  LONGS_EQUAL(0, counters.mallocs);
  // The cycles really ran the whole path.
  const app::FlightStatistics& s = rig.cycle->statistics();
  UNSIGNED_LONGS_EQUAL(kCycles, s.cycles);
  UNSIGNED_LONGS_EQUAL(kCycles, records);
  UNSIGNED_LONGS_EQUAL(0, s.log_drops);
  constexpr int kEpisodes = kCycles / kEvery;
  UNSIGNED_LONGS_EQUAL(kEpisodes * kSilent, s.missed_frames);
  UNSIGNED_LONGS_EQUAL(kEpisodes, rig.cycle->emergencies().times_raised(safety::FaultId::attitude_stale));
  UNSIGNED_LONGS_EQUAL(kEpisodes, rig.devices.emcy_resets);
  UNSIGNED_LONGS_EQUAL(2 * kEpisodes, rig.devices.emcy_frames);
  UNSIGNED_LONGS_EQUAL(s.emergencies, rig.devices.emcy_frames);
  UNSIGNED_LONGS_EQUAL(kCycles + 1, rig.devices.health.statistics().valid);
  CHECK(rig.devices.heartbeats_sent >= 7 * (kCycles / 50) - 7 * kEpisodes);  // every node, 1 Hz
  DOUBLES_EQUAL(0.02 * 9007, rig.cycle->last_inputs().nodes[5].emcy_stamp_s, 1e-9);
  UNSIGNED_LONGS_EQUAL(kCycles, rig.devices.syncs);
  UNSIGNED_LONGS_EQUAL(kCycles + 1, rig.devices.servo_commands.statistics().valid);
  UNSIGNED_LONGS_EQUAL(kCycles + 1, rig.devices.thruster_commands.statistics().valid);
  UNSIGNED_LONGS_EQUAL(kCycles + 1, rig.devices.status.statistics().valid);
  UNSIGNED_LONGS_EQUAL(kCycles - 1, popped.cycle);
}

// The counters prove themselves: an allocation inside the window is seen.
TEST(FlightCycleAllocation, TheCountersSeeAnAllocation) {
  Counters counters;
  counters.start();
  auto* p = new int(3);
  delete p;
  counters.stop();
  UNSIGNED_LONGS_EQUAL(1, counters.cpputest_allocations);
#if defined(DIVEPILOT_HAVE_MALLOC_COUNTER)
  CHECK(counters.mallocs >= 1);
#endif
}
