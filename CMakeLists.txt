cmake_minimum_required(VERSION 3.25)
project(divepilot VERSION 0.1.0 DESCRIPTION "Dive-plane autopilot firmware and SIL harness" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# The vehicle cross build (aarch64 preset) needs only the flight code and its unit tests;
# the simulator and host tools are for the engineer's machine.
option(DIVEPILOT_HOST_TOOLS "Build the SIL simulator, host tools and integration tests" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(Dependencies)
include(Warnings)
include(Sanitizers)
include(CppUTestDiscover)
include(BadInputTests)
include(Version)

enable_testing()

add_subdirectory(firmware)
add_subdirectory(hal)
if(DIVEPILOT_HOST_TOOLS)
  add_subdirectory(sil)
  add_subdirectory(tools)
endif()
add_subdirectory(tests)
