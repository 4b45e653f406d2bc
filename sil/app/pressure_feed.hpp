#pragma once
// --pressure-feed PATH: hands the pressure sensor model's output to an EXTERNAL pressure-sensor
// node (sil/peers/pressure_sensor.py, python-can) that plays the device on the bus instead of the
// emulator (--no-device pressure). The physics stays here; the peer only proves that a third-party
// CAN stack speaks the protocol. One UNIX datagram per control step, sent before that step's SYNC
// is awaited:  "<step> <pressure_pa> <status>\n"  (step k = time t_k), then "end\n".
// Datagrams keep their order and boundaries, so the peer reads record k for SYNC k. Sends are
// non-blocking and allocation-free; a missing peer only costs a counted failure.

#include <cstdint>
#include <string>

#include "divepilot/hal/device_data.hpp"

namespace divepilot::sil::app {

class PressureFeed {
 public:
  PressureFeed() = default;
  PressureFeed(const PressureFeed&) = delete;
  PressureFeed& operator=(const PressureFeed&) = delete;
  ~PressureFeed();

  // Opens the sending socket towards `path` (the peer binds it). False with a message on failure.
  [[nodiscard]] bool open(const std::string& path, std::string& error);
  [[nodiscard]] bool is_open() const noexcept { return fd_ >= 0; }
  void send(std::int64_t step, const hal::PressureReading& reading) noexcept;
  void send_end() noexcept;
  [[nodiscard]] std::uint32_t failures() const noexcept { return failures_; }

 private:
  void send_text(const char* text, std::size_t size) noexcept;
  int fd_{-1};
  std::string path_;
  std::uint32_t failures_{0};
};

}  // namespace divepilot::sil::app
