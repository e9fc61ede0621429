# The bare-metal example firmware (toolchains/cortex-m*.cmake) and its hosted twin,
# puppet-clip-hash (every other build). Both run toolchains/firmware/clip_run.c: a model over
# a clip of user frames, with a fingerprint of every output bit, so equal fingerprints on
# two targets mean equal bits.
#
#   PUPPET_FIRMWARE_MODEL  a model file (puppet-train fit ... -o MODEL)
#   PUPPET_FIRMWARE_CLIP   a clip file (puppet-run frames RECORDING CLIP)
#   PUPPET_REFERENCE_HASH  the fingerprint another target gave (the host's): when set,
#                          ctest runs this build's program on the two files and compares
set(PUPPET_FIRMWARE_MODEL "" CACHE FILEPATH "The model the firmware carries in flash")
set(PUPPET_FIRMWARE_CLIP "" CACHE FILEPATH "The clip of user frames the firmware carries")
set(PUPPET_REFERENCE_HASH "" CACHE STRING "The host's fingerprint of the model over the clip")
# The tracker's twin (Linux targets: its workspace is near 1 MB, more than the boards' RAM).
set(PUPPET_TRACKER_FILE "" CACHE FILEPATH "A tracker file (puppet-train tracker fit ... -o)")
set(PUPPET_TRACKER_CLIP "" CACHE FILEPATH "A depth clip (puppet-run depth-frames DEPTH CLIP)")
set(PUPPET_TRACKER_REFERENCE_HASH "" CACHE STRING "The host's fingerprint of the tracker over it")
set(compare ${PROJECT_SOURCE_DIR}/cmake/CompareClipHash.cmake)

if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  add_executable(puppet-clip-hash clip_hash_main.c clip_run.c read_file.c)
  target_link_libraries(puppet-clip-hash PRIVATE puppet_runtime puppet_warnings)
  add_executable(puppet-tracker-hash tracker_hash_main.c tracker_clip.c clip_run.c read_file.c)
  target_link_libraries(puppet-tracker-hash PRIVATE puppet_runtime puppet_warnings)
  if(PUPPET_TRACKER_REFERENCE_HASH AND PUPPET_BUILD_TESTS)
    set(run ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:puppet-tracker-hash>
            ${PUPPET_TRACKER_FILE} ${PUPPET_TRACKER_CLIP})
    add_test(NAME tracker_hash_equals_host COMMAND ${CMAKE_COMMAND} "-DRUN=${run}"
             -DEXPECTED=${PUPPET_TRACKER_REFERENCE_HASH} -P ${compare})
    add_test(NAME tracker_hash_catches_one_flipped_bit COMMAND ${CMAKE_COMMAND}
             "-DRUN=${run};--perturb;3" -DEXPECTED=${PUPPET_TRACKER_REFERENCE_HASH} -P ${compare})
    set_tests_properties(tracker_hash_catches_one_flipped_bit PROPERTIES
      PASS_REGULAR_EXPRESSION "hash 0x[0-9a-f]+ differs from the host's")
  endif()
  if(PUPPET_REFERENCE_HASH AND PUPPET_BUILD_TESTS)
    set(run ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:puppet-clip-hash>
            ${PUPPET_FIRMWARE_MODEL} ${PUPPET_FIRMWARE_CLIP})
    add_test(NAME clip_hash_equals_host COMMAND ${CMAKE_COMMAND} "-DRUN=${run}"
             -DEXPECTED=${PUPPET_REFERENCE_HASH} -P ${compare})
    # The negative control: one flipped output bit must be caught (the run itself succeeds,
    # and the comparison names the other hash).
    add_test(NAME clip_hash_catches_one_flipped_bit COMMAND ${CMAKE_COMMAND}
             "-DRUN=${run};--perturb;7" -DEXPECTED=${PUPPET_REFERENCE_HASH} -P ${compare})
    set_tests_properties(clip_hash_catches_one_flipped_bit PROPERTIES
      PASS_REGULAR_EXPRESSION "hash 0x[0-9a-f]+ differs from the host's")
  endif()
  return()
endif()

