# TOML configuration loading: a library of its own so the flight binary (app/) and the host tools
# (tools/design) read the same file the same way. Start-up code: exceptions allowed (toml++).
# The one strict TOML reader (toml_reader.hpp): the flight binary, the simulator's scenario and
# vehicle files and the host tools all read through it. Needs only toml++.
add_library(divepilot_toml_reader STATIC toml_reader.cpp base_files.cpp)
target_include_directories(divepilot_toml_reader PUBLIC "${PROJECT_SOURCE_DIR}/firmware")
target_link_libraries(divepilot_toml_reader PUBLIC tomlplusplus::tomlplusplus)
divepilot_warnings(divepilot_toml_reader)
add_library(divepilot_config STATIC autopilot_config.cpp law_section_reader.cpp)
target_link_libraries(divepilot_config PUBLIC divepilot_firmware divepilot_toml_reader)
divepilot_warnings(divepilot_config)
# GCC 12 at -O3 reports a false -Wrestrict inside libstdc++'s std::string::insert for
# `"literal" + std::string(...)` (GCC bug 105329, fixed in GCC 13); the messages built here use
# that idiom throughout. Only this start-up library is affected.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(divepilot_config PRIVATE -Wno-restrict)
  target_compile_options(divepilot_toml_reader PRIVATE -Wno-restrict)
endif()
