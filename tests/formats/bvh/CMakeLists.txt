# BVH reader, writer and conversions. The convert and realdata_fk tests check forward
# kinematics with the trainer's FK, so they link puppet_trainer; the rest need formats only.
add_library(puppet_bvh_test_support STATIC bvh_test_support.cpp)
target_link_libraries(puppet_bvh_test_support PUBLIC puppet_formats puppet_test_main
                                              PRIVATE puppet_desktop_options)

puppet_add_test(test_bvh_reader SOURCES test_bvh_reader.cpp LIBS puppet_bvh_test_support)
puppet_add_test(test_bvh_malformed SOURCES test_bvh_malformed.cpp LIBS puppet_bvh_test_support)
puppet_add_test(test_bvh_writer SOURCES test_bvh_writer.cpp LIBS puppet_bvh_test_support)
puppet_add_test(test_bvh_mutations SOURCES test_bvh_mutations.cpp LIBS puppet_bvh_test_support)
puppet_add_test(test_bvh_convert SOURCES test_bvh_convert.cpp
                LIBS puppet_bvh_test_support puppet_trainer)
puppet_add_test(test_bvh_realdata SOURCES test_bvh_realdata.cpp
                LIBS puppet_bvh_test_support REALDATA)
puppet_add_test(test_bvh_realdata_fk SOURCES test_bvh_realdata_fk.cpp
                LIBS puppet_bvh_test_support puppet_trainer REALDATA)
