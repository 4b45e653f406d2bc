# The version every binary's --version prints: the project's VERSION and `git describe` of the
# source tree, regenerated at every build (the header is rewritten only when it changes, so a
# new commit recompiles the few main() files that include it, nothing else).
set(DIVEPILOT_VERSION_HEADER "${CMAKE_BINARY_DIR}/generated/divepilot/version.hpp")
add_custom_target(divepilot_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${DIVEPILOT_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_LIST_DIR}/WriteVersion.cmake
  BYPRODUCTS ${DIVEPILOT_VERSION_HEADER}
  COMMENT "divepilot version header"
  VERBATIM)
add_library(divepilot_version INTERFACE)
target_include_directories(divepilot_version INTERFACE "${CMAKE_BINARY_DIR}/generated")
add_dependencies(divepilot_version divepilot_version_header)

# divepilot_version_test(TARGET): TARGET --version prints "TARGET X.Y.Z (git ...)", one line, exit 0.
function(divepilot_version_test target)
  add_test(NAME version.${target} COMMAND ${target} --version)
  set_tests_properties(version.${target} PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "^${target} ${PROJECT_VERSION} \\(git [^)\n]+\\)\n$")
endfunction()
