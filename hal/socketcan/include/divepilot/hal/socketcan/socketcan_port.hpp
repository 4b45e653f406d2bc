#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "divepilot/hal/can/error_frame.hpp"
#include "divepilot/hal/can_frame.hpp"
#include "divepilot/hal/can_port.hpp"
#include "divepilot/hal/clock.hpp"

namespace divepilot::hal::socketcan {

enum class OpenStatus { kOk, kNoCanSupport, kNoSuchInterface, kNotCan, kSocketError };

// Where receive stamps come from. Kernel: the driver's arrival time (SO_TIMESTAMPNS), mapped onto
// the port's clock as `clock.now() - age`, so queueing delay in the socket is not hidden. Clock: the
// port clock at read time, for lockstep SIL runs that must log the same bits every time.
enum class TimestampSource { kKernel, kClock };

struct SocketCanOptions {
  TimestampSource timestamps{TimestampSource::kKernel};
};

// CAN_RAW on one named interface: non-blocking, kernel filters for exactly the ids this node
// consumes, every error class enabled (CAN_ERR_MASK) and counted, SO_RXQ_OVFL drop counter.
// Opening is start-up code (it may print, it is not on the cycle); send/receive/state are
// allocation-free and never block longer than receive()'s deadline.
class SocketCanPort final : public CanPort {
 public:
  static constexpr std::size_t kMaxFilters = 32;
  static constexpr std::size_t kErrorTextSize = 256;

  explicit SocketCanPort(const Clock& clock) noexcept : clock_{clock} {}
  ~SocketCanPort() override;

  // No filters: only error frames are received. More than kMaxFilters: refused (kSocketError),
  // never silently shortened. On failure error_text() is ONE line naming the interface and what
  // to do about it.
  [[nodiscard]] OpenStatus open(std::string_view interface, std::span<const CanFilter> filters,
                                SocketCanOptions options = {}) noexcept;
  [[nodiscard]] const char* error_text() const noexcept { return error_text_.data(); }
  [[nodiscard]] bool is_open() const noexcept { return fd_ >= 0; }

  SendStatus send(const CanFrame& frame) noexcept override;
  ReceiveStatus receive(CanFrame& out, Nanoseconds deadline) noexcept override;
  // Interface flags (SIOCGIFFLAGS: IFF_UP and IFF_RUNNING) combined with the fault-confinement state
  // learnt from error frames.
  BusState state() noexcept override;
  [[nodiscard]] CanStatistics statistics() const noexcept override { return stats_; }

 private:
  enum class ReadResult { kFrame, kConsumed, kNothing, kLinkDown, kError };  // kConsumed: error frame or ignored
  ReadResult read_one(CanFrame& out) noexcept;
  void close() noexcept;

  const Clock& clock_;
  int fd_{-1};
  int ifindex_{0};
  std::array<char, 16> ifname_{};
  SocketCanOptions options_{};
  can::ErrorFrameTracker errors_{};
  CanStatistics stats_{};
  bool link_down_seen_{false};
  std::array<char, kErrorTextSize> error_text_{};
};

}  // namespace divepilot::hal::socketcan
