# TOML configuration loading: a library of its own so the flight binary (app/) and the host tools
# (tools/design) read the same file the same way. Start-up code: exceptions allowed (toml++).
add_library(divepilot_config STATIC autopilot_config.cpp)
target_link_libraries(divepilot_config PUBLIC divepilot_firmware tomlplusplus::tomlplusplus)
divepilot_warnings(divepilot_config)
# GCC 12 at -O3 reports a false -Wrestrict inside libstdc++'s std::string::insert for
# `"literal" + std::string(...)` (GCC bug 105329, fixed in GCC 13); the messages built here use
# that idiom throughout. Only this start-up library is affected.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(divepilot_config PRIVATE -Wno-restrict)
endif()
