#pragma once
// How a control law reads its own configuration table, next to its code. The flight code has no
// parser and throws nothing, so a law names its keys through this interface and the application
// implements it over the project's TOML reader (app/config/law_section_reader.hpp), which checks
// each value, records it for --check --json, and reports the first failure in the one message
// format once the law's reader has returned (calls after a failure change nothing).
// Keys are relative to the law's table. Called at init only.

#include <complex>
#include <string_view>

namespace divepilot::control {

class LawSection {
 public:
  LawSection() = default;
  LawSection(const LawSection&) = delete;
  LawSection& operator=(const LawSection&) = delete;

  /// A number in [lo, hi]; an absent key keeps `value`. `accepted` is the range as messages say it.
  virtual void number(std::string_view key, double& value, double lo, double hi,
                      std::string_view accepted) noexcept = 0;
  /// A number in [lo, hi], or the string `word` (then `is_word` is set, `value` kept); absent keeps
  /// both.
  virtual void number_or_word(std::string_view key, double& value, bool& is_word, std::string_view word, double lo,
                              double hi, std::string_view accepted) noexcept = 0;
  virtual void integer(std::string_view key, int& value, int lo, int hi, std::string_view accepted) noexcept = 0;
  /// An array of exactly `n` numbers, each in [lo, hi]; absent keeps `values[0..n)`.
  virtual void numbers(std::string_view key, double* values, int n, double lo, double hi,
                       std::string_view accepted) noexcept = 0;
  /// `n` poles in 1/s, each a number or [re, im]; absent keeps `poles[0..n)`.
  virtual void poles(std::string_view key, std::complex<double>* poles, int n) noexcept = 0;
  /// A value read above that does not fit with another one.
  virtual void fail(std::string_view key, std::string_view reason, std::string_view accepted) noexcept = 0;

 protected:
  ~LawSection() = default;
};

}  // namespace divepilot::control
