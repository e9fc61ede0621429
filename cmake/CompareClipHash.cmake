# cmake -DRUN="program;args..." -DEXPECTED=0123456789abcdef -P CompareClipHash.cmake
# Runs a clip-hash program (puppet-clip-hash, or the firmware under QEMU), and fails unless
# it exits 0 and prints "hash 0x<EXPECTED>". The cross builds' ctest uses it to hold every
# target to the host's fingerprint.
execute_process(COMMAND ${RUN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 280)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the run failed (${rc})")
endif()
string(REGEX MATCH "hash 0x([0-9a-f]+)" found "${out}")
if(NOT found)
  message(FATAL_ERROR "the run printed no hash")
endif()
set(got "${CMAKE_MATCH_1}")
string(TOLOWER "${EXPECTED}" expected)
string(REGEX REPLACE "^0x" "" expected "${expected}")
if(NOT got STREQUAL expected)
  message(FATAL_ERROR "hash 0x${got} differs from the host's 0x${expected}")
endif()
message("hash 0x${expected}: the same as the host's")
