# An instance over frames (runtime/src/instance/): the API's contract, tracking loss and the
# blend limit, the class over time, and golden output bits. On the tiny model, so they build
# in runtime-only configurations too, with the runtime's sources under the sanitizers of the
# build (tests/runtime/model/CMakeLists.txt makes puppet_tiny_model).
add_library(puppet_instance_harness STATIC instance_harness.cpp)
target_link_libraries(puppet_instance_harness PUBLIC puppet_tiny_model)
if(NOT PUPPET_RUNTIME_ONLY)
  target_link_libraries(puppet_instance_harness PRIVATE puppet_desktop_options)
endif()
foreach(part api tracking classes golden)
  puppet_add_test(test_runtime_instance_${part} SOURCES test_instance_${part}.cpp
                  LIBS puppet_instance_harness)
endforeach()
if(NOT PUPPET_RUNTIME_ONLY)
  # The same on real recordings (they need the formats room to be read).
  add_library(puppet_recorded_frame STATIC recorded_frame.cpp)
  # Only the C API's types: it links no runtime, so the trainer's tools can use it beside
  # their own.
  target_include_directories(puppet_recorded_frame PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                          ${PROJECT_SOURCE_DIR}/runtime/include)
  target_link_libraries(puppet_recorded_frame PUBLIC puppet_formats PRIVATE puppet_desktop_options)
  puppet_add_test(test_runtime_instance_recorded SOURCES test_instance_recorded.cpp
                  LIBS puppet_instance_harness puppet_recorded_frame REALDATA)
endif()
