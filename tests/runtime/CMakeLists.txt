# Tests of the runtime, one folder per room of runtime/src (they build in runtime-only
# configurations too: Catch2 and the runtime are all they need).
foreach(part fixed model jobs instance)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
