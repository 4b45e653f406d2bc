# Hardware-abstraction layer: interfaces (CAN port, clock), the CAN message set and its codecs,
# and the back ends (socketcan for Linux, memory bus and lockstep clock for SIL).
foreach(part can drivers memory posix socketcan)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
