#include <cstdint>

#include "app/spsc_ring.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::app::SpscRing;

TEST_GROUP(SpscRing){};

TEST(SpscRing, FifoOrderAndFullRingRefusesWithoutOverwriting) {
  SpscRing<int, 4> ring;
  for (int i = 0; i < 4; ++i) CHECK(ring.push(i));
  CHECK_FALSE(ring.push(99));
  LONGS_EQUAL(4, ring.size());
  int v = -1;
  for (int i = 0; i < 4; ++i) {
    CHECK(ring.pop(v));
    LONGS_EQUAL(i, v);
  }
  CHECK_FALSE(ring.pop(v));
  LONGS_EQUAL(3, v);  // a failed pop leaves the output alone
}

TEST(SpscRing, WrapsAroundManyTimes) {
  SpscRing<std::uint32_t, 8> ring;
  std::uint32_t next_out = 0;
  for (std::uint32_t i = 0; i < 1000; ++i) {
    CHECK(ring.push(i));
    while (ring.size() >= 5) {  // keeps between 4 and 5 records in flight across the wrap
      std::uint32_t v = 0;
      CHECK(ring.pop(v));
      LONGS_EQUAL(next_out++, v);
    }
  }
  LONGS_EQUAL(4, ring.size());
  LONGS_EQUAL(996, next_out);
}
