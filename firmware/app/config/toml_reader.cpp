#include "app/config/toml_reader.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace divepilot::app::config {
namespace {

std::string line_of(const toml::node& n) {
  const auto& src = n.source();
  return src.begin.line > 0 ? std::to_string(src.begin.line) : "1";
}

std::string quoted_list(std::initializer_list<std::string_view> allowed) {
  return TomlReader::quoted(std::vector<std::string>(allowed.begin(), allowed.end()));
}

}  // namespace

std::string TomlReader::number_text(double v) {
  std::ostringstream os;
  os.precision(10);  // 0.03, not 0.029999999999999999
  os << v;
  return os.str();
}

std::string TomlReader::range(double lo, double hi) { return number_text(lo) + " .. " + number_text(hi); }

std::string TomlReader::render(const toml::node& n) {
  std::ostringstream os;
  if (const auto* s = n.as_string()) {
    os << '"' << s->get() << '"';
  } else if (n.is_table()) {
    os << "<table>";
  } else if (const auto* a = n.as_array()) {
    // Short arrays as written ([0, 5]); a long one would drown the message.
    std::string text = "[";
    for (std::size_t i = 0; i < a->size(); ++i) text += (i == 0 ? "" : ", ") + render(*a->get(i));
    text += "]";
    os << (text.size() <= 60 ? text : "<array of " + std::to_string(a->size()) + ">");
  } else if (const auto* d = n.as_floating_point()) {
    os << number_text(d->get());
  } else {
    n.visit([&](auto&& v) { os << v; });
  }
  return os.str();
}

TomlReader::TomlReader(const toml::table& table, std::string file, std::string prefix, toml::table* resolved)
    : table_(&table), file_(std::move(file)), prefix_(std::move(prefix)), resolved_(resolved) {}

toml::table TomlReader::parse_text(std::string_view text, const std::string& source) {
  if (text.find('\0') != std::string_view::npos) {
    throw ConfigError(source + ": a binary file, not TOML (a NUL byte at offset " +
                      std::to_string(text.find('\0')) + ")");
  }
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    if (b.line == 0) throw ConfigError(source + ": not TOML: " + std::string(e.description()));
    throw ConfigError(source + ":" + std::to_string(b.line) + ": TOML syntax error: " + std::string(e.description()));
  }
}

