#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "divepilot/hal/can/message_definition.hpp"

namespace divepilot::hal::can {

// Bit-level access to one little-endian signal inside an 8-byte payload, and the scaling between
// raw integers and physical values. Pure functions: no allocation, no exceptions, no state.

using Payload = std::array<std::uint8_t, 8>;

enum class ValueStatus { kOk, kNotFinite, kBelowMin, kAboveMax };

[[nodiscard]] constexpr const char* to_string(ValueStatus s) noexcept {
  switch (s) {
    case ValueStatus::kOk: return "ok";
    case ValueStatus::kNotFinite: return "not finite";
    case ValueStatus::kBelowMin: return "below min";
    case ValueStatus::kAboveMax: return "above max";
  }
  return "?";
}

// Raw range the bit field can hold.
[[nodiscard]] constexpr std::int64_t raw_min(const SignalDefinition& s) noexcept {
  return s.is_signed ? -(std::int64_t{1} << (s.length - 1U)) : 0;
}
[[nodiscard]] constexpr std::int64_t raw_max(const SignalDefinition& s) noexcept {
  return s.is_signed ? (std::int64_t{1} << (s.length - 1U)) - 1 : (std::int64_t{1} << s.length) - 1;
}

constexpr void insert_raw(Payload& data, const SignalDefinition& s, std::int64_t raw) noexcept {
  const std::uint64_t field_mask = s.length >= 64U ? ~std::uint64_t{0} : (std::uint64_t{1} << s.length) - 1U;
  const std::uint64_t bits = static_cast<std::uint64_t>(raw) & field_mask;
  for (unsigned i = 0; i < s.length; ++i) {
    const unsigned pos = s.start_bit + i;
    const auto byte_mask = static_cast<std::uint8_t>(1U << (pos % 8U));
    if (((bits >> i) & 1U) != 0U) {
      data[pos / 8U] = static_cast<std::uint8_t>(data[pos / 8U] | byte_mask);
    } else {
      data[pos / 8U] = static_cast<std::uint8_t>(data[pos / 8U] & static_cast<std::uint8_t>(~byte_mask));
    }
  }
}

[[nodiscard]] constexpr std::int64_t extract_raw(const Payload& data, const SignalDefinition& s) noexcept {
  std::uint64_t bits = 0;
  for (unsigned i = 0; i < s.length; ++i) {
    const unsigned pos = s.start_bit + i;
    bits |= static_cast<std::uint64_t>((static_cast<unsigned>(data[pos / 8U]) >> (pos % 8U)) & 1U) << i;
  }
  if (s.is_signed && ((bits >> (s.length - 1U)) & 1U) != 0U) {
    bits |= ~((std::uint64_t{1} << s.length) - 1U);  // sign-extend
  }
  return static_cast<std::int64_t>(bits);
}

[[nodiscard]] constexpr double physical_from_raw(const SignalDefinition& s, std::int64_t raw) noexcept {
  return static_cast<double>(raw) * s.scale + s.offset;
}

// The range check every decoder and encoder applies: [min, max] of the table, finite only.
// The comparison allows half a raw step, so a value that rounds to the limit is accepted.
[[nodiscard]] constexpr ValueStatus check_physical(const SignalDefinition& s, double value) noexcept {
  if (!(value == value) || value - value != 0.0) return ValueStatus::kNotFinite;  // NaN, +-inf
  const double half_step = 0.5 * s.scale;
  if (value < s.min - half_step) return ValueStatus::kBelowMin;
  if (value > s.max + half_step) return ValueStatus::kAboveMax;
  return ValueStatus::kOk;
}

// Rounds to the nearest raw step. Rejects (does not clamp) values outside [min, max]: a command
// the autopilot did not limit is a bug to report, not to hide. Callers that want saturation use
// clamp_physical() first and count it.
[[nodiscard]] inline ValueStatus raw_from_physical(const SignalDefinition& s, double value, std::int64_t& raw) noexcept {
  const ValueStatus st = check_physical(s, value);
  if (st != ValueStatus::kOk) return st;
  double r = std::round((value - s.offset) / s.scale);
  // The table's [min, max] is inside the raw range (checked at compile time); guard anyway so a
  // rounding at the edge can never wrap.
  r = std::fmin(std::fmax(r, static_cast<double>(raw_min(s))), static_cast<double>(raw_max(s)));
  raw = static_cast<std::int64_t>(r);
  return ValueStatus::kOk;
}

[[nodiscard]] constexpr double clamp_physical(const SignalDefinition& s, double value) noexcept {
  return value < s.min ? s.min : (value > s.max ? s.max : value);
}

}  // namespace divepilot::hal::can
