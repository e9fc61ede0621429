# The fixed-point runtime: no heap, no floating point, no exceptions, no RTTI, no library
# beyond <stdint.h>/<stddef.h> and memcpy/memset. The flags make a violation a compile
# error; the symbol check after every build makes a stray dependency a build error.
add_library(puppet_runtime STATIC
  src/version.cpp
)
# One folder per room: fixed (Q-format math), model (the file, validated in place), jobs
# (one per step of a frame), instance (the C API and the frame's orchestration). Each lists
# its files in sources.cmake.
foreach(part fixed model jobs instance)
  include(src/${part}/sources.cmake OPTIONAL)
endforeach()
target_include_directories(puppet_runtime PUBLIC include PRIVATE src)
target_link_libraries(puppet_runtime PRIVATE puppet_runtime_warnings)
target_compile_options(puppet_runtime PRIVATE
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>
  -ffreestanding -fno-asynchronous-unwind-tables)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(puppet_runtime PRIVATE -mgeneral-regs-only)
endif()

if(NOT CMAKE_CROSSCOMPILING OR CMAKE_NM)
  add_custom_command(TARGET puppet_runtime POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIB=$<TARGET_FILE:puppet_runtime>
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckRuntimeSymbols.cmake
    COMMENT "Checking that the runtime needs nothing beyond memcpy/memset/memmove")
endif()
