#include "physics/toml_reader.hpp"

#include <cmath>
#include <sstream>

namespace divepilot::sil {
namespace {

std::string line_of(const toml::node& n) {
  const auto& src = n.source();
  return src.begin.line > 0 ? std::to_string(src.begin.line) : "?";
}

std::string format_number(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

}  // namespace

std::string TomlReader::render(const toml::node& n) {
  std::ostringstream os;
  if (n.is_string()) {
    os << '"' << n.as_string()->get() << '"';
  } else if (n.is_table()) {
    os << "<table>";
  } else if (n.is_array()) {
    os << "<array>";
  } else {
    n.visit([&](auto&& v) { os << v; });
  }
  return os.str();
}

TomlReader::TomlReader(const toml::table& table, std::string file, std::string prefix)
    : table_(&table), file_(std::move(file)), prefix_(std::move(prefix)) {}

toml::table TomlReader::parse_file(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    if (b.line == 0) throw ConfigError(path + ": " + std::string(e.description()));
    throw ConfigError(path + ":" + std::to_string(b.line) + ": TOML syntax error: " + std::string(e.description()));
  }
}

std::string TomlReader::full_key(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

std::string TomlReader::file_of(const toml::node& n) const {
  const auto& path = n.source().path;
  return path && !path->empty() ? *path : file_;
}

std::string TomlReader::defining_file(std::string_view key) const {
  const toml::node* n = table_->get(key);
  return file_of(n ? *n : *table_);
}

std::string TomlReader::location(std::string_view key) const {
  const toml::node* n = table_->get(key);
  const toml::node& at = n ? *n : *table_;
  return file_of(at) + ":" + line_of(at) + ": key '" + full_key(key) + "'";
}

void TomlReader::fail(std::string_view key, const std::string& what) const {
  throw ConfigError(location(key) + " " + what);
}

bool TomlReader::has(std::string_view key) const { return table_->contains(key); }

std::vector<std::string> TomlReader::keys() const {
  std::vector<std::string> out;
  for (auto&& [k, v] : *table_) out.emplace_back(k.str());
  return out;
}

const toml::node* TomlReader::node(std::string_view key, bool required) {
  const toml::node* n = table_->get(key);
  if (n == nullptr) {
    if (required) fail(key, "is missing (required)");
    return nullptr;
  }
  read_.emplace(key);
  return n;
}

double TomlReader::checked_number(std::string_view key, const toml::node& n, double lo, double hi) const {
  if (!n.is_number()) fail(key, "= " + render(n) + " is not a number; allowed range [" + format_number(lo) + ", " + format_number(hi) + "]");
  const double v = n.value<double>().value_or(std::nan(""));
  if (!std::isfinite(v) || v < lo || v > hi) {
    fail(key, "= " + format_number(v) + " is out of range; allowed range [" + format_number(lo) + ", " +
                  format_number(hi) + "]");
  }
  return v;
}

double TomlReader::number(std::string_view key, double lo, double hi) {
  return checked_number(key, *node(key, true), lo, hi);
}

double TomlReader::number_or(std::string_view key, double fallback, double lo, double hi) {
  const toml::node* n = node(key, false);
  return n ? checked_number(key, *n, lo, hi) : fallback;
}

long long TomlReader::integer(std::string_view key, long long lo, long long hi) {
  const toml::node* n = node(key, true);
  if (!n->is_integer()) fail(key, "= " + render(*n) + " is not an integer; allowed range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  const long long v = n->as_integer()->get();
  if (v < lo || v > hi) {
    fail(key, "= " + std::to_string(v) + " is out of range; allowed range [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
  }
  return v;
}

long long TomlReader::integer_or(std::string_view key, long long fallback, long long lo, long long hi) {
  return has(key) ? integer(key, lo, hi) : fallback;
}

bool TomlReader::boolean_or(std::string_view key, bool fallback) {
  const toml::node* n = node(key, false);
  if (!n) return fallback;
  if (!n->is_boolean()) fail(key, "= " + render(*n) + " is not a boolean; allowed: true, false");
  return n->as_boolean()->get();
}

std::string TomlReader::text(std::string_view key) {
  const toml::node* n = node(key, true);
  if (!n->is_string()) fail(key, "= " + render(*n) + " is not a string");
  return n->as_string()->get();
}

std::string TomlReader::text_or(std::string_view key, std::string_view fallback) {
  return has(key) ? text(key) : std::string(fallback);
}

std::string TomlReader::choice(std::string_view key, std::initializer_list<std::string_view> allowed) {
  const std::string v = text(key);
  std::string list;
  for (auto a : allowed) {
    if (a == v) return v;
    list += (list.empty() ? "" : ", ") + std::string("\"") + std::string(a) + "\"";
  }
  fail(key, "= \"" + v + "\" is not allowed; allowed values: " + list);
}

std::string TomlReader::choice_or(std::string_view key, std::string_view fallback,
                                  std::initializer_list<std::string_view> allowed) {
  return has(key) ? choice(key, allowed) : std::string(fallback);
}

std::vector<double> TomlReader::numbers(std::string_view key, std::size_t min_size, std::size_t max_size,
                                        double lo, double hi) {
  const toml::node* n = node(key, true);
  const toml::array* a = n->as_array();
  if (!a) fail(key, "= " + render(*n) + " is not an array of numbers");
  if (a->size() < min_size || a->size() > max_size) {
    fail(key, "has " + std::to_string(a->size()) + " elements; allowed " + std::to_string(min_size) + " to " +
                  std::to_string(max_size));
  }
  std::vector<double> out;
  out.reserve(a->size());
  for (std::size_t i = 0; i < a->size(); ++i) {
    out.push_back(checked_number(std::string(key) + "[" + std::to_string(i) + "]", *a->get(i), lo, hi));
  }
  return out;
}

TomlReader TomlReader::table(std::string_view key) {
  const toml::node* n = node(key, true);
  if (!n->is_table()) fail(key, "= " + render(*n) + " is not a table");
  return TomlReader(*n->as_table(), file_, full_key(key));
}

std::optional<TomlReader> TomlReader::optional_table(std::string_view key) {
  if (!has(key)) return std::nullopt;
  return table(key);
}

std::vector<TomlReader> TomlReader::tables(std::string_view key) {
  std::vector<TomlReader> out;
  const toml::node* n = node(key, false);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "is not an array of tables");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table* t = a->get(i)->as_table();
    if (!t) fail(key, "element " + std::to_string(i) + " is not a table");
    out.emplace_back(*t, file_, full_key(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

const toml::array* TomlReader::array(std::string_view key) {
  const toml::node* n = node(key, false);
  if (!n) return nullptr;
  if (!n->is_array()) fail(key, "= " + render(*n) + " is not an array");
  return n->as_array();
}

void TomlReader::finish() const {
  std::string unknown;
  std::string first_at;
  for (auto&& [k, v] : *table_) {
    if (read_.find(k.str()) == read_.end()) {
      if (unknown.empty()) first_at = file_of(v) + ":" + line_of(v);
      unknown += (unknown.empty() ? "'" : ", '") + full_key(k.str()) + "'";
    }
  }
  if (!unknown.empty()) throw ConfigError(first_at + ": unknown key(s) " + unknown);
}

}  // namespace divepilot::sil
