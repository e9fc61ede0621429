# cmake -DNM=... -DELF=firmware.elf -P CheckFirmwareSymbols.cmake
# The firmware links no C or C++ library, so an allocator or exception support would already
# fail the link; this names what must never be in the image even if a library were added:
# allocation (malloc, _sbrk, operator new), exceptions (__cxa_*, unwinding) and the soft-float
# helpers of a core without an FPU (__aeabi_f*, __aeabi_d*, the GCC __*sf*/__*df* family).
execute_process(COMMAND ${NM} ${ELF} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${ELF}")
endif()
string(REGEX MATCHALL "[^\n]+" lines "${symbols}")
set(bad "")
foreach(line ${lines})
  string(REGEX REPLACE "^.* " "" sym "${line}")
  if(sym MATCHES "^(malloc|calloc|realloc|free|_sbrk|_Zn[wa].*|_Zd[la].*|__cxa_.*|_Unwind_.*|__gxx_personality.*|__aeabi_[fd].*|__aeabi_[ui]?[fd]2.*|__(add|sub|mul|div|neg|cmp|eq|ne|lt|le|gt|ge|unord)[sd]f[23].*|__float.*|__fix.*|__extend.*|__trunc.*)$")
    list(APPEND bad "${sym}")
  endif()
endforeach()
if(bad)
  message(FATAL_ERROR "${ELF} contains forbidden symbols: ${bad}")
endif()
