#include "app/config/base_files.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>
#include <utility>

#include "app/config/toml_reader.hpp"

namespace divepilot::app::config {
namespace {

namespace fs = std::filesystem;

// One file of the chain: how it is shown in messages and what identifies it (symlinks and `..`
// resolved) for the cycle check.
struct ChainLink {
  std::string shown;
  fs::path identity;
};

fs::path identity_of(const std::string& file) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(file, ec), ec);
  return ec ? fs::path(file).lexically_normal() : p;
}

std::string resolve(const std::string& naming_file, const std::string& base) {
  const fs::path p(base);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(naming_file).parent_path() / p).lexically_normal().string();
}

// The base's own keys go under the naming file's. Nodes are moved, never copied: a copy would lose
// its source region (toml++ does not copy it), and with it the file and line of messages.
void merge_into(toml::table& into, toml::table&& from) {
  for (auto&& [key, node] : from) {
    toml::node* existing = into.get(key.str());
    if (existing != nullptr && existing->is_table() && node.is_table()) {
      merge_into(*existing->as_table(), std::move(*node.as_table()));
    } else {
      node.visit([&, &k = key](auto&& n) { into.insert_or_assign(k, std::move(n)); });
    }
  }
}

std::string join(const std::vector<ChainLink>& chain, const std::string& last) {
  std::string out;
  for (const ChainLink& l : chain) out += l.shown + " -> ";
  return out + last;
}

// Reads and parses a base file, after the checks that give each kind of wrong file its own message.
toml::table parse_base(const TomlReader& naming, const std::string& file, std::string_view accepted) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (!fs::exists(st)) naming.fail("base", "no such file (" + file + ")", accepted);
  if (fs::is_directory(st)) naming.fail("base", "a directory (" + file + "), not a file", accepted);
  if (!fs::is_regular_file(st)) naming.fail("base", "not a regular file (" + file + ")", accepted);
  std::ifstream in(file, std::ios::binary);
  if (!in) naming.fail("base", "cannot be read (" + file + ")", accepted);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty()) naming.fail("base", "the file is empty (" + file + ")", accepted);
  toml::table t;
  try {
    t = TomlReader::parse_text(text, file);
  } catch (const ConfigError& e) {
    naming.fail("base", std::string("not TOML (") + e.what() + ")", accepted);
  }
  if (t.empty()) naming.fail("base", "defines no keys (" + file + ": only comments or blank lines)", accepted);
  return t;
}

toml::table merged(toml::table table, const std::string& file, const BaseChain& how, std::vector<ChainLink>& chain,
                   std::vector<std::string>& bases) {
  toml::table* holder = how.base_table.empty() ? &table : table.get_as<toml::table>(how.base_table);
  if (holder == nullptr || !holder->contains("base")) return table;
  const TomlReader naming(*holder, file, std::string(how.base_table));
  const toml::node& n = *holder->get("base");
  if (!n.is_string()) naming.fail("base", "not a string", how.accepted);
  const std::string value = n.as_string()->get();
  if (value.empty()) naming.fail("base", "empty", how.accepted);
  const std::string base_file = resolve(file, value);
  toml::table base = parse_base(naming, base_file, how.accepted);
  const fs::path id = identity_of(base_file);
  for (const ChainLink& l : chain) {
    if (l.identity == id) {
      naming.fail("base", "the chain of bases is a cycle: " + join(chain, base_file),
                  "a chain that ends in a file without base");
    }
  }
  bases.push_back(base_file);
  chain.push_back({base_file, id});
  toml::table out = merged(std::move(base), base_file, how, chain, bases);
  holder->erase("base");
  merge_into(out, std::move(table));
  return out;
}

}  // namespace

BasedDocument with_bases(toml::table table, const std::string& file, const BaseChain& how) {
  BasedDocument doc;
  std::vector<ChainLink> chain{{file, identity_of(file)}};
  doc.table = merged(std::move(table), file, how, chain, doc.bases);
  return doc;
}

}  // namespace divepilot::app::config
