# The runtime's per-frame jobs against double references. Each test prints the worst error
# it measured ("[measured]" lines); those are the figures in docs/runtime/jobs.md. The tests
# include the runtime's private headers. Tests whose reference is the trainer's own double
# code (or a real file read by formats) exist only in full builds.
function(puppet_jobs_test name)
  puppet_add_test(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src
    ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/runtime/fixed)
endfunction()

if(NOT PUPPET_RUNTIME_ONLY)
  puppet_jobs_test(test_runtime_jobs_regression SOURCES test_regression.cpp
    LIBS puppet_runtime puppet_trainer)
endif()
if(NOT PUPPET_RUNTIME_ONLY)
  puppet_jobs_test(test_runtime_jobs_user_angles SOURCES test_user_angles.cpp
    user_angle_reference.cpp LIBS puppet_runtime puppet_trainer)
  puppet_jobs_test(test_runtime_jobs_user_angles_realdata SOURCES test_user_angles_realdata.cpp
    user_angle_reference.cpp LIBS puppet_runtime puppet_trainer REALDATA)
endif()
puppet_jobs_test(test_runtime_jobs_clip_sample SOURCES test_clip_sample.cpp LIBS puppet_runtime)
puppet_jobs_test(test_runtime_jobs_synthesis SOURCES test_synthesis.cpp LIBS puppet_runtime)
puppet_jobs_test(test_runtime_jobs_blend SOURCES test_blend.cpp LIBS puppet_runtime)
if(NOT PUPPET_RUNTIME_ONLY)
  puppet_jobs_test(test_runtime_jobs_clip_realdata SOURCES test_clip_realdata.cpp
    LIBS puppet_runtime puppet_formats REALDATA)
endif()
puppet_jobs_test(test_runtime_jobs_golden SOURCES test_golden.cpp LIBS puppet_runtime)
