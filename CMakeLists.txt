cmake_minimum_required(VERSION 3.25)
project(puppet VERSION 0.1.0 LANGUAGES C CXX)

# One build for everything. PUPPET_RUNTIME_ONLY builds the dependency-free runtime
# alone (boards, cross toolchains): no desktop library is searched for or needed.
option(PUPPET_RUNTIME_ONLY "Build only the fixed-point runtime" OFF)
# With PUPPET_RUNTIME_ONLY: also the deployed side a kiosk runs, puppet-run (the live loop:
# formats, drivers), without the trainer and its libraries (Eigen, Ceres, libsvm). A board's
# build: scripts/cross.sh builds it for aarch64 (docs/deploy.md, "A kiosk").
option(PUPPET_LIVE_LOOP "With PUPPET_RUNTIME_ONLY, also build puppet-run (formats, drivers)" OFF)
option(PUPPET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PUPPET_BUILD_TESTS "Build the Catch2 tests" ON)
# Bare metal (toolchains/cortex-m*.cmake): the runtime and the example firmware; the tests
# need a hosted C++ library, so they run on the Linux targets and the firmware on QEMU.
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(PUPPET_RUNTIME_ONLY ON CACHE BOOL "" FORCE)
  set(PUPPET_BUILD_TESTS OFF CACHE BOOL "" FORCE)
endif()
option(PUPPET_FUZZ "Build libFuzzer targets (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(PuppetCompileOptions)

if(PUPPET_BUILD_TESTS OR CMAKE_SYSTEM_NAME STREQUAL "Generic")
  enable_testing()  # bare metal: ctest runs the firmware under QEMU
endif()

add_subdirectory(runtime)
add_subdirectory(toolchains/firmware)

if(NOT PUPPET_RUNTIME_ONLY)
  include(PuppetDependencies)
  add_subdirectory(formats)
  add_subdirectory(trainer)
  add_subdirectory(drivers)
  add_subdirectory(models)
elseif(PUPPET_LIVE_LOOP AND NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  include(PuppetLiveDependencies)
  add_subdirectory(formats)
  add_subdirectory(drivers)
endif()

if(PUPPET_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PUPPET_FUZZ AND NOT PUPPET_RUNTIME_ONLY)
  add_subdirectory(tests/fuzz)
endif()
