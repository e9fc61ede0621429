# The MSR Action3D depth importer (MAT v5): fixtures written by a tiny encoder here (exact
# values, malformed variants), mutations of them under the sanitizers, and all 46 real files.
add_library(puppet_mat_fixture STATIC mat_fixture.cpp)
target_include_directories(puppet_mat_fixture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(puppet_mat_fixture PUBLIC puppet_formats PRIVATE ZLIB::ZLIB
                      puppet_desktop_options)

puppet_add_test(test_depth SOURCES test_depth_fixture.cpp test_depth_malformed.cpp
                LIBS puppet_mat_fixture)
puppet_add_test(test_depth_mutations SOURCES test_depth_mutations.cpp LIBS puppet_mat_fixture)
puppet_add_test(test_depth_realdata SOURCES test_depth_realdata.cpp LIBS puppet_formats REALDATA)
