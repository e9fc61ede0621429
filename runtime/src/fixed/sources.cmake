# Q-format math of the runtime: one function family per file (docs/runtime/fixed-point.md).
target_sources(puppet_runtime_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/isqrt.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reciprocal.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cordic.cpp
  ${CMAKE_CURRENT_LIST_DIR}/angle_units.cpp
  ${CMAKE_CURRENT_LIST_DIR}/atan2.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sincos.cpp
  ${CMAKE_CURRENT_LIST_DIR}/exp.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scale.cpp
  ${CMAKE_CURRENT_LIST_DIR}/normalize.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vec3.cpp
  ${CMAKE_CURRENT_LIST_DIR}/quat.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rotate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rotvec.cpp
  ${CMAKE_CURRENT_LIST_DIR}/swing.cpp
)
