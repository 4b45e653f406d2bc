# firmware/app: main() of the flight binary and its wiring to the OS (real-time scheduling,
# signals, the logging thread, files). Unlike the rest of firmware/, this code may do I/O and
# throw at start-up; the per-cycle paths it calls stay allocation-free and lock-free.
foreach(part config)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()

add_library(divepilot_app_support STATIC
  realtime.cpp
  shutdown_signal.cpp
)
target_include_directories(divepilot_app_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(divepilot_app_support PUBLIC Threads::Threads)
divepilot_warnings(divepilot_app_support FLIGHT)
