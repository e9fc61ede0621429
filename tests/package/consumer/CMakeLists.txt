# A separate project that uses the installed runtime as an app developer would:
#   cmake -S tests/package/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX && cmake --build B
# scripts/cross.sh builds it against the host's install and an aarch64 install, and runs it.
cmake_minimum_required(VERSION 3.25)
project(puppet_consumer LANGUAGES C CXX)
set(CMAKE_C_STANDARD 11)
find_package(puppet_runtime 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE puppet::runtime)
set_target_properties(consumer PROPERTIES CXX_STANDARD 17)
# The kiosk loop of docs/runtime/api.md, in C.
add_executable(kiosk_loop kiosk_loop.c)
target_link_libraries(kiosk_loop PRIVATE puppet::runtime)
