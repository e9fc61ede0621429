# The model loader: the tiny model (made here, without the trainer) opens; truncations, random
# damage and every kind of wrong field are refused with the right status and message.
#
# The damage tests must see any read outside the model, so in sanitized builds they link a
# copy of the runtime compiled with the sanitizers (the runtime library itself is built
# freestanding, without them, for the symbol check).
get_target_property(runtime_sources puppet_runtime SOURCES)
set(runtime_checked_sources "")
foreach(source ${runtime_sources})
  if(NOT IS_ABSOLUTE "${source}")
    set(source "${PROJECT_SOURCE_DIR}/runtime/${source}")
  endif()
  list(APPEND runtime_checked_sources "${source}")
endforeach()
add_library(puppet_runtime_checked STATIC ${runtime_checked_sources})
target_include_directories(puppet_runtime_checked PUBLIC ${PROJECT_SOURCE_DIR}/runtime/include
                                                         ${PROJECT_SOURCE_DIR}/runtime/src)
target_link_libraries(puppet_runtime_checked PRIVATE puppet_runtime_warnings)
target_compile_options(puppet_runtime_checked PRIVATE -fno-exceptions -fno-rtti)
if(NOT PUPPET_RUNTIME_ONLY)
  target_link_libraries(puppet_runtime_checked PUBLIC puppet_sanitizers)
endif()

add_library(puppet_tiny_model STATIC tiny_model.cpp model_runs.cpp)
target_include_directories(puppet_tiny_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(puppet_tiny_model PUBLIC puppet_runtime_checked Catch2::Catch2)
if(NOT PUPPET_RUNTIME_ONLY)
  target_link_libraries(puppet_tiny_model PRIVATE puppet_desktop_options)
endif()

foreach(part open damage)
  puppet_add_test(test_runtime_model_${part} SOURCES test_model_${part}.cpp LIBS puppet_tiny_model)
endforeach()
