# The flight code. Everything except app/ is pure computation (docs/architecture.md, "Rules of the
# flight code"), built with -fno-exceptions and the strict flight warnings so a throw or an
# implicit narrowing cannot slip in. Each folder adds its sources to divepilot_firmware with target_sources().
add_library(divepilot_firmware STATIC)
target_include_directories(divepilot_firmware PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(divepilot_firmware PUBLIC Eigen3::Eigen)
# Use only Eigen's MPL2-licensed parts, so the firmware licence stays simple.
target_compile_definitions(divepilot_firmware PUBLIC EIGEN_MPL2_ONLY)
target_compile_options(divepilot_firmware PRIVATE -fno-exceptions)
divepilot_warnings(divepilot_firmware FLIGHT)

foreach(part core model control guidance safety autopilot)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()

# main() and the OS wiring; allowed to do I/O, threads and exceptions at start-up.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt")
  add_subdirectory(app)
endif()
