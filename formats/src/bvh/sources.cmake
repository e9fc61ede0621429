# Sources of the bvh format: target_sources(puppet_formats PRIVATE ...)
target_sources(puppet_formats PRIVATE
  src/bvh/bvh_common.cpp
  src/bvh/bvh_reader.cpp
  src/bvh/bvh_writer.cpp
  src/bvh/bvh_convert.cpp
)
