#pragma once
// Command-line checks every divepilot binary shares. CLI11's Range and PositiveNumber compare
// with < and >, which NaN passes ("--duration nan" never stopped), and its unsigned conversion
// takes "-5" as 2^64 - 5 (a seed that wraps): these validators run on the text first.

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "divepilot/version.hpp"

namespace divepilot::app::cli {

namespace detail {

// The whole text as a finite double, or nothing.
inline std::optional<double> finite_number(const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace detail

/// --version: "NAME 0.1.0 (git <describe>)" on stdout, exit 0 (CLI11 throws CallForVersion, a
/// CLI::Success, which parse hands to app.exit).
inline void add_version_flag(CLI::App& app, const char* name) {
  app.set_version_flag("--version", version_line(name), "Print the version (project version and git describe) and exit");
}

/// Parses the command line: nothing to go on with, else the exit status to return (0 after --help
/// or --version; 2 for a usage error, printed as the one line "NAME: message (see --help)").
inline std::optional<int> parse(CLI::App& app, int argc, char** argv, const char* name) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {  // CLI11's own exit codes (109, ...) are usage errors too
    std::fprintf(stderr, "%s: %s (see --help)\n", name, e.what());
    return 2;
  }
  return std::nullopt;
}

/// A finite number within [lo, hi] (NaN and infinity refused, whatever the range).
inline CLI::Validator finite_range(double lo, double hi) {
  const std::string range = "[" + CLI::detail::to_string(lo) + " - " + CLI::detail::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const auto v = detail::finite_number(text);
        if (!v) return "value '" + text + "' is not a finite number (accepted: " + range + ")";
        if (*v < lo || *v > hi) return "value " + text + " out of range (accepted: " + range + ")";
        return {};
      },
      "FLOAT in " + range, "finite_range");
}

/// A finite number > 0.
inline CLI::Validator finite_positive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto v = detail::finite_number(text);
        if (!v) return "value '" + text + "' is not a finite number (accepted: > 0)";
        if (!(*v > 0.0)) return "value " + text + " out of range (accepted: > 0)";
        return {};
      },
      "POSITIVE", "finite_positive");
}

/// A non-negative decimal integer within [lo, hi]: the digits are checked before the conversion,
/// which would wrap "-5" or reinterpret "0x10".
inline CLI::Validator unsigned_range(std::uint64_t lo = 0, std::uint64_t hi = std::numeric_limits<std::uint64_t>::max()) {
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
