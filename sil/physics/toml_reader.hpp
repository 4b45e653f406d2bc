#pragma once
// Strict reading of one TOML table: every key read is range-checked, and finish() rejects any key
// that was not read, so a misspelt key is an error instead of a silently ignored default.
// Messages name the file a node was parsed from (its source region), so in a scenario merged from
// base files (physics/scenario_document.hpp) they point at the file that wrote the value; `file`
// is the fallback for nodes without one.

#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "physics/config_error.hpp"

namespace divepilot::sil {

class TomlReader {
 public:
  TomlReader(const toml::table& table, std::string file, std::string prefix);

  // Parses a whole file (parse errors become ConfigError with file:line).
  [[nodiscard]] static toml::table parse_file(const std::string& path);

  [[nodiscard]] bool has(std::string_view key) const;
  [[nodiscard]] std::vector<std::string> keys() const;
  [[nodiscard]] double number(std::string_view key, double lo, double hi);
  [[nodiscard]] double number_or(std::string_view key, double fallback, double lo, double hi);
  [[nodiscard]] long long integer(std::string_view key, long long lo, long long hi);
  [[nodiscard]] long long integer_or(std::string_view key, long long fallback, long long lo, long long hi);
  [[nodiscard]] bool boolean_or(std::string_view key, bool fallback);
  [[nodiscard]] std::string text(std::string_view key);
  [[nodiscard]] std::string text_or(std::string_view key, std::string_view fallback);
  [[nodiscard]] std::string choice(std::string_view key, std::initializer_list<std::string_view> allowed);
  [[nodiscard]] std::string choice_or(std::string_view key, std::string_view fallback,
                                      std::initializer_list<std::string_view> allowed);
  // Array of numbers, each in [lo, hi]; size must be in [min_size, max_size].
  [[nodiscard]] std::vector<double> numbers(std::string_view key, std::size_t min_size, std::size_t max_size,
                                            double lo, double hi);
  [[nodiscard]] TomlReader table(std::string_view key);
  [[nodiscard]] std::optional<TomlReader> optional_table(std::string_view key);
  // Array of tables (e.g. [[mission.setpoint]]); each element gets its own reader.
  [[nodiscard]] std::vector<TomlReader> tables(std::string_view key);
  // Raw array access for shapes the helpers above do not cover (e.g. [[x, y], ...]).
  [[nodiscard]] const toml::array* array(std::string_view key);

  // Throws ConfigError naming every key of this table that no call above read.
  void finish() const;

  [[nodiscard]] std::string location(std::string_view key) const;  // "file:line: key 'a.b'"
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  // The file that defines `key` (this table's, if the key is absent): relative paths in a value
  // are taken relative to its folder.
  [[nodiscard]] std::string defining_file(std::string_view key) const;
  // A value as messages show it: "text" for a string, <table>, <array>, else its TOML form.
  [[nodiscard]] static std::string render(const toml::node& n);
  [[nodiscard]] std::string full_key(std::string_view key) const;
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;

 private:
  const toml::node* node(std::string_view key, bool required);
  double checked_number(std::string_view key, const toml::node& n, double lo, double hi) const;
  [[nodiscard]] std::string file_of(const toml::node& n) const;

  const toml::table* table_;
  std::string file_;
  std::string prefix_;
  std::set<std::string, std::less<>> read_;
};

}  // namespace divepilot::sil
