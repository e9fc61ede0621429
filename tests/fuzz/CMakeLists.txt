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
