#include "divepilot/hal/socketcan/socketcan_port.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if_arp.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>

namespace divepilot::hal::socketcan {

namespace ef = can::error_frame;
static_assert(ef::kFlag == CAN_ERR_FLAG && ef::kTxTimeout == CAN_ERR_TX_TIMEOUT && ef::kLostArbitration == CAN_ERR_LOSTARB &&
              ef::kController == CAN_ERR_CRTL && ef::kProtocol == CAN_ERR_PROT && ef::kTransceiver == CAN_ERR_TRX &&
              ef::kNoAck == CAN_ERR_ACK && ef::kBusOff == CAN_ERR_BUSOFF && ef::kBusError == CAN_ERR_BUSERROR &&
              ef::kRestarted == CAN_ERR_RESTARTED);
static_assert(ef::kCtrlRxOverflow == CAN_ERR_CRTL_RX_OVERFLOW && ef::kCtrlTxOverflow == CAN_ERR_CRTL_TX_OVERFLOW &&
              ef::kCtrlRxWarning == CAN_ERR_CRTL_RX_WARNING && ef::kCtrlTxWarning == CAN_ERR_CRTL_TX_WARNING &&
              ef::kCtrlRxPassive == CAN_ERR_CRTL_RX_PASSIVE && ef::kCtrlTxPassive == CAN_ERR_CRTL_TX_PASSIVE &&
              ef::kCtrlActive == CAN_ERR_CRTL_ACTIVE);

namespace {

constexpr std::int64_t kNsPerSecond = 1'000'000'000;

std::int64_t to_ns(const timespec& ts) noexcept {
  return static_cast<std::int64_t>(ts.tv_sec) * kNsPerSecond + ts.tv_nsec;
}

bool fill_ifreq(ifreq& ifr, const std::array<char, 16>& name) noexcept {
  std::memset(&ifr, 0, sizeof ifr);
  static_assert(sizeof ifr.ifr_name == 16);
  std::memcpy(ifr.ifr_name, name.data(), name.size());
  return true;
}

}  // namespace

SocketCanPort::~SocketCanPort() { close(); }

void SocketCanPort::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

OpenStatus SocketCanPort::open(std::string_view interface, std::span<const CanFilter> filters,
                               SocketCanOptions options) noexcept {
  close();
  error_text_[0] = '\0';
  options_ = options;
  const int name_len = static_cast<int>(interface.size());
  if (interface.empty() || interface.size() >= ifname_.size()) {
    std::snprintf(error_text_.data(), error_text_.size(), "%.*s: not a valid interface name (1..15 characters)",
                  name_len, interface.data());
    return OpenStatus::kNoSuchInterface;
  }
  if (filters.size() > kMaxFilters) {
    std::snprintf(error_text_.data(), error_text_.size(), "%.*s: %zu CAN filters, at most %zu are supported",
                  name_len, interface.data(), filters.size(), kMaxFilters);
    return OpenStatus::kSocketError;
  }
  ifname_.fill('\0');
  std::memcpy(ifname_.data(), interface.data(), interface.size());
  const char* name = ifname_.data();

  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int e = errno;
    if (e == EAFNOSUPPORT || e == EPROTONOSUPPORT || e == ESOCKTNOSUPPORT) {
      std::snprintf(error_text_.data(), error_text_.size(),
                    "%s: this kernel has no CAN support (socket(AF_CAN, CAN_RAW): %s); load it with "
                    "`modprobe can-raw vcan`, or run under tools/with-vcan",
                    name, std::strerror(e));
      return OpenStatus::kNoCanSupport;
    }
    std::snprintf(error_text_.data(), error_text_.size(), "%s: cannot create a CAN_RAW socket: %s", name,
                  std::strerror(e));
    return OpenStatus::kSocketError;
  }
  fd_ = fd;

