# Tests of the runtime, one folder per room of runtime/src (they build in runtime-only
# configurations too: Catch2 and the runtime are all they need; the tracker's, which make
# their files with the trainer's writer, need the formats room and skip those builds).
foreach(part fixed model jobs instance tracker)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