# ---- bare metal ----
if(NOT PUPPET_FIRMWARE_MODEL OR NOT PUPPET_FIRMWARE_CLIP)
  message(STATUS "firmware: not built (set PUPPET_FIRMWARE_MODEL and PUPPET_FIRMWARE_CLIP; "
                 "scripts/cross.sh shows how)")
  return()
endif()
enable_language(ASM)
configure_file(data.S.in ${CMAKE_CURRENT_BINARY_DIR}/data.S @ONLY)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/data.S PROPERTIES
  OBJECT_DEPENDS "${PUPPET_FIRMWARE_MODEL};${PUPPET_FIRMWARE_CLIP}")
set_source_files_properties(memory.c PROPERTIES COMPILE_OPTIONS
  "-fno-builtin;-fno-tree-loop-distribute-patterns")

# firmware: the example; firmware-perturbed: the same with one output bit flipped, which
# the comparison must catch.
foreach(variant firmware firmware-perturbed)
  add_executable(${variant} main.c clip_run.c startup.c semihosting.c memory.c
                            ${CMAKE_CURRENT_BINARY_DIR}/data.S)
  set_target_properties(${variant} PROPERTIES SUFFIX .elf)
  target_link_libraries(${variant} PRIVATE puppet_runtime puppet_warnings)
  target_compile_options(${variant} PRIVATE -ffreestanding -ffunction-sections -fdata-sections)
  # No C or C++ library: any allocation, exception or libstdc++ use in the runtime fails here.
  target_link_options(${variant} PRIVATE -nostdlib -T${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld
                      -Wl,--gc-sections -Wl,-Map=$<TARGET_FILE:${variant}>.map)
  target_link_libraries(${variant} PRIVATE gcc)
  set_target_properties(${variant} PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)
  add_custom_command(TARGET ${variant} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:${variant}>
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckFirmwareSymbols.cmake
    COMMENT "Checking that ${variant} has no allocator, exception or soft-float code")
endforeach()
target_compile_definitions(firmware-perturbed PRIVATE FIRMWARE_PERTURB_FRAME=7)

# The symbol check's negative control: this core's own libgcc has the soft-float helpers,
# and the check must name them.
separate_arguments(cpu_flags UNIX_COMMAND "${PUPPET_CPU_FLAGS}")
execute_process(COMMAND ${CMAKE_C_COMPILER} ${cpu_flags} -print-libgcc-file-name
                OUTPUT_VARIABLE libgcc OUTPUT_STRIP_TRAILING_WHITESPACE)
add_test(NAME symbol_check_catches_soft_float COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
         -DELF=${libgcc} -P ${PROJECT_SOURCE_DIR}/cmake/CheckFirmwareSymbols.cmake)
set_tests_properties(symbol_check_catches_soft_float PROPERTIES
  PASS_REGULAR_EXPRESSION "forbidden.*__aeabi_dadd")

# Run both on QEMU's board for this core (the toolchain file names it) and compare.
set(PUPPET_FIRMWARE_MACHINE "${PUPPET_FIRMWARE_MACHINE}" CACHE STRING "qemu-system-arm -M board")
if(PUPPET_REFERENCE_HASH AND PUPPET_FIRMWARE_MACHINE)
  foreach(variant firmware firmware-perturbed)
    # Semihosting's output goes to stdout through the chardev; -monitor none and
    # -serial none keep QEMU from claiming the terminal.
    set(run qemu-system-arm -M ${PUPPET_FIRMWARE_MACHINE} -nographic -monitor none -serial none
            -chardev stdio,id=semihost
            -semihosting-config enable=on,target=native,chardev=semihost
            -kernel $<TARGET_FILE:${variant}>)
    add_test(NAME ${variant}_equals_host COMMAND ${CMAKE_COMMAND} "-DRUN=${run}"
             -DEXPECTED=${PUPPET_REFERENCE_HASH} -P ${compare})
    set_tests_properties(${variant}_equals_host PROPERTIES TIMEOUT 300)
  endforeach()
  set_tests_properties(firmware-perturbed_equals_host PROPERTIES
    PASS_REGULAR_EXPRESSION "hash 0x[0-9a-f]+ differs from the host's")
endif()
