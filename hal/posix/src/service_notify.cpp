#include "divepilot/hal/posix/service_notify.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace divepilot::hal::posix {
namespace {

// Fills `addr` from a NOTIFY_SOCKET value; returns the address length, 0 if it does not fit.
socklen_t to_sockaddr(const std::string& name, sockaddr_un& addr) {
  addr = {};
  addr.sun_family = AF_UNIX;
  if (name.empty() || name.size() >= sizeof addr.sun_path) return 0;
  std::memcpy(addr.sun_path, name.data(), name.size());
  if (name[0] == '@') addr.sun_path[0] = '\0';  // abstract: no terminating NUL counts
  const std::size_t used = name[0] == '@' ? name.size() : name.size() + 1;
  return static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + used);
}

std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

bool child_exited(int pid) {
  siginfo_t info{};
  // WNOWAIT: look, do not reap; the caller still owns the child's exit status.
  if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0) return errno == ECHILD;
  return info.si_pid == pid;
}

}  // namespace

NotifyResult notify_service(const char* state) {
  const char* name = std::getenv("NOTIFY_SOCKET");
  if (name == nullptr || *name == '\0') return {NotifyStatus::kNotSupervised, {}};
  sockaddr_un addr{};
  const socklen_t len = to_sockaddr(name, addr);
  if (len == 0) return {NotifyStatus::kFailed, std::string("NOTIFY_SOCKET '") + name + "': not a usable socket name"};
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return {NotifyStatus::kFailed, errno_text("NOTIFY_SOCKET: socket")};
  const std::size_t n = std::strlen(state);
  const ssize_t sent = ::sendto(fd, state, n, MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&addr), len);
  NotifyResult r{NotifyStatus::kSent, {}};
  if (sent != static_cast<ssize_t>(n)) r = {NotifyStatus::kFailed, errno_text((std::string("NOTIFY_SOCKET '") + name + "'").c_str())};
  ::close(fd);
  return r;
}

ReadinessListener::~ReadinessListener() {
  if (fd_ >= 0) ::close(fd_);
}

bool ReadinessListener::open(std::string& error) {
  static std::atomic<unsigned> counter{0};
  address_ = "@divepilot-notify-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  sockaddr_un addr{};
  const socklen_t len = to_sockaddr(address_, addr);
  fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    error = errno_text("readiness socket");
    return false;
  }
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), len) != 0) {
    error = errno_text(("readiness socket " + address_).c_str());
    ::close(fd_);
    fd_ = -1;
    return false;
  }
  return true;
}

ReadinessListener::Wait ReadinessListener::wait_ready(std::chrono::milliseconds timeout, int pid) {
  using Clock = std::chrono::steady_clock;
  if (fd_ < 0) return Wait::kError;
  const Clock::time_point deadline = Clock::now() + timeout;
  // The datagram wakes poll at once; the slice only bounds how late a child's exit is noticed.
  constexpr std::chrono::milliseconds kExitCheck{20};
  for (;;) {
    if (pid > 0 && child_exited(pid)) return Wait::kExited;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return Wait::kTimeout;
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(pid > 0 ? std::min(left, kExitCheck).count() : left.count()));
    if (r < 0 && errno != EINTR) return Wait::kError;
    if (r <= 0) continue;
    char buf[4096];
    const ssize_t n = ::recv(fd_, buf, sizeof buf - 1, MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EAGAIN || errno == EINTR) continue;
      return Wait::kError;
    }
    buf[static_cast<std::size_t>(n)] = '\0';
    // A message is newline-separated assignments; READY=1 may come with others (STATUS=...).
    for (const char* line = buf; line != nullptr && *line != '\0';) {
      if (std::strncmp(line, "READY=1", 7) == 0 && (line[7] == '\n' || line[7] == '\0')) return Wait::kReady;
      line = std::strchr(line, '\n');
      if (line != nullptr) ++line;
    }
  }
}

}  // namespace divepilot::hal::posix
