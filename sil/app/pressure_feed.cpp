#include "pressure_feed.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace divepilot::sil::app {

PressureFeed::~PressureFeed() {
  if (fd_ >= 0) ::close(fd_);
}

bool PressureFeed::open(const std::string& path, std::string& error) {
  if (path.size() >= sizeof(sockaddr_un::sun_path)) {
    error = "--pressure-feed " + path + ": path longer than a UNIX socket name allows";
    return false;
  }
  fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    error = std::string("--pressure-feed: socket: ") + std::strerror(errno);
    return false;
  }
  path_ = path;
  return true;
}

void PressureFeed::send_text(const char* text, std::size_t size) noexcept {
  if (fd_ < 0) return;
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, path_.c_str(), path_.size() + 1U);
  // MSG_DONTWAIT: a peer that stopped reading must not stall the simulator; it is counted.
  if (::sendto(fd_, text, size, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) < 0) ++failures_;
}

void PressureFeed::send(std::int64_t step, const hal::PressureReading& reading) noexcept {
  char line[96];
  const int n = std::snprintf(line, sizeof line, "%lld %.6f %u\n", static_cast<long long>(step), reading.pressure_pa,
                              static_cast<unsigned>(reading.device_status));
  if (n > 0) send_text(line, static_cast<std::size_t>(n));
}

void PressureFeed::send_end() noexcept { send_text("end\n", 4U); }

}  // namespace divepilot::sil::app
