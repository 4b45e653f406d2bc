#include "physics/scenario_document.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>
#include <utility>

#include "physics/toml_reader.hpp"
#include "physics/toml_reader.hpp"

namespace divepilot::sil {
namespace {

namespace fs = std::filesystem;

constexpr const char* kAccepted =
    "a scenario file (TOML), its path relative to the folder of the file that names it";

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

// The base's own keys go under the naming file's: tables merge at every depth, anything else (a
// value, an array, an array of tables) replaces. Nodes are moved, never copied: a copy would lose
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
toml::table parse_base(const TomlReader& naming, const std::string& file) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (!fs::exists(st)) naming.fail("base", "no such file (" + file + ")", kAccepted);
  if (fs::is_directory(st)) naming.fail("base", "a directory (" + file + "), not a file", kAccepted);
  if (!fs::is_regular_file(st)) naming.fail("base", "not a regular file (" + file + ")", kAccepted);
  std::ifstream in(file, std::ios::binary);
  if (!in) naming.fail("base", "cannot be read (" + file + ")", kAccepted);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty()) naming.fail("base", "the file is empty (" + file + ")", kAccepted);
  toml::table t;
  try {
    t = TomlReader::parse_text(text, file);
  } catch (const ConfigError& e) {
    naming.fail("base", std::string("not TOML (") + e.what() + ")", kAccepted);
  }
  if (t.empty()) naming.fail("base", "defines no keys (" + file + ": only comments or blank lines)", kAccepted);
  return t;
}

// `table` parsed from `file`: merged onto its base chain, its own `base` key consumed.
toml::table with_bases(toml::table table, const std::string& file, std::vector<ChainLink>& chain,
                       std::vector<std::string>& bases) {
  toml::table* scenario = table.get_as<toml::table>("scenario");
  if (scenario == nullptr || !scenario->contains("base")) return table;
  const TomlReader naming(*scenario, file, "scenario");
  const toml::node& n = *scenario->get("base");
  if (!n.is_string()) naming.fail("base", "not a string", kAccepted);
  const std::string value = n.as_string()->get();
  if (value.empty()) naming.fail("base", "empty", kAccepted);
  const std::string base_file = resolve(file, value);
  toml::table base = parse_base(naming, base_file);
  const fs::path id = identity_of(base_file);
  for (const ChainLink& l : chain) {
    if (l.identity == id) {
      naming.fail("base", "the chain of bases is a cycle: " + join(chain, base_file),
                  "a chain that ends in a file without base");
    }
  }
  bases.push_back(base_file);
  chain.push_back({base_file, id});
  toml::table merged = with_bases(std::move(base), base_file, chain, bases);
  scenario->erase("base");
  merge_into(merged, std::move(table));
  return merged;
}

}  // namespace

ScenarioDocument load_scenario_document(const std::string& path) {
  ScenarioDocument doc;
  std::vector<ChainLink> chain{{path, identity_of(path)}};
  doc.table = with_bases(TomlReader::parse_file(path), path, chain, doc.bases);
  return doc;
}

}  // namespace divepilot::sil
