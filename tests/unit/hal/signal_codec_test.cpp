#include <cmath>
#include <cstdint>
#include <limits>

#include "divepilot/hal/can/signal_codec.hpp"

#include <CppUTest/TestHarness.h>

using namespace divepilot::hal::can;

namespace {
constexpr SignalDefinition kU12{"u12", 4, 12, false, 1, 0, 0, 4095, ""};
constexpr SignalDefinition kS16{"s16", 8, 16, true, 0.0001, 0, -3, 3, "rad"};
constexpr SignalDefinition kU40{"u40", 24, 40, false, 1, 0, 0, 1099511627775.0, ""};
constexpr SignalDefinition kOffset{"temp", 0, 8, false, 0.5, -40, -40, 87.5, "degC"};
}  // namespace

TEST_GROUP(SignalCodec){};

TEST(SignalCodec, LittleEndianBitPlacementAcrossBytes) {
  Payload d{};
  insert_raw(d, kU12, 0xABC);
  UNSIGNED_LONGS_EQUAL(0xC0, d[0]);  // low nibble of the value in the high nibble of byte 0
  UNSIGNED_LONGS_EQUAL(0xAB, d[1]);
  LONGS_EQUAL(0xABC, extract_raw(d, kU12));
}

TEST(SignalCodec, SignedValuesAreSignExtended) {
  Payload d{};
  insert_raw(d, kS16, -1);
  UNSIGNED_LONGS_EQUAL(0xFF, d[1]);
  UNSIGNED_LONGS_EQUAL(0xFF, d[2]);
  UNSIGNED_LONGS_EQUAL(0x00, d[3]);
  LONGS_EQUAL(-1, extract_raw(d, kS16));
  insert_raw(d, kS16, -32768);
  LONGS_EQUAL(-32768, extract_raw(d, kS16));
}

TEST(SignalCodec, InsertLeavesNeighbouringBitsAlone) {
  Payload d{};
  d.fill(0xFF);
  insert_raw(d, kU12, 0);
  UNSIGNED_LONGS_EQUAL(0x0F, d[0]);
  UNSIGNED_LONGS_EQUAL(0x00, d[1]);
  UNSIGNED_LONGS_EQUAL(0xFF, d[2]);
}

TEST(SignalCodec, FortyBitField) {
  Payload d{};
  insert_raw(d, kU40, 0xFFFFFFFFFFLL);
  LONGS_EQUAL(0xFFFFFFFFFFLL, extract_raw(d, kU40));
  UNSIGNED_LONGS_EQUAL(0, d[2]);
}

TEST(SignalCodec, PhysicalToRawRoundsToNearestStep) {
  std::int64_t raw = 0;
  ENUMS_EQUAL_INT(ValueStatus::kOk, raw_from_physical(kS16, 0.12346, raw));
  LONGS_EQUAL(1235, raw);
  ENUMS_EQUAL_INT(ValueStatus::kOk, raw_from_physical(kS16, -0.12344, raw));
  LONGS_EQUAL(-1234, raw);
  ENUMS_EQUAL_INT(ValueStatus::kOk, raw_from_physical(kOffset, -40.0, raw));
  LONGS_EQUAL(0, raw);
  ENUMS_EQUAL_INT(ValueStatus::kOk, raw_from_physical(kOffset, 20.0, raw));
  LONGS_EQUAL(120, raw);
  DOUBLES_EQUAL(20.0, physical_from_raw(kOffset, 120), 0.0);
}

TEST(SignalCodec, LimitsAcceptedOutsideRejectedNonFiniteRejected) {
  std::int64_t raw = 0;
  ENUMS_EQUAL_INT(ValueStatus::kOk, raw_from_physical(kS16, 3.0, raw));
  LONGS_EQUAL(30000, raw);
  ENUMS_EQUAL_INT(ValueStatus::kOk, raw_from_physical(kS16, -3.0, raw));
  LONGS_EQUAL(-30000, raw);
  ENUMS_EQUAL_INT(ValueStatus::kAboveMax, raw_from_physical(kS16, 3.0001, raw));
  ENUMS_EQUAL_INT(ValueStatus::kBelowMin, raw_from_physical(kS16, -3.0001, raw));
  ENUMS_EQUAL_INT(ValueStatus::kNotFinite, raw_from_physical(kS16, std::nan(""), raw));
  ENUMS_EQUAL_INT(ValueStatus::kNotFinite, raw_from_physical(kS16, std::numeric_limits<double>::infinity(), raw));
  ENUMS_EQUAL_INT(ValueStatus::kNotFinite, raw_from_physical(kS16, -std::numeric_limits<double>::infinity(), raw));
  DOUBLES_EQUAL(3.0, clamp_physical(kS16, 7.0), 0.0);
  DOUBLES_EQUAL(-3.0, clamp_physical(kS16, -7.0), 0.0);
}
