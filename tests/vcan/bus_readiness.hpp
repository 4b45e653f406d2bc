#pragma once
// Readiness and completion signals on a virtual CAN bus, for tests that start processes on it:
// nothing here guesses how long another process takes.
//  - A socket bound without filters (candump, a responder receiving every id) is listed in the
//    kernel's receive list for all identifiers, /proc/net/can/rcvlist_all; sockets with
//    CAN_RAW_FILTER (divepilot, divepilot-sim) are not, they report READY=1 instead.
//  - CAN_RAW sockets receive in bus order: once an end marker sent after the run has reached a
//    receiver, so has every earlier frame (candump -L flushes each line it writes).
#include <chrono>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "divepilot/hal/posix/monotonic_clock.hpp"
#include "divepilot/hal/socketcan/socketcan_port.hpp"

namespace divepilot::test {

// Heartbeat id of node 127: no device of the message set uses it (the SIL harness uses the same).
inline constexpr std::uint32_t kEndMarkId = 0x7FF;
// Generous: a process start in User-Mode Linux on a loaded 2-core host has taken over 10 s.
inline constexpr std::chrono::seconds kReadyTimeout{120};

inline int all_ids_receivers() {
  std::ifstream in("/proc/net/can/rcvlist_all");
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.size() >= 4 && line.compare(line.size() - 4, 4, " raw") == 0) ++n;
  }
  return n;
}

/// Until `count` all-ids receivers exist; false after kReadyTimeout.
inline bool wait_for_all_ids_receivers(int count) {
  const auto deadline = std::chrono::steady_clock::now() + kReadyTimeout;
  while (all_ids_receivers() < count) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // between looks at a /proc file
  }
  return true;
}

inline bool file_contains(const std::string& path, const std::string& text) {
  std::ifstream in(path, std::ios::binary);
  const std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return s.find(text) != std::string::npos;
}

/// Until `path` contains `text`; false after kReadyTimeout.
inline bool wait_for_text(const std::string& path, const std::string& text) {
  const auto deadline = std::chrono::steady_clock::now() + kReadyTimeout;
  while (!file_contains(path, text)) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

/// One frame with kEndMarkId and no data on `iface`, from a socket of its own.
inline bool send_end_mark(const char* iface) {
  hal::posix::MonotonicClock clock;
  hal::socketcan::SocketCanPort port{clock};
  if (port.open(iface, {}) != hal::socketcan::OpenStatus::kOk) return false;
  hal::CanFrame f{};
  f.id = kEndMarkId;
  f.dlc = 0;
  return port.send(f) == hal::SendStatus::kSent;
}

}  // namespace divepilot::test
