#pragma once
// The low-priority logging thread: drains the cycle's SpscRing into a CSV file. The cycle only
// ever calls ring.push(); file I/O, formatting and flushing happen here, off the cycle thread.
// Start it before the cycle thread enters SCHED_FIFO so that it keeps normal scheduling.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <thread>

#include "app/spsc_ring.hpp"

namespace divepilot::app {

template <typename Record, std::size_t Capacity>
class LogWriter {
 public:
  using Ring = SpscRing<Record, Capacity>;
  // Writes one CSV row (with its newline) for one record.
  using FormatRow = void (*)(std::FILE*, const Record&);

  /// `out` stays owned by the caller and must outlive stop(). The header line is written at once.
  LogWriter(Ring& ring, std::FILE* out, const char* header, FormatRow format)
      : ring_(ring), out_(out), format_(format) {
    std::fputs(header, out_);
    std::fputc('\n', out_);
  }
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;
  ~LogWriter() { stop(); }

  void start() {
    running_.store(true, std::memory_order_release);
    thread_ = std::thread([this] { run(); });
  }

  /// Stops the thread after writing everything pushed so far, then flushes the file.
  void stop() {
    if (thread_.joinable()) {
      running_.store(false, std::memory_order_release);
      thread_.join();
    }
    drain();
    std::fflush(out_);
  }

  [[nodiscard]] std::uint64_t rows_written() const noexcept {
    return written_.load(std::memory_order_relaxed);
  }

 private:
  void run() {
    // Polling keeps the producer side free of any wake-up call; 10 ms is 1/2 cycle at 50 Hz
    // and the ring holds many seconds of records.
    while (running_.load(std::memory_order_acquire)) {
      if (drain() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  std::size_t drain() {
    std::size_t n = 0;
    Record r;
    while (ring_.pop(r)) {
      format_(out_, r);
      ++n;
    }
    if (n != 0) written_.fetch_add(n, std::memory_order_relaxed);
    return n;
  }

  Ring& ring_;
  std::FILE* out_;
  FormatRow format_;
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> written_{0};
  std::thread thread_;
};

}  // namespace divepilot::app