  ifreq ifr{};
  fill_ifreq(ifr, ifname_);
  if (::ioctl(fd_, SIOCGIFINDEX, &ifr) < 0) {
    const int e = errno;
    close();
    if (e == ENODEV) {
      std::snprintf(error_text_.data(), error_text_.size(),
                    "%s: no such CAN interface; create it with `ip link add dev %s type vcan && ip link set up %s`, "
                    "or run under tools/with-vcan",
                    name, name, name);
      return OpenStatus::kNoSuchInterface;
    }
    std::snprintf(error_text_.data(), error_text_.size(), "%s: cannot look up the interface: %s", name, std::strerror(e));
    return OpenStatus::kSocketError;
  }
  ifindex_ = ifr.ifr_ifindex;

  fill_ifreq(ifr, ifname_);
  if (::ioctl(fd_, SIOCGIFHWADDR, &ifr) == 0 && ifr.ifr_hwaddr.sa_family != ARPHRD_CAN) {
    close();
    std::snprintf(error_text_.data(), error_text_.size(),
                  "%s: not a CAN interface (link type %u); give the name of a can or vcan device", name,
                  static_cast<unsigned>(ifr.ifr_hwaddr.sa_family));
    return OpenStatus::kNotCan;
  }

  // Standard data frames only: EFF and RTR are in every mask and clear in every id.
  std::array<can_filter, kMaxFilters> kf{};
  std::size_t n = 0;
  for (const CanFilter& f : filters) {
    const std::uint32_t mask = f.mask & CAN_SFF_MASK;
    kf[n].can_id = f.id & mask;
    kf[n].can_mask = mask | CAN_EFF_FLAG | CAN_RTR_FLAG;
    ++n;
  }
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  const int on = 1;
  const bool ok = ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, n > 0 ? kf.data() : nullptr,
                               static_cast<socklen_t>(n * sizeof(can_filter))) == 0 &&
                  ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) == 0 &&
                  ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) == 0 &&
                  ::setsockopt(fd_, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on) == 0;
  if (!ok) {
    const int e = errno;
    close();
    std::snprintf(error_text_.data(), error_text_.size(), "%s: cannot configure the CAN socket: %s", name,
                  std::strerror(e));
    return OpenStatus::kSocketError;
  }

  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex_;
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) < 0) {
    const int e = errno;
    close();
    std::snprintf(error_text_.data(), error_text_.size(), "%s: cannot bind the CAN socket: %s", name, std::strerror(e));
    return OpenStatus::kSocketError;
  }
  stats_ = {};
  errors_ = {};
  link_down_seen_ = false;
  return OpenStatus::kOk;
}

SendStatus SocketCanPort::send(const CanFrame& frame) noexcept {
  if (!is_valid_classic_frame(frame)) return SendStatus::kInvalidFrame;
  if (fd_ < 0) return SendStatus::kError;
  can_frame cf{};
  cf.can_id = frame.id;
  cf.len = frame.dlc;
  std::memcpy(cf.data, frame.data.data(), frame.dlc);
  const ssize_t n = ::send(fd_, &cf, sizeof cf, MSG_DONTWAIT);
  if (n == static_cast<ssize_t>(sizeof cf)) {
    ++stats_.tx_frames;
    link_down_seen_ = false;
    return SendStatus::kSent;
  }
  const int e = n < 0 ? errno : EIO;
  // ENOBUFS is what a full CAN transmit queue gives even on a non-blocking socket; dropping the
  // frame keeps the cycle on time, and the next cycle sends fresh values anyway.
  if (e == ENOBUFS || e == EAGAIN || e == EWOULDBLOCK) {
    ++stats_.tx_dropped;
    return SendStatus::kQueueFull;
  }
  ++stats_.tx_failed;
  if (e == ENETDOWN || e == ENXIO || e == ENODEV) {
    link_down_seen_ = true;
    return SendStatus::kLinkDown;
  }
  return SendStatus::kError;
}