toml::table TomlReader::parse_file(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw ConfigError("an empty file name; accepted the path of a TOML file");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw ConfigError(path + ": no such file");
  if (fs::is_directory(st)) throw ConfigError(path + ": a directory, not a TOML file");
  if (!fs::is_regular_file(st)) throw ConfigError(path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot be read: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  // Zero bytes is a file that was never written (a failed copy), not a choice of all defaults;
  // a file of comments only is a choice and is accepted.
  if (text.str().empty()) throw ConfigError(path + ": the file is empty; accepted a TOML file");
  return parse_text(text.str(), path);
}

std::string TomlReader::full_key(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

std::string TomlReader::file_of(const toml::node& n) const {
  const auto& path = n.source().path;
  return path && !path->empty() ? *path : file_;
}

const toml::node* TomlReader::lookup(std::string_view key) const {
  // A plain key is looked up as written (it may contain characters at_path would parse).
  if (key.find_first_of(".[") == std::string_view::npos) return table_->get(key);
  return table_->at_path(key).node();
}

std::string TomlReader::defining_file(std::string_view key) const {
  const toml::node* n = lookup(key);
  return file_of(n ? *n : *table_);
}

std::string TomlReader::location(std::string_view key) const {
  const toml::node* n = lookup(key);
  const toml::node& at = n ? *n : *table_;
  return file_of(at) + ":" + line_of(at) + ": key '" + full_key(key) + "'";
}

std::string TomlReader::message(std::string_view key, std::string_view reason, std::string_view accepted) const {
  const toml::node* n = lookup(key);
  std::string m = location(key);
  if (n != nullptr && !n->is_table()) m += " = " + render(*n);  // a table's lines say more than <table>
  m += ": " + std::string(reason);
  if (!accepted.empty()) m += "; accepted " + std::string(accepted);
  return m;
}

void TomlReader::fail(std::string_view key, std::string_view reason, std::string_view accepted) const {
  throw ConfigError(message(key, reason, accepted));
}

bool TomlReader::has(std::string_view key) const {
  asked_.emplace(key);  // a key asked about is a key of this table, for the unknown-key message
  return lookup(key) != nullptr;
}

std::vector<std::string> TomlReader::keys() const {
  std::vector<std::string> out;
  for (auto&& [k, v] : *table_) out.emplace_back(k.str());
  return out;
}

const toml::node* TomlReader::take(std::string_view key, bool required) {
  asked_.emplace(key);
  const toml::node* n = lookup(key);
  if (n == nullptr) {
    if (required) fail(key, "missing (required)", {});
    return nullptr;
  }
  read_.emplace(key);
  return n;
}

const toml::node* TomlReader::node(std::string_view key) { return take(key, false); }

void TomlReader::skip(std::string_view key) {
  asked_.emplace(key);
  read_.emplace(key);
}

double TomlReader::checked_number(std::string_view key, const toml::node& n, double lo, double hi,
                                  std::string_view accepted) const {
  const std::string acc = accepted.empty() ? range(lo, hi) : std::string(accepted);
  if (!n.is_number()) fail(key, "not a number", acc);
  const double v = n.value<double>().value_or(std::nan(""));
  if (!std::isfinite(v)) fail(key, "not a finite number", acc);
  if (v < lo || v > hi) fail(key, "out of range", acc);
  return v;
}

double TomlReader::number(std::string_view key, double lo, double hi, std::string_view accepted) {
  if (!has(key)) fail(key, "missing (required)", accepted.empty() ? range(lo, hi) : std::string(accepted));
  const double v = checked_number(key, *take(key, true), lo, hi, accepted);
  record(key, v);
  return v;
}

double TomlReader::number_or(std::string_view key, double fallback, double lo, double hi, std::string_view accepted) {
  const toml::node* n = take(key, false);
  const double v = n ? checked_number(key, *n, lo, hi, accepted) : fallback;
  record(key, v);
  return v;
}

long long TomlReader::integer(std::string_view key, long long lo, long long hi, std::string_view accepted) {
  const std::string acc =
      accepted.empty() ? "an integer " + std::to_string(lo) + " .. " + std::to_string(hi) : std::string(accepted);
  if (!has(key)) fail(key, "missing (required)", acc);
  const toml::node* n = take(key, true);
  if (!n->is_integer()) fail(key, "not an integer", acc);
  const long long v = n->as_integer()->get();
  if (v < lo || v > hi) fail(key, "out of range", acc);
  record(key, static_cast<std::int64_t>(v));
  return v;
}

long long TomlReader::integer_or(std::string_view key, long long fallback, long long lo, long long hi,
                                 std::string_view accepted) {
  if (has(key)) return integer(key, lo, hi, accepted);
  asked_.emplace(key);
  record(key, static_cast<std::int64_t>(fallback));
  return fallback;
}

bool TomlReader::boolean_or(std::string_view key, bool fallback) {
  const toml::node* n = take(key, false);
  if (n != nullptr && !n->is_boolean()) fail(key, "not a boolean", "true, false");
  const bool v = n ? n->as_boolean()->get() : fallback;
  record(key, v);
  return v;
}

std::string TomlReader::text(std::string_view key) {
  if (!has(key)) fail(key, "missing (required)", "a quoted string");
  const toml::node* n = take(key, true);
  if (!n->is_string()) fail(key, "not a string", "a quoted string");
  record(key, n->as_string()->get());
  return n->as_string()->get();
}

std::string TomlReader::text_or(std::string_view key, std::string_view fallback) {
  if (has(key)) return text(key);
  asked_.emplace(key);
  record(key, std::string(fallback));
  return std::string(fallback);
}

std::string TomlReader::choice(std::string_view key, std::initializer_list<std::string_view> allowed) {
  if (!has(key)) fail(key, "missing (required)", quoted_list(allowed));
  const toml::node* n = take(key, true);
  if (n->is_string()) {
    for (auto a : allowed) {
      if (a == n->as_string()->get()) {
        record(key, std::string(a));
        return std::string(a);
      }
    }
  }
  fail(key, n->is_string() ? "not one of the accepted values" : "not a string", quoted_list(allowed));
}

std::string TomlReader::choice_or(std::string_view key, std::string_view fallback,
                                  std::initializer_list<std::string_view> allowed) {
  if (has(key)) return choice(key, allowed);
  asked_.emplace(key);
  record(key, std::string(fallback));
  return std::string(fallback);
}

std::string TomlReader::choice_or(std::string_view key, std::string_view fallback,
                                  const std::vector<std::string>& allowed, std::string_view reason) {
  const toml::node* n = take(key, false);
  if (n == nullptr) {
    record(key, std::string(fallback));
    return std::string(fallback);
  }
  for (const auto& a : allowed) {
    if (n->is_string() && a == n->as_string()->get()) {
      record(key, a);
      return a;
    }
  }
  fail(key, n->is_string() ? reason : "not a string", quoted(allowed));
}

std::string TomlReader::quoted(const std::vector<std::string>& values) {
  std::string list;
  for (const auto& a : values) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  return list;
}

std::optional<std::vector<double>> TomlReader::optional_numbers(std::string_view key, std::size_t min_size,
                                                                std::size_t max_size, double lo, double hi,
                                                                std::string_view accepted) {
  if (!has(key)) {
    asked_.emplace(key);
    return std::nullopt;
  }
  return numbers(key, min_size, max_size, lo, hi, accepted);
}

std::vector<double> TomlReader::numbers(std::string_view key, std::size_t min_size, std::size_t max_size, double lo,
                                        double hi, std::string_view accepted) {
  const std::string count = min_size == max_size
                                ? std::to_string(min_size)
                                : std::to_string(min_size) + " to " + std::to_string(max_size);
  const std::string acc =
      accepted.empty() ? "an array of " + count + " numbers, each " + range(lo, hi) : std::string(accepted);
  if (!has(key)) fail(key, "missing (required)", acc);
  const toml::node* n = take(key, true);
  const toml::array* a = n->as_array();
  if (a == nullptr) fail(key, "not an array", acc);
  if (a->size() < min_size || a->size() > max_size) {
    fail(key, "has " + std::to_string(a->size()) + " elements", acc);
  }
  std::vector<double> out;
  out.reserve(a->size());
  toml::array shown;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    const std::string which = "element " + std::to_string(i);
    if (!e.is_number()) fail(key, which + " is not a number", acc);
    const double v = e.value<double>().value_or(std::nan(""));
    if (!std::isfinite(v) || v < lo || v > hi) fail(key, which + " = " + render(e) + " is out of range", acc);
    out.push_back(v);
    shown.push_back(v);
  }
  record(key, std::move(shown));
  return out;
}

TomlReader TomlReader::table(std::string_view key) {
  if (!has(key)) fail(key, "missing (required)", "a table [" + full_key(key) + "]");
  const toml::node* n = take(key, true);
  if (!n->is_table()) fail(key, "not a table", "a table [" + full_key(key) + "]");
  return TomlReader(*n->as_table(), file_, full_key(key), resolved_);
}

std::optional<TomlReader> TomlReader::optional_table(std::string_view key) {
  if (!has(key)) {
    asked_.emplace(key);
    return std::nullopt;
  }
  return table(key);
}

std::vector<TomlReader> TomlReader::tables(std::string_view key) {
  std::vector<TomlReader> out;
  const toml::node* n = take(key, false);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (a == nullptr || !a->is_array_of_tables()) fail(key, "not an array of tables", "[[" + full_key(key) + "]] tables");
  for (std::size_t i = 0; i < a->size(); ++i) {
    out.emplace_back(*a->get(i)->as_table(), file_, full_key(key) + "[" + std::to_string(i) + "]", resolved_);
  }
  return out;
}

const toml::array* TomlReader::array(std::string_view key) {
  const toml::node* n = take(key, false);
  if (!n) return nullptr;
  if (!n->is_array()) fail(key, "not an array", "an array [...]");
  return n->as_array();
}

toml::table* TomlReader::resolved_parent(const std::string& path, std::string_view& last) {
  record_path_ = path;
  std::string_view rest = record_path_;
  toml::table* t = resolved_;
  for (;;) {
    const std::size_t dot = rest.find('.');
    const std::string_view seg = rest.substr(0, dot);
    const std::size_t bracket = seg.find('[');
    if (dot == std::string_view::npos) {
      if (bracket != std::string_view::npos) return nullptr;
      last = seg;
      return t;
    }
    if (bracket == std::string_view::npos) {
      t = t->emplace<toml::table>(seg).first->second.as_table();
    } else {
      const auto index = static_cast<std::size_t>(std::stoul(std::string(seg.substr(bracket + 1))));
      toml::array* a = t->emplace<toml::array>(seg.substr(0, bracket)).first->second.as_array();
      while (a->size() <= index) a->push_back(toml::table{});
      t = a->get(index)->as_table();
    }
    if (t == nullptr) return nullptr;  // the path crosses a value recorded earlier
    rest.remove_prefix(dot + 1);
  }
}

// Keys under `path` (a relative dotted path, "" for this table) that nobody read. A table is
// walked when some key asked for lies inside it; an array of tables likewise, element by element.
void TomlReader::check_unread(const toml::table& t, const std::string& path) const {
  const auto inside = [this](const std::string& p) {
    const auto it = asked_.lower_bound(p);
    return it != asked_.end() && it->size() > p.size() && it->compare(0, p.size(), p) == 0;
  };
  for (auto&& [k, v] : t) {
    const std::string p = path.empty() ? std::string(k.str()) : path + "." + std::string(k.str());
    if (read_.count(p) != 0) continue;
    if (const toml::table* sub = v.as_table(); sub != nullptr && inside(p + ".")) {
      check_unread(*sub, p);
      continue;
    }
    if (const toml::array* a = v.as_array(); a != nullptr && a->is_array_of_tables() && inside(p + "[")) {
      for (std::size_t i = 0; i < a->size(); ++i) check_unread(*a->get(i)->as_table(), p + "[" + std::to_string(i) + "]");
      continue;
    }
    // The keys this reader knows at that level, for the message.
    const std::string level = path.empty() ? std::string() : path + ".";
    std::set<std::string> names;
    for (const std::string& a : asked_) {
      if (a.size() <= level.size() || a.compare(0, level.size(), level) != 0) continue;
      const std::string rest = a.substr(level.size());
      names.insert(rest.substr(0, rest.find_first_of(".[")));
    }
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
    const std::string where = path.empty() ? (prefix_.empty() ? std::string("the top level") : "[" + prefix_ + "]")
                                           : "[" + full_key(path) + "]";
    std::string msg = file_of(v) + ":" + line_of(v) + ": key '" + full_key(p) + "'" +
                      (v.is_table() ? std::string() : " = " + render(v)) + ": unknown key";
    msg += known.empty() ? "; accepted no keys in " + where : "; accepted the keys of " + where + ": " + known;
    throw ConfigError(msg);
  }
}

void TomlReader::finish() const { check_unread(*table_, {}); }

}  // namespace divepilot::app::config
