# Sources of the datasets format: target_sources(puppet_formats PRIVATE ...)
target_sources(puppet_formats PRIVATE
  src/datasets/import_helpers.cpp
  src/datasets/msr_action3d.cpp
  src/datasets/utkinect.cpp
  src/datasets/msrc12.cpp
  src/datasets/labanotation.cpp
  src/datasets/ntu_rgbd.cpp
  src/datasets/detect.cpp
)
