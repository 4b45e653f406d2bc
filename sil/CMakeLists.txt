# The simulated vehicle and the device emulators of the SIL (host only).
foreach(part physics devices app bench)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
