# Shared by the Linux cross toolchain files: set PUPPET_TRIPLE and PUPPET_PROCESSOR, then
# include this. Debian's cross packages put the target's libraries under /usr/<triple>;
# qemu-user runs the target's programs from there, so ctest (and Catch2's test discovery)
# run the tests under emulation as they run on the host. The libraries puppet-run links
# (PUPPET_LIVE_LOOP) are the target's Debian packages installed beside the host's (multiarch:
# /usr/lib/<triple>, headers in /usr/include; scripts/setup.sh --cross installs the arm64
# ones), found through "/" as a second root and the target's pkg-config.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR ${PUPPET_PROCESSOR})
set(CMAKE_C_COMPILER ${PUPPET_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${PUPPET_TRIPLE}-g++)
set(CMAKE_LIBRARY_ARCHITECTURE ${PUPPET_TRIPLE})
set(CMAKE_FIND_ROOT_PATH /usr/${PUPPET_TRIPLE} /)
set(PKG_CONFIG_EXECUTABLE ${PUPPET_TRIPLE}-pkg-config CACHE FILEPATH "the target's pkg-config")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# The loader comes from /usr/<triple> (-L); LD_LIBRARY_PATH keeps its C and C++ libraries with
# it, ahead of the multiarch copies in /usr/lib/<triple> (installed as the arm64 libraries'
# dependencies, a newer build): a loader of one glibc build with another's libc.so hangs a
# program at its first thread. The libraries only multiarch has (libusb) are found after.
set(CMAKE_CROSSCOMPILING_EMULATOR ${PUPPET_QEMU} -L /usr/${PUPPET_TRIPLE}
    -E LD_LIBRARY_PATH=/usr/${PUPPET_TRIPLE}/lib)
