# In-process CAN bus and lockstep clock: single-process SIL runs and unit tests.
add_library(divepilot_hal_memory STATIC src/memory_bus.cpp src/memory_can_port.cpp)
target_include_directories(divepilot_hal_memory PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(divepilot_hal_memory PUBLIC divepilot_hal Threads::Threads)
divepilot_warnings(divepilot_hal_memory FLIGHT)
