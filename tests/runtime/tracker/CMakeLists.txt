# The tracker (runtime/src/tracker/): its file opened and refused (every truncation, random
# damage, every kind of wrong record), the frame's steps on drawn depth scenes with a
# hand-built forest whose votes can be followed by hand, and the API's contract. The files
# are made with the trainer's one writer (trainer/src/tracker/export/), so these tests need
# the formats room: not in runtime-only builds. The runtime's sources are compiled with the
# build's sanitizers (tests/runtime/model/CMakeLists.txt makes puppet_tiny_model).
if(PUPPET_RUNTIME_ONLY)
  return()
endif()
add_library(puppet_tracker_fixtures STATIC tracker_fixtures.cpp)
target_include_directories(puppet_tracker_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(puppet_tracker_fixtures PUBLIC puppet_tiny_model puppet_tracker_file
                                              Catch2::Catch2 PRIVATE puppet_desktop_options)
foreach(part open damage input scene skeleton api)
  puppet_add_test(test_runtime_tracker_${part} SOURCES test_tracker_${part}.cpp
                  LIBS puppet_tracker_fixtures)
endforeach()
