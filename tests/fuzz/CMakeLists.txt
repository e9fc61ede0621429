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

# The live path's readers (docs/fuzzing.md): isochronous packets and frame assembly with the
# 11-bit unpacking, the sensor's replies to control requests, depth recordings, MSR depth maps,
# and the tracker file with the tracker run on what opens.
function(puppet_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS} puppet_desktop_options)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()
set(tracker_tests ${PROJECT_SOURCE_DIR}/tests/runtime/tracker)
puppet_add_fuzzer(fuzz_kinect_stream LIBS puppet_kinect)
puppet_add_fuzzer(fuzz_kinect_control SOURCES control_script.cpp LIBS puppet_kinect)
puppet_add_fuzzer(fuzz_depth_recording LIBS puppet_driver_io)
puppet_add_fuzzer(fuzz_msr_depth LIBS puppet_formats)
# The writer before the runtime's objects (in puppet_tiny_model), which resolve its calls.
puppet_add_fuzzer(fuzz_tracker SOURCES ${tracker_tests}/tracker_fixtures.cpp
                  LIBS puppet_tracker_file puppet_tiny_model)
target_include_directories(fuzz_tracker PRIVATE ${tracker_tests})

# The seed maker (make_seeds.cpp): the project's writers and simulators, no fuzzer. It links
# the runtime library itself (as bench_tracker does), so it compiles the fixtures it needs
# rather than linking the sanitized copy in puppet_tiny_model.
add_executable(fuzz_seeds make_seeds.cpp control_script.cpp ${tracker_tests}/tracker_fixtures.cpp
                          ${PROJECT_SOURCE_DIR}/tests/runtime/model/tiny_model.cpp
                          ${PROJECT_SOURCE_DIR}/tests/formats/depth/mat_fixture.cpp)
target_include_directories(fuzz_seeds PRIVATE ${tracker_tests} ${PROJECT_SOURCE_DIR}/tests/runtime/model
                                              ${PROJECT_SOURCE_DIR}/tests/formats/depth)
target_link_libraries(fuzz_seeds PRIVATE puppet_driver_io puppet_tracker_file puppet_runtime
                                         ZLIB::ZLIB puppet_desktop_options)
set_target_properties(fuzz_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
