# libFuzzer targets, one per reader (configure with clang and -DPUPPET_FUZZ=ON; see
# scripts/fuzz.sh). Each feeds arbitrary bytes to one reader: a clean FormatError or a
# valid result is fine, anything else (crash, sanitizer report, other exception) is a bug.
foreach(reader bvh gltf recording recording_csv datasets project)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_libraries(fuzz_${reader} PRIVATE puppet_formats puppet_desktop_options)
  target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${reader} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()

# The model loader and the runtime on what it opens: the runtime's sources with the
# sanitizers, and the tiny model to edit (fuzz_model.cpp says how).
include(PuppetRuntimeChecked)
puppet_add_runtime_checked()
# Coverage feedback from inside the runtime, or the fuzzer is blind to the loader's branches.
target_compile_options(puppet_runtime_checked PRIVATE -fsanitize=fuzzer-no-link)
target_compile_options(puppet_tiny_model PRIVATE -fsanitize=fuzzer-no-link)
add_executable(fuzz_model fuzz_model.cpp)
target_link_libraries(fuzz_model PRIVATE puppet_tiny_model puppet_desktop_options)
target_compile_options(fuzz_model PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_model PRIVATE -fsanitize=fuzzer)
set_target_properties(fuzz_model PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
