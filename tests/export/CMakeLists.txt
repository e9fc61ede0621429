# The export (trainer/src/export/, docs/export.md) on the real Husky project: quantised,
# checked against the trainer by running the runtime, written only when the check passes.
puppet_add_test(test_export_husky_realdata SOURCES test_export_husky_realdata.cpp
                LIBS puppet_training_fixtures REALDATA)

# The runtime against the trainer's double path and libsvm on the Husky (prints figures; not
# a test).
add_executable(bench_runtime bench_runtime.cpp)
target_link_libraries(bench_runtime PRIVATE puppet_training_fixtures puppet_recorded_frame
                                            LibSVM::svm puppet_desktop_options)
set_target_properties(bench_runtime PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
