#include <atomic>
#include <cstdint>
#include <thread>

#include "app/spsc_ring.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::app::SpscRing;

TEST_GROUP(SpscRingThreads){};

// A producer and a consumer thread: every value arrives exactly once and in order; the number
// pushed plus the number refused equals the number offered. (Also clean under -fsanitize=thread.)
TEST(SpscRingThreads, ProducerAndConsumerLoseNothingThatWasAccepted) {
  struct Record {
    std::uint64_t seq;
    double payload[6];
  };
  static SpscRing<Record, 256> ring;
  constexpr std::uint64_t kOffered = 200000;
  std::atomic<bool> done{false};
  std::uint64_t accepted = 0;  // producer's own counters, read only after join()
  std::uint64_t refused = 0;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kOffered; ++i) {
      Record r{accepted, {}};
      for (double& p : r.payload) p = static_cast<double>(accepted);
      if (ring.push(r)) {
        ++accepted;
      } else {
        ++refused;
      }
    }
    done.store(true, std::memory_order_release);
  });
  std::uint64_t received = 0;
  bool in_order = true;
  bool intact = true;
  for (;;) {
    Record r{};
    if (ring.pop(r)) {
      in_order = in_order && r.seq == received;
      for (double p : r.payload) intact = intact && p == static_cast<double>(r.seq);
      ++received;
    } else if (done.load(std::memory_order_acquire) && ring.size() == 0) {
      break;
    }
  }
  producer.join();
  CHECK(in_order);
  CHECK(intact);
  LONGS_EQUAL(kOffered, accepted + refused);
  LONGS_EQUAL(accepted, received);
}
