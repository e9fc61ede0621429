# The tracker (runtime/src/tracker/): its file opened and refused (every truncation, random
# damage, every kind of wrong record), the frame's steps on drawn depth scenes with a
# hand-built forest whose votes can be followed by hand, and the API's contract. The files
# are made with the trainer's one writer (trainer/src/tracker/export/), so these tests need
# the formats room: not in runtime-only builds. The runtime's sources are compiled with the
# build's sanitizers (tests/runtime/model/CMakeLists.txt makes puppet_tiny_model).
if(PUPPET_RUNTIME_ONLY)
  return()
endif()
add_library(puppet_tracker_fixtures STATIC tracker_fixtures.cpp tracker_run.cpp)
target_include_directories(puppet_tracker_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The writer before the runtime's objects (in puppet_tiny_model), which resolve its calls.
target_link_libraries(puppet_tracker_fixtures PUBLIC puppet_tracker_file puppet_tiny_model
                                              Catch2::Catch2 PRIVATE puppet_desktop_options)
foreach(part open damage input scene skeleton legs reach api golden)
  puppet_add_test(test_runtime_tracker_${part} SOURCES test_tracker_${part}.cpp
                  LIBS puppet_tracker_fixtures)
endforeach()
puppet_add_test(test_runtime_tracker_golden_realdata SOURCES test_tracker_golden_realdata.cpp
                LIBS puppet_tracker_fixtures REALDATA)
# The cost per frame under callgrind (bench_tracker.cpp says how; prints figures, not a test).
# It runs the runtime library itself, as a board gets it (freestanding flags, no sanitizers),
# so it compiles the fixtures it needs rather than linking the sanitized copy.
add_executable(bench_tracker bench_tracker.cpp tracker_fixtures.cpp
                             ${PROJECT_SOURCE_DIR}/tests/runtime/model/tiny_model.cpp)
target_include_directories(bench_tracker PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${PROJECT_SOURCE_DIR}/tests/runtime/model)
target_link_libraries(bench_tracker PRIVATE puppet_tracker_file puppet_runtime
                                            puppet_desktop_options)
set_target_properties(bench_tracker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
