# 32-bit ARM Linux with hardware float ABI (Raspberry Pi OS 32-bit, BeagleBone). Debian
# packages: g++-arm-linux-gnueabihf, qemu-user (scripts/setup.sh --cross).
set(PUPPET_TRIPLE arm-linux-gnueabihf)
set(PUPPET_PROCESSOR armv7l)
set(PUPPET_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
# GCC notes an ABI change of GCC 7.1 for some parameter types on 32-bit ARM; notes are not
# warnings, but they bury the build's real messages.
set(CMAKE_CXX_FLAGS_INIT -Wno-psabi)
