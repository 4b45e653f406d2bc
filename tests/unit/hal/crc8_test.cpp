#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "divepilot/hal/can/crc8.hpp"
#include "divepilot/hal/can/message_codec.hpp"

#include <CppUTest/TestHarness.h>

using divepilot::hal::can::Crc8J1850;

namespace {
std::span<const std::uint8_t> bytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}
}  // namespace

TEST_GROUP(Crc8J1850){};

// The catalogued check value of CRC-8/SAE-J1850 (reveng): poly 0x1D, init 0xFF, xorout 0xFF.
TEST(Crc8J1850, CheckValueOver123456789Is0x4B) {
  UNSIGNED_LONGS_EQUAL(0x4B, Crc8J1850::compute(bytes("123456789")));
  static_assert(Crc8J1850::compute(std::array<std::uint8_t, 9>{'1', '2', '3', '4', '5', '6', '7', '8', '9'}) == 0x4B);
}

// AUTOSAR E2E specification's CRC-8 (SAE J1850) examples.
TEST(Crc8J1850, AutosarReferenceVectors) {
  UNSIGNED_LONGS_EQUAL(0x59, Crc8J1850::compute(std::array<std::uint8_t, 4>{0x00, 0x00, 0x00, 0x00}));
  UNSIGNED_LONGS_EQUAL(0x37, Crc8J1850::compute(std::array<std::uint8_t, 3>{0xF2, 0x01, 0x83}));
  UNSIGNED_LONGS_EQUAL(0x79, Crc8J1850::compute(std::array<std::uint8_t, 4>{0x0F, 0xAA, 0x00, 0x55}));
  UNSIGNED_LONGS_EQUAL(0xB8, Crc8J1850::compute(std::array<std::uint8_t, 4>{0x00, 0xFF, 0x55, 0x11}));
  UNSIGNED_LONGS_EQUAL(0xCB, Crc8J1850::compute(std::array<std::uint8_t, 9>{0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF}));
  UNSIGNED_LONGS_EQUAL(0x8C, Crc8J1850::compute(std::array<std::uint8_t, 3>{0x92, 0x6B, 0x55}));
  UNSIGNED_LONGS_EQUAL(0x74, Crc8J1850::compute(std::array<std::uint8_t, 4>{0xFF, 0xFF, 0xFF, 0xFF}));
}

TEST(Crc8J1850, StreamingEqualsOneShot) {
  const auto all = bytes("123456789");
  std::uint8_t crc = Crc8J1850::update(Crc8J1850::kInit, all.first(4));
  crc = Crc8J1850::update(crc, all.subspan(4));
  UNSIGNED_LONGS_EQUAL(0x4B, crc ^ Crc8J1850::kFinalXor);
}

// Every single-bit error in a full protected payload changes the CRC (true of any CRC, but it
// proves the frame CRC covers all bytes before the CRC byte and the COB-ID).
TEST(Crc8J1850, FrameCrcDetectsEverySingleBitFlipAndTheId) {
  divepilot::hal::can::Payload data{0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0xDE, 0x00};
  const std::uint8_t good = divepilot::hal::can::frame_crc(0x201, data, 8);
  for (unsigned bit = 0; bit < 56; ++bit) {
    auto flipped = data;
    flipped[bit / 8] = static_cast<std::uint8_t>(flipped[bit / 8] ^ (1U << (bit % 8)));
    CHECK(divepilot::hal::can::frame_crc(0x201, flipped, 8) != good);
  }
  for (unsigned bit = 0; bit < 11; ++bit) {
    CHECK(divepilot::hal::can::frame_crc(0x201U ^ (1U << bit), data, 8) != good);
  }
  // The CRC byte itself is not covered.
  data[7] = 0xFF;
  UNSIGNED_LONGS_EQUAL(good, divepilot::hal::can::frame_crc(0x201, data, 8));
}
