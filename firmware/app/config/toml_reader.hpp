#pragma once
// The one strict TOML reader of the project: the flight binary's configuration (app/config,
// app_settings), the simulator's scenario and vehicle files (sil/physics) and the host tools all
// read through it, so every bad value is reported the same way:
//
//   FILE:LINE: key 'table.key' = VALUE: <reason>; accepted <range or values>
//
// (without " = VALUE" when the key is absent). Every key read is range-checked; finish() rejects
// the keys nobody read, so a misspelt key is an error instead of a silently ignored default.
// Keys may be dotted paths ("safety.depth.max_m", "mission.leg[2].depth_m") or single keys of a
// sub-table reader. When given a `resolved` table, every read records the value used (the file's
// or the default) there: what `--check --json` prints, so the Python tools read limits and laws
// from the binaries instead of re-reading TOML with copied defaults.
// Messages name the file a node was parsed from (its source region), so in a scenario merged from
// base files they point at the file that wrote the value. Start-up code: allocates and throws.

#include <initializer_list>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace divepilot::app::config {

// Carries one complete message in the format above (or "FILE: <reason>" for a file that cannot
// be read at all).
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TomlReader {
 public:
  // The reader refers to `table` (and its sub-readers to its nodes): the table must outlive them.
  TomlReader(const toml::table& table, std::string file, std::string prefix = {}, toml::table* resolved = nullptr);
  TomlReader(toml::table&& table, std::string file, std::string prefix = {}, toml::table* resolved = nullptr) = delete;

  // Reads and parses a file: a missing, unreadable, directory, zero-byte, binary (a NUL byte) or
  // non-TOML file is a ConfigError naming the file (and the line of a syntax error).
  [[nodiscard]] static toml::table parse_file(const std::string& path);
  // Same from text; `source` stands for the file in messages and in the nodes' source regions.
  [[nodiscard]] static toml::table parse_text(std::string_view text, const std::string& source);

  [[nodiscard]] bool has(std::string_view key) const;
  [[nodiscard]] std::vector<std::string> keys() const;

  // Numbers (integer or float in the file). `accepted` replaces the generated "lo .. hi" in messages
  // (to state a unit or a relation with another key).
  [[nodiscard]] double number(std::string_view key, double lo, double hi, std::string_view accepted = {});
  [[nodiscard]] double number_or(std::string_view key, double fallback, double lo, double hi,
                                 std::string_view accepted = {});
  [[nodiscard]] long long integer(std::string_view key, long long lo, long long hi, std::string_view accepted = {});
  [[nodiscard]] long long integer_or(std::string_view key, long long fallback, long long lo, long long hi,
                                     std::string_view accepted = {});
  [[nodiscard]] bool boolean_or(std::string_view key, bool fallback);
  [[nodiscard]] std::string text(std::string_view key);
  [[nodiscard]] std::string text_or(std::string_view key, std::string_view fallback);
  [[nodiscard]] std::string choice(std::string_view key, std::initializer_list<std::string_view> allowed);
  [[nodiscard]] std::string choice_or(std::string_view key, std::string_view fallback,
                                      std::initializer_list<std::string_view> allowed);
  // `reason` names what a string outside `allowed` is not (e.g. "not a law of this build").
  [[nodiscard]] std::string choice_or(std::string_view key, std::string_view fallback,
                                      const std::vector<std::string>& allowed,
                                      std::string_view reason = "not one of the accepted values");
  // Array of numbers, each in [lo, hi]; its size in [min_size, max_size].
  [[nodiscard]] std::vector<double> numbers(std::string_view key, std::size_t min_size, std::size_t max_size,
                                            double lo, double hi, std::string_view accepted = {});
  [[nodiscard]] std::optional<std::vector<double>> optional_numbers(std::string_view key, std::size_t min_size,
                                                                    std::size_t max_size, double lo, double hi,
                                                                    std::string_view accepted = {});
  [[nodiscard]] TomlReader table(std::string_view key);
  [[nodiscard]] std::optional<TomlReader> optional_table(std::string_view key);
  // Array of tables (e.g. [[mission.setpoint]]); each element gets its own reader.
  [[nodiscard]] std::vector<TomlReader> tables(std::string_view key);
  // Raw access (marks the key read) for shapes the helpers above do not cover.
  [[nodiscard]] const toml::array* array(std::string_view key);
  [[nodiscard]] const toml::node* node(std::string_view key);
  // A table that another reader owns (e.g. [app]): finish() does not report its keys.
  void skip(std::string_view key);

  // Throws ConfigError for the first key of this table (and of the sub-tables read through
  // dotted keys) that no call above read, listing the keys that are read there.
  void finish() const;

  // The message format above. `key` is relative to this reader; the value shown is the file's.
  [[nodiscard]] std::string message(std::string_view key, std::string_view reason, std::string_view accepted) const;
  [[noreturn]] void fail(std::string_view key, std::string_view reason, std::string_view accepted) const;
  [[nodiscard]] std::string location(std::string_view key) const;  // "file:line: key 'a.b'"
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  // The file that defines `key` (this table's, if the key is absent): relative paths in a value
  // are taken relative to its folder.
  [[nodiscard]] std::string defining_file(std::string_view key) const;
  [[nodiscard]] std::string full_key(std::string_view key) const;
  // A value as messages show it: "text" for a string, <table>, <array>, else its TOML form.
  [[nodiscard]] static std::string render(const toml::node& n);
  // "lo .. hi" as messages print numbers.
  [[nodiscard]] static std::string range(double lo, double hi);
  [[nodiscard]] static std::string number_text(double v);
  // "\"a\", \"b\"" as messages list accepted values.
  [[nodiscard]] static std::string quoted(const std::vector<std::string>& values);

  // Records the value used for `key` (double, std::int64_t, bool, std::string, toml::array) in the
  // resolved table; a no-op without one.
  template <class V>
  void record(std::string_view key, V value) {
    if (resolved_ == nullptr) return;
    std::string_view last;
    toml::table* t = resolved_parent(full_key(key), last);
    if (t != nullptr) t->insert_or_assign(last, std::move(value));
  }

 private:
  // The table of the resolved document that holds the last segment of `path` (made as needed);
  // nullptr for a path ending in an array index.
  toml::table* resolved_parent(const std::string& path, std::string_view& last);
  std::string record_path_;  // keeps `last` of resolved_parent() alive
  [[nodiscard]] const toml::node* lookup(std::string_view key) const;
  const toml::node* take(std::string_view key, bool required);
  double checked_number(std::string_view key, const toml::node& n, double lo, double hi,
                        std::string_view accepted) const;
  [[nodiscard]] std::string file_of(const toml::node& n) const;
  void check_unread(const toml::table& t, const std::string& path) const;

  const toml::table* table_;
  std::string file_;
  std::string prefix_;
  toml::table* resolved_;
  std::set<std::string, std::less<>> read_;   // keys present and read (relative dotted paths)
  mutable std::set<std::string, std::less<>> asked_;  // every key asked for, present or not
};

}  // namespace divepilot::app::config
