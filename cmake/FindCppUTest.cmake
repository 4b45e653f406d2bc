# Find module for CppUTest 4.0 as Debian packages it (libcpputest-dev, any architecture).
#
# Debian 12's CppUTestConfig.cmake computes its prefix as if it were installed under
# /usr/lib/CppUTest/cmake, but it sits in the multiarch directory, so it points at /usr/lib/include
# and /usr/lib/libCppUTest.a, neither of which exist. This module finds the same files directly;
# find_library honours CMAKE_LIBRARY_ARCHITECTURE, so the aarch64 cross build picks the arm64
# libraries. Provides the imported targets CppUTest and CppUTestExt.
find_path(CppUTest_INCLUDE_DIR CppUTest/TestHarness.h)
find_library(CppUTest_LIBRARY CppUTest)
find_library(CppUTestExt_LIBRARY CppUTestExt)

set(CppUTest_VERSION "")
if(CppUTest_INCLUDE_DIR)
  # The headers carry no version macro; the pkg-config file beside the library does.
  get_filename_component(_cpputest_libdir "${CppUTest_LIBRARY}" DIRECTORY)
  if(EXISTS "${_cpputest_libdir}/pkgconfig/cpputest.pc")
    file(STRINGS "${_cpputest_libdir}/pkgconfig/cpputest.pc" _v REGEX "^Version:")
    string(REGEX REPLACE "^Version: *" "" CppUTest_VERSION "${_v}")
  endif()
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CppUTest
  REQUIRED_VARS CppUTest_LIBRARY CppUTestExt_LIBRARY CppUTest_INCLUDE_DIR
  VERSION_VAR CppUTest_VERSION
  REASON_FAILURE_MESSAGE "install it with: apt-get install libcpputest-dev (or run tools/bootstrap)")

if(CppUTest_FOUND AND NOT TARGET CppUTest)
  add_library(CppUTest STATIC IMPORTED)
  set_target_properties(CppUTest PROPERTIES
    IMPORTED_LOCATION "${CppUTest_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CppUTest_INCLUDE_DIR}")
  add_library(CppUTestExt STATIC IMPORTED)
  set_target_properties(CppUTestExt PROPERTIES
    IMPORTED_LOCATION "${CppUTestExt_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CppUTest_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES CppUTest)
endif()
mark_as_advanced(CppUTest_INCLUDE_DIR CppUTest_LIBRARY CppUTestExt_LIBRARY)
