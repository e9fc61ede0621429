# puppet_runtime_checked: the runtime's own sources compiled again with the desktop
# sanitizers (when PUPPET_SANITIZE is on), for the tests and fuzzers that must see any read
# outside a model. The runtime library itself is built freestanding and uninstrumented, so
# that its symbol check stays meaningful; this copy is never shipped. It is a set of objects,
# not a second runtime library: instrumented code needs the sanitizers' runtime, so an
# archive of it would be a "runtime" that fails the purity rule. Its objects go into
# puppet_tiny_model, the test support library every checked test links.
function(puppet_add_runtime_checked)
  if(TARGET puppet_runtime_checked)
    return()
  endif()
  get_target_property(runtime_sources puppet_runtime_objects SOURCES)
  set(sources "")
  foreach(source ${runtime_sources})
    if(NOT IS_ABSOLUTE "${source}")
      set(source "${PROJECT_SOURCE_DIR}/runtime/${source}")
    endif()
    list(APPEND sources "${source}")
  endforeach()
  add_library(puppet_runtime_checked OBJECT ${sources})
  target_include_directories(puppet_runtime_checked PUBLIC ${PROJECT_SOURCE_DIR}/runtime/include
                                                           ${PROJECT_SOURCE_DIR}/runtime/src)
  target_link_libraries(puppet_runtime_checked PRIVATE puppet_runtime_warnings)
  target_compile_options(puppet_runtime_checked PRIVATE -fno-exceptions -fno-rtti)
  if(TARGET puppet_sanitizers)
    target_link_libraries(puppet_runtime_checked PUBLIC puppet_sanitizers)
  endif()
  # The tiny model (tests/runtime/model/tiny_model.h): a valid model made without the trainer.
  add_library(puppet_tiny_model STATIC ${PROJECT_SOURCE_DIR}/tests/runtime/model/tiny_model.cpp)
  target_include_directories(puppet_tiny_model PUBLIC ${PROJECT_SOURCE_DIR}/tests/runtime/model)
  target_link_libraries(puppet_tiny_model PUBLIC puppet_runtime_checked)
  if(TARGET puppet_desktop_options)
    target_link_libraries(puppet_tiny_model PRIVATE puppet_desktop_options)
  endif()
endfunction()