SocketCanPort::ReadResult SocketCanPort::read_one(CanFrame& out) noexcept {
  can_frame cf{};
  iovec iov{&cf, sizeof cf};
  alignas(cmsghdr) std::array<char, CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))> control{};
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control.data();
  msg.msg_controllen = control.size();
  const ssize_t n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n < 0) {
    const int e = errno;
    if (e == EAGAIN || e == EWOULDBLOCK || e == EINTR) return ReadResult::kNothing;
    if (e == ENETDOWN || e == ENXIO || e == ENODEV) {
      link_down_seen_ = true;
      return ReadResult::kLinkDown;
    }
    return ReadResult::kError;
  }
  if (n != static_cast<ssize_t>(sizeof cf)) return ReadResult::kConsumed;  // not a classic frame: ignore

  bool have_kernel_time = false;
  timespec kernel_time{};
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SCM_TIMESTAMPNS) {
      std::memcpy(&kernel_time, CMSG_DATA(c), sizeof kernel_time);
      have_kernel_time = true;
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      std::uint32_t dropped = 0;
      std::memcpy(&dropped, CMSG_DATA(c), sizeof dropped);
      // The kernel's running total for this socket, as it was when this frame was queued: losses
      // show up with the first frame queued after them.
      stats_.rx_overflow = dropped;
    }
  }

  if ((cf.can_id & CAN_ERR_FLAG) != 0U) {
    std::array<std::uint8_t, 8> data{};
    std::memcpy(data.data(), cf.data, data.size());
    errors_.apply(cf.can_id, data, stats_);
    return ReadResult::kConsumed;
  }
  if ((cf.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG)) != 0U || cf.len > CanFrame::kMaxDlc) return ReadResult::kConsumed;

  out.id = cf.can_id & CAN_SFF_MASK;
  out.dlc = cf.len;
  out.data = {};
  std::memcpy(out.data.data(), cf.data, cf.len);
  const Nanoseconds now = clock_.now();
  out.stamp = now;
  if (have_kernel_time && options_.timestamps == TimestampSource::kKernel) {
    timespec rt{};
    clock_gettime(CLOCK_REALTIME, &rt);
    const std::int64_t age = to_ns(rt) - to_ns(kernel_time);
    if (age > 0) out.stamp = now - Nanoseconds{age};
  }
  ++stats_.rx_frames;
  link_down_seen_ = false;
  return ReadResult::kFrame;
}

ReceiveStatus SocketCanPort::receive(CanFrame& out, Nanoseconds deadline) noexcept {
  if (fd_ < 0) return ReceiveStatus::kError;
  for (;;) {
    switch (read_one(out)) {
      case ReadResult::kFrame: return ReceiveStatus::kFrame;
      case ReadResult::kConsumed: continue;
      case ReadResult::kLinkDown: return ReceiveStatus::kLinkDown;
      case ReadResult::kError: return ReceiveStatus::kError;
      case ReadResult::kNothing: break;
    }
    // One wait of the remaining time: on a lockstep clock the remaining time never shrinks, so
    // the bound is one wait per frame, never a loop.
    const Nanoseconds remaining = deadline - clock_.now();
    if (remaining <= Nanoseconds{0}) return ReceiveStatus::kTimeout;
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(remaining.count() / kNsPerSecond);
    ts.tv_nsec = static_cast<long>(remaining.count() % kNsPerSecond);
    pollfd p{fd_, POLLIN, 0};
    const int r = ::ppoll(&p, 1, &ts, nullptr);
    if (r == 0) return ReceiveStatus::kTimeout;
    if (r < 0 && errno != EINTR) return ReceiveStatus::kError;
  }
}

BusState SocketCanPort::state() noexcept {
  if (fd_ < 0) return BusState::kLinkDown;
  ifreq ifr{};
  fill_ifreq(ifr, ifname_);
  if (::ioctl(fd_, SIOCGIFFLAGS, &ifr) < 0) return BusState::kLinkDown;  // interface removed
  const auto flags = static_cast<unsigned>(ifr.ifr_flags);
  const bool up = (flags & IFF_UP) != 0U;
  const bool running = (flags & IFF_RUNNING) != 0U;
  if (!up) return BusState::kLinkDown;
  // A CAN driver drops the carrier while bus-off; without a bus-off error frame it is a link problem.
  if (!running) return errors_.state() == BusState::kBusOff ? BusState::kBusOff : BusState::kLinkDown;
  return errors_.state();
}

}  // namespace divepilot::hal::socketcan
