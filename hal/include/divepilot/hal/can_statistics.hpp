#pragma once

#include <cstdint>

namespace divepilot::hal {

// Error frames counted by class (the classes of SocketCAN's CAN_ERR_* id bits, which are also the
// classes a CAN controller reports), so a fault log can say "12 lost-arbitration, 3 no-ACK".
struct CanErrorCounters {
  std::uint32_t tx_timeout{0};
  std::uint32_t lost_arbitration{0};
  std::uint32_t controller{0};   // controller state changes and controller overflows
  std::uint32_t protocol{0};     // bit, stuff, form, CRC-delimiter violations
  std::uint32_t transceiver{0};
  std::uint32_t no_ack{0};
  std::uint32_t bus_off{0};
  std::uint32_t bus_error{0};
  std::uint32_t restarted{0};
  std::uint32_t error_warning{0};  // entries into error-warning (either direction)
  std::uint32_t error_passive{0};  // entries into error-passive (either direction)
};

struct CanStatistics {
  std::uint32_t tx_frames{0};
  std::uint32_t tx_dropped{0};   // queue full (ENOBUFS/EAGAIN): dropped, never waited for
  std::uint32_t tx_failed{0};    // any other send failure (interface down included)
  std::uint32_t rx_frames{0};
  std::uint32_t rx_overflow{0};  // frames lost before we read them (SO_RXQ_OVFL, memory ring full)
  std::uint32_t error_frames{0};
  CanErrorCounters errors{};
};

}  // namespace divepilot::hal
