# Shared by the bare-metal toolchain files: set PUPPET_CPU_FLAGS, then include this.
# Debian packages: gcc-arm-none-eabi, libnewlib-arm-none-eabi (its headers give memcpy's
# declaration), libstdc++-arm-none-eabi-dev (<cstdint> and friends), qemu-system-arm to run
# the firmware (scripts/setup.sh --cross). Nothing is linked by default: the firmware links
# with -nostdlib and only libgcc, so anything the runtime would need from a C or C++ library
# fails the link.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# No C library to link a test program against: CMake checks the compilers on a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_C_FLAGS_INIT "${PUPPET_CPU_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${PUPPET_CPU_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${PUPPET_CPU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${PUPPET_CPU_FLAGS} -nostdlib")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
