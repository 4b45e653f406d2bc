#pragma once
// The simulator reads its scenario, vehicle and fault files through the project's one strict TOML
// reader (app/config/toml_reader.hpp), so its messages have the flight binary's format.

#include "app/config/toml_reader.hpp"

namespace divepilot::sil {

using ::divepilot::app::config::ConfigError;
using ::divepilot::app::config::TomlReader;

}  // namespace divepilot::sil
