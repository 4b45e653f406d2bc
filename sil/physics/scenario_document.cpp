#include "physics/scenario_document.hpp"

#include "app/config/base_files.hpp"
#include "physics/toml_reader.hpp"

namespace divepilot::sil {

ScenarioDocument load_scenario_document(const std::string& path) {
  app::config::BasedDocument doc = app::config::with_bases(
      TomlReader::parse_file(path), path,
      {"scenario", "a scenario file (TOML), its path relative to the folder of the file that names it"});
  return {std::move(doc.table), std::move(doc.bases)};
}

}  // namespace divepilot::sil
