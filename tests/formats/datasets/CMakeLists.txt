# Dataset importers: hand-made fixtures (exact values, malformed variants), mutations of those
# fixtures under the sanitizers, and every real file in ../shared/data/kinect-skeleton.
add_library(puppet_dataset_fixtures STATIC dataset_fixtures.cpp)
target_link_libraries(puppet_dataset_fixtures PUBLIC puppet_formats PRIVATE puppet_desktop_options)

puppet_add_test(test_datasets SOURCES test_datasets.cpp test_datasets_malformed.cpp
                LIBS puppet_formats puppet_dataset_fixtures)
puppet_add_test(test_datasets_mutations SOURCES test_datasets_mutations.cpp
                LIBS puppet_formats puppet_dataset_fixtures)
puppet_add_test(test_datasets_realdata SOURCES test_datasets_realdata.cpp
                LIBS puppet_formats REALDATA)
