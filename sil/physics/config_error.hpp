#pragma once
// The one exception type of configuration loading: the message names file:line, key, value and
// the allowed range, so a user can fix a vehicle or scenario file without reading code.

#include <stdexcept>

namespace divepilot::sil {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace divepilot::sil
