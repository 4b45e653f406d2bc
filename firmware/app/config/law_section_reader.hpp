#pragma once
// A law's view of the configuration file (control/law_section.hpp) over the shared TOML reader:
// its keys are read below the law's table with the reader's checks, messages and --check --json
// record. The law's reader throws nothing, so the first failure is kept and thrown by rethrow()
// once the law has returned. Start-up code: allocates and throws.

#include <complex>
#include <optional>
#include <string>
#include <string_view>

#include "app/config/toml_reader.hpp"
#include "control/law_section.hpp"

namespace divepilot::app::config {

class LawSectionReader final : public control::LawSection {
 public:
  // `top` reads the whole file (dotted keys from its top); `section` is the law's table.
  LawSectionReader(TomlReader& top, std::string_view section) : top_(top), section_(section) {}

  void number(std::string_view key, double& value, double lo, double hi, std::string_view accepted) noexcept override;
  void number_or_word(std::string_view key, double& value, bool& is_word, std::string_view word, double lo, double hi,
                      std::string_view accepted) noexcept override;
  void integer(std::string_view key, int& value, int lo, int hi, std::string_view accepted) noexcept override;
  void numbers(std::string_view key, double* values, int n, double lo, double hi,
               std::string_view accepted) noexcept override;
  void poles(std::string_view key, std::complex<double>* poles, int n) noexcept override;
  void fail(std::string_view key, std::string_view reason, std::string_view accepted) noexcept override;

  /// Throws the first failure as ConfigError; nothing if every read succeeded.
  void rethrow() const;

 private:
  template <class F>
  void guarded(F&& read) noexcept;
  [[nodiscard]] std::string full_key(std::string_view key) const { return section_ + "." + std::string(key); }

  TomlReader& top_;
  std::string section_;
  std::optional<std::string> error_;
};

/// An array of exactly `n` numbers at `key` (dotted, from the top of `r`), each in [lo, hi]; an
/// absent key keeps `values[0..n)`. The value used is recorded.
void read_numbers(TomlReader& r, std::string_view key, double* values, int n, double lo, double hi,
                  std::string_view accepted);

/// Where a set of poles may lie: a law's closed loop may keep a pole at 0 (Cristi1990's sliding
/// direction), an observer's error must decay (every pole Re < 0).
enum class PoleHalfPlane { closed_left, open_left };

/// `n` poles at `key` (dotted, from the top of `r`), each a number or [re, im] pair, finite and in
/// `half_plane` (a pole with a positive real part is an unstable design: refused at load, not
/// flown); an absent key keeps `poles`. The value used is recorded.
void read_poles(TomlReader& r, std::string_view key, std::complex<double>* poles, int n,
                PoleHalfPlane half_plane = PoleHalfPlane::closed_left);

}  // namespace divepilot::app::config
