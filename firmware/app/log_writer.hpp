#pragma once
// The low-priority logging thread: drains the cycle's SpscRing into a CSV file and, optionally,
// the human-readable event lines of each record into a second stream (stderr in divepilot). The
// cycle only ever calls ring.push(); file I/O, formatting and flushing happen here, off the cycle
// thread. Start it before the cycle thread enters SCHED_FIFO so that it keeps normal scheduling.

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
  /// A null `out` writes no CSV (events only). `events`/`format_events`, when both set, get every
  /// record too (each record's event lines; most records have none), flushed after each drain.
  LogWriter(Ring& ring, std::FILE* out, const char* header, FormatRow format, std::FILE* events = nullptr,
            FormatRow format_events = nullptr)
      : ring_(ring), out_(out), format_(format), events_(format_events != nullptr ? events : nullptr),
        format_events_(format_events) {
    if (out_ != nullptr) {
      std::fputs(header, out_);
      std::fputc('\n', out_);
    }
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
    if (out_ != nullptr) std::fflush(out_);
  }

  /// Records drained (CSV rows when there is a CSV).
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
      if (out_ != nullptr) format_(out_, r);
      if (events_ != nullptr) format_events_(events_, r);
      ++n;
    }
    if (n != 0) {
      written_.fetch_add(n, std::memory_order_relaxed);
      if (events_ != nullptr) std::fflush(events_);
    }
    return n;
  }

  Ring& ring_;
  std::FILE* out_;
  FormatRow format_;
  std::FILE* events_;
  FormatRow format_events_;
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> written_{0};
  std::thread thread_;
};

}  // namespace divepilot::app
