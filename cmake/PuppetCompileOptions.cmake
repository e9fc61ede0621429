# Warnings as errors everywhere; sanitizers for the CI configuration.
add_library(puppet_warnings INTERFACE)
target_compile_options(puppet_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Werror)
# The fixed-point runtime also refuses silent narrowing: a lost bit there is a wrong pose.
add_library(puppet_runtime_warnings INTERFACE)
target_link_libraries(puppet_runtime_warnings INTERFACE puppet_warnings)
target_compile_options(puppet_runtime_warnings INTERFACE -Wconversion -Wsign-conversion)

add_library(puppet_sanitizers INTERFACE)
if(PUPPET_SANITIZE)
  # -g1 after the build type's -g: line tables are all a sanitizer's report reads (file:line
  # in every frame), and full debug info made the heavy Eigen translation units take 40%
  # longer to compile in CI. Configure without PUPPET_SANITIZE to debug with full info.
  target_compile_options(puppet_sanitizers INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  # GCC 12 reports false -Wmaybe-uninitialized inside libstdc++ (std::regex, std::function)
  # once ASan instruments it; the plain build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(puppet_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
  target_link_options(puppet_sanitizers INTERFACE -fsanitize=address,undefined)
endif()

# Desktop code (formats, trainer, drivers, tests) takes both.
add_library(puppet_desktop_options INTERFACE)
target_link_libraries(puppet_desktop_options INTERFACE puppet_warnings puppet_sanitizers)
# A fuzzing build (tests/fuzz, clang) instruments the desktop code for libFuzzer's coverage
# feedback too: without it a fuzzer sees only the edges of its own target file and mutates
# blind to the reader's branches. No fuzzer runtime is linked by this; only the fuzz targets
# link it (-fsanitize=fuzzer).
if(PUPPET_FUZZ)
  target_compile_options(puppet_desktop_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
