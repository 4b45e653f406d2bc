#pragma once
// A TOML file built on another: `base = "FILE"` (in the table `base_table`, or at the top level)
// names the file it builds on, relative to the folder of the file that names it. Tables merge key
// by key, at every depth, the naming file's keys winning; any other value (a number, a string, an
// array, an array of tables) replaces the base's whole. A base may name its own base; a cycle, a
// missing file, a folder, an empty, binary or non-TOML file, a base that is not a non-empty string
// is a ConfigError at the `base` key (file:line). `base` itself is not part of the merged table.
// The simulator's scenarios (`[scenario] base`, sil/physics/scenario_document.hpp) and the
// autopilot configurations (top-level `base`, autopilot_config.hpp) build on bases this way.
//
// Every node of the merged table keeps the source region (file and line) it was parsed from, so
// messages refer to the file that defines the value, not to the one that was loaded.

#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace divepilot::app::config {

struct BaseChain {
  std::string_view base_table;  // the table holding `base` ("scenario"); empty: the top level
  std::string_view accepted;    // what a base may be, for the messages
};

struct BasedDocument {
  toml::table table;               // the merged document
  std::vector<std::string> bases;  // the base files, nearest first (as resolved, normalised)
};

// `table`, parsed from `file` (a path, or the name that stands for inline text: its folder is
// where a relative base is looked for), merged onto its chain of bases.
[[nodiscard]] BasedDocument with_bases(toml::table table, const std::string& file, const BaseChain& how);

}  // namespace divepilot::app::config
