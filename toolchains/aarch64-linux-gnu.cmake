# 64-bit ARM Linux (Raspberry Pi 4/5, Jetson, most current boards). Debian packages:
# g++-aarch64-linux-gnu, qemu-user (scripts/setup.sh --cross).
set(PUPPET_TRIPLE aarch64-linux-gnu)
set(PUPPET_PROCESSOR aarch64)
set(PUPPET_QEMU qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
