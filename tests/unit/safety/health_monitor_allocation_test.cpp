// The health monitor allocates nothing per cycle: 10^5 updates over every kind of input event
// (nominal, stale, NaN, spikes, overruns, node silence) with every malloc counted. A binary of
// its own: the malloc-level counter of tests/unit/alloc replaces malloc for the whole executable.
#include <cmath>
#include <limits>

#include "allocation_counter.hpp"
#include "health_monitor_bench.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::safety;
using namespace divepilot::safety::test;
namespace counter = divepilot::test::allocation_counter;

TEST_GROUP(HealthMonitorAllocation){};

TEST(HealthMonitorAllocation, UpdateAllocatesNothing) {
  Bench b;
  b.start();
  counter::start();
  for (int k = 0; k < 100000; ++k) {
    const int phase = (k / 500) % 8;
    b.depth_m = phase == 1 && k % 7 == 0 ? 15.0 : 10.0 + 0.01 * (k % 100);
    b.pressure_on = phase != 2;
    b.pitch_rad = phase == 3 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    b.obs.plane_expected_rad = phase == 4 ? 0.2 : 0.0;
    b.rpm = phase == 5 ? 0.0 : 1500.0;
    b.heartbeat_on[0] = phase != 6;
    if (phase == 7 && k % 3 == 0) ++b.in.bus.overruns;
    b.step();
  }
  const long allocations = counter::stop();
  LONGS_EQUAL(0, allocations);
  CHECK(b.ever_raised != 0);  // the faults were exercised
}
