#pragma once
// Command-line checks every divepilot binary shares. CLI11's Range and PositiveNumber compare
// with < and >, which NaN passes ("--duration nan" never stopped), and its unsigned conversion
// takes "-5" as 2^64 - 5 (a seed that wraps): these validators run on the text first.

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

#include "divepilot/version.hpp"

namespace divepilot::app::cli {

/// --version: "NAME 0.1.0 (git <describe>)" on stdout, exit 0 (CLI11 throws CallForVersion, a
/// CLI::Success, which main() hands to app.exit).
inline void add_version_flag(CLI::App& app, const char* name) {
  app.set_version_flag("--version", version_line(name), "Print the version (project version and git describe) and exit");
}

/// A finite number within [lo, hi] (NaN and infinity refused, whatever the range).
inline CLI::Validator finite_range(double lo, double hi) {
  const std::string range = "[" + CLI::detail::to_string(lo) + " - " + CLI::detail::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
          return "value '" + text + "' is not a finite number (accepted: " + range + ")";
        }
        if (v < lo || v > hi) return "value " + text + " out of range (accepted: " + range + ")";
        return {};
      },
      "FLOAT in " + range, "finite_range");
}

/// A finite number > 0 (up to hi).
inline CLI::Validator finite_positive(double hi = 1e300) {
  return CLI::Validator(
      [hi](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
          return "value '" + text + "' is not a finite number (accepted: > 0)";
        }
        if (!(v > 0.0) || v > hi) return "value " + text + " out of range (accepted: > 0" + (hi < 1e300 ? ", <= " + CLI::detail::to_string(hi) : std::string()) + ")";
        return {};
      },
      "POSITIVE", "finite_positive");
}

/// Decimal digits only: an unsigned option given "-5" or "+5" or "0x10" is refused before the
/// conversion (which would wrap or reinterpret it).
inline const CLI::Validator kUnsignedDecimal(
    [](std::string& text) -> std::string {
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
        return "value '" + text + "' is not a non-negative decimal integer";
      }
      return {};
    },
    "UINT", "unsigned_decimal");

/// A non-negative decimal integer within [lo, hi] (the digits checked before the conversion).
inline CLI::Validator unsigned_range(std::uint64_t lo, std::uint64_t hi) {
  const std::string range = "[" + std::to_string(lo) + " - " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
          return "value '" + text + "' is not a non-negative decimal integer (accepted: " + range + ")";
        }
        errno = 0;
        const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
        if (errno == ERANGE || v < lo || v > hi) return "value " + text + " out of range (accepted: " + range + ")";
        return {};
      },
      "UINT in " + range, "unsigned_range");
}

}  // namespace divepilot::app::cli
