#pragma once
// Readiness notification, the service manager's protocol (sd_notify(3)): a process started with
// NOTIFY_SOCKET in its environment sends "READY=1" as one datagram to that AF_UNIX socket once it
// can do its job. systemd's Type=notify services use it; so does the SIL harness, which starts each
// process only when the one before it has said it is ready (tools/lib/sil-guest). A socket name
// starting with '@' is in the abstract namespace.
//
// Written here rather than linking libsystemd: the protocol is one sendto() of a fixed string,
// and the flight binary is cross-built for aarch64, where libsystemd-dev would be one more
// foreign-architecture package for nothing.

#include <chrono>
#include <string>

namespace divepilot::hal::posix {

enum class NotifyStatus {
  kSent,           // the datagram went out
  kNotSupervised,  // NOTIFY_SOCKET is not set: nobody is listening, nothing to do
  kFailed,         // set, but the datagram could not be sent (error_text says why)
};

struct NotifyResult {
  NotifyStatus status{NotifyStatus::kNotSupervised};
  std::string error_text;
};

/// Sends `state` (e.g. "READY=1", "STOPPING=1") to $NOTIFY_SOCKET, if set.
NotifyResult notify_service(const char* state);

/// The harness side: a datagram socket a child process is given as its NOTIFY_SOCKET.
class ReadinessListener {
 public:
  enum class Wait {
    kReady,    // "READY=1" arrived
    kExited,   // the watched process ended first
    kTimeout,  // the deadline passed
    kError,    // the socket failed
  };

  ReadinessListener() = default;
  ReadinessListener(const ReadinessListener&) = delete;
  ReadinessListener& operator=(const ReadinessListener&) = delete;
  ~ReadinessListener();

  /// Binds a fresh socket in the abstract namespace (nothing left on disk). False on failure.
  bool open(std::string& error);
  /// The value to put in the child's NOTIFY_SOCKET ("@divepilot-notify-<pid>-<n>").
  [[nodiscard]] const std::string& address() const noexcept { return address_; }
  /// Waits for "READY=1" from anyone on this socket, at most `timeout`; if `pid` > 0, also
  /// returns kExited as soon as that child has exited (it is not reaped).
  Wait wait_ready(std::chrono::milliseconds timeout, int pid = -1);

 private:
  int fd_{-1};
  std::string address_;
};

}  // namespace divepilot::hal::posix
