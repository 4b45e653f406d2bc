# Host tools built by CMake (the scripts in this folder need no build).
foreach(part design bench can latency)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
