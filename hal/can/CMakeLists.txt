# divepilot_hal: the HAL interfaces (hal/include), the CAN message set and its codecs (here) and the
# device drivers (hal/drivers adds its sources). Flies on the vehicle: builds for the aarch64 preset,
# allocation-free and exception-free on every per-cycle path.
add_library(divepilot_hal STATIC
  src/message_codec.cpp
  src/bus_load.cpp
  src/message_set_checks.cpp)
target_include_directories(divepilot_hal PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}/../include"
  "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_features(divepilot_hal PUBLIC cxx_std_20)
divepilot_warnings(divepilot_hal FLIGHT)

# Host-side export of the same table (DBC text, bus-load report): allocates, never on the cycle.
add_library(divepilot_hal_dbc STATIC src/dbc_writer.cpp)
target_link_libraries(divepilot_hal_dbc PUBLIC divepilot_hal)
divepilot_warnings(divepilot_hal_dbc)
