# The Q-format math against double (and exact 128-bit integer) references over each
# function's whole input range. Each test prints the worst error it measured; those are the
# figures in docs/runtime/fixed-point.md. The tests include the runtime's private headers.
foreach(part bits isqrt reciprocal cordic atan2 sincos exp vec3 quat rotate rotvec swing golden
    wide128)
  puppet_add_test(test_runtime_fixed_${part} SOURCES test_${part}.cpp LIBS puppet_runtime)
  target_include_directories(test_runtime_fixed_${part} PRIVATE
    ${PROJECT_SOURCE_DIR}/runtime/src ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
