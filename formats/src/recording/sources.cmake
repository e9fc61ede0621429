# Sources of the recording format: target_sources(puppet_formats PRIVATE ...)
target_sources(puppet_formats PRIVATE
  src/recording/crc32.cpp
  src/recording/recording_checks.cpp
  src/recording/recording_reader.cpp
  src/recording/recording_writer.cpp
  src/recording/recording_csv.cpp
)
