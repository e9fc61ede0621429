# The whole of `fit` on projects: the project-made tiny project (errors, end to end) and the
# real project of the fit issue (MSR Action3D + UTKinect driving the Husky).
add_library(puppet_training_fixtures STATIC tiny_project.cpp husky_project.cpp)
target_include_directories(puppet_training_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(puppet_training_fixtures PUBLIC puppet_trainer puppet_test_main
                                               PRIVATE puppet_desktop_options)
puppet_add_test(test_fit_errors SOURCES test_fit_errors.cpp LIBS puppet_training_fixtures)
puppet_add_test(test_fit_husky_realdata SOURCES test_fit_husky_realdata.cpp
                LIBS puppet_training_fixtures REALDATA)
add_executable(bench_fit bench_fit.cpp)
target_link_libraries(bench_fit PRIVATE puppet_training_fixtures puppet_desktop_options)
