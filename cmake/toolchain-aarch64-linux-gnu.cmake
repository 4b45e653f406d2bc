# Cross build for an aarch64 Linux vehicle computer with Debian's g++-aarch64-linux-gnu.
# Target libraries come from Debian multiarch (libcpputest-dev:arm64, libtomlplusplus-dev:arm64);
# header-only Eigen and CLI11 are shared with the host. Unit tests run under qemu-user.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# Multiarch keeps target libraries under /usr/lib/aarch64-linux-gnu and shares /usr/include and
# /usr/share, so the search root is / and the library architecture picks the right directory.
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
set(CMAKE_IGNORE_PATH /usr/lib/x86_64-linux-gnu /usr/lib/x86_64-linux-gnu/cmake)

find_program(DIVEPILOT_QEMU_AARCH64 NAMES qemu-aarch64 qemu-aarch64-static REQUIRED)
set(CMAKE_CROSSCOMPILING_EMULATOR "${DIVEPILOT_QEMU_AARCH64};-L;/usr/aarch64-linux-gnu")
