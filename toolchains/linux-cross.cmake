# Shared by the Linux cross toolchain files: set PUPPET_TRIPLE and PUPPET_PROCESSOR, then
# include this. Debian's cross packages put the target's libraries under /usr/<triple>;
# qemu-user runs the target's programs from there, so ctest (and Catch2's test discovery)
# run the tests under emulation as they run on the host.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR ${PUPPET_PROCESSOR})
set(CMAKE_C_COMPILER ${PUPPET_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${PUPPET_TRIPLE}-g++)
set(CMAKE_FIND_ROOT_PATH /usr/${PUPPET_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_CROSSCOMPILING_EMULATOR ${PUPPET_QEMU} -L /usr/${PUPPET_TRIPLE})
