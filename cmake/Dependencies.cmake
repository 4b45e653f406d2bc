# All third-party code comes from Debian packages, found through their CMake configs.
# tools/bootstrap installs them; the package names are given in each message.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)   # libeigen3-dev
find_package(CppUTest 4.0 REQUIRED MODULE)     # libcpputest-dev (cmake/FindCppUTest.cmake)
find_package(tomlplusplus 3 REQUIRED)          # libtomlplusplus-dev
find_package(CLI11 2 REQUIRED)                 # libcli11-dev
find_package(Threads REQUIRED)

