# The recording format: binary and CSV readers and writers, crash safety, mutations.
add_library(puppet_recording_samples STATIC sample_recordings.cpp)
target_link_libraries(puppet_recording_samples PUBLIC puppet_formats Catch2::Catch2
                      PRIVATE puppet_desktop_options)
target_include_directories(puppet_recording_samples PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

puppet_add_test(test_recording_format
  SOURCES test_crc32.cpp test_recording_binary.cpp test_recording_cuts.cpp
          test_recording_writer.cpp
  LIBS puppet_recording_samples)
puppet_add_test(test_recording_csv SOURCES test_recording_csv.cpp LIBS puppet_recording_samples)
puppet_add_test(test_recording_mutations SOURCES test_recording_mutations.cpp
  LIBS puppet_recording_samples)
