# The tracker's training side: synthetic depth and its pictures.
add_executable(measure_synthetic measure_synthetic.cpp)
target_link_libraries(measure_synthetic PRIVATE puppet_trainer puppet_test_main puppet_desktop_options)
