#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace divepilot::hal::can {

namespace detail {
constexpr std::array<std::uint8_t, 256> make_crc8_table(std::uint8_t polynomial) noexcept {
  std::array<std::uint8_t, 256> t{};
  for (std::size_t i = 0; i < t.size(); ++i) {
    auto c = static_cast<std::uint8_t>(i);
    for (int bit = 0; bit < 8; ++bit) {
      c = (c & 0x80U) != 0U ? static_cast<std::uint8_t>((c << 1U) ^ polynomial) : static_cast<std::uint8_t>(c << 1U);
    }
    t[i] = c;
  }
  return t;
}
inline constexpr std::array<std::uint8_t, 256> kCrc8J1850Table = make_crc8_table(0x1D);
}  // namespace detail

// CRC-8 SAE J1850: polynomial 0x1D (x^8+x^4+x^3+x^2+1), init 0xFF, no reflection, final XOR 0xFF;
// check value 0x4B over "123456789". The AUTOSAR E2E profile-1 CRC, Hamming distance 4 up to
// 119 data bits, which covers our longest protected payload (2 id bytes + 6 data bytes).
class Crc8J1850 {
 public:
  static constexpr std::uint8_t kPolynomial = 0x1D;
  static constexpr std::uint8_t kInit = 0xFF;
  static constexpr std::uint8_t kFinalXor = 0xFF;
  static constexpr std::uint8_t kCheck = 0x4B;

  // Streaming form so the COB-ID and the payload can be covered without copying them together.
  [[nodiscard]] static constexpr std::uint8_t update(std::uint8_t crc, std::span<const std::uint8_t> bytes) noexcept {
    for (const std::uint8_t b : bytes) crc = detail::kCrc8J1850Table[static_cast<std::uint8_t>(crc ^ b)];
    return crc;
  }
  [[nodiscard]] static constexpr std::uint8_t compute(std::span<const std::uint8_t> bytes) noexcept {
    return static_cast<std::uint8_t>(update(kInit, bytes) ^ kFinalXor);
  }

};

}  // namespace divepilot::hal::can
