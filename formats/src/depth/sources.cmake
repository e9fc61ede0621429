# Sources of the depth format: target_sources(puppet_formats PRIVATE ...)
target_sources(puppet_formats PRIVATE
  src/depth/mat_v5.cpp
  src/depth/msr_depth.cpp
)
target_link_libraries(puppet_formats PRIVATE ZLIB::ZLIB)
