# Fails when the runtime library needs any symbol other than memcpy, memset and memmove
# (and the ARM EABI integer helpers, which libgcc provides on every ARM target).
execute_process(COMMAND ${NM} -u ${LIB} OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${LIB}")
endif()
string(REGEX MATCHALL "[^ \t\n]+\n" lines "${undefined}")
set(bad "")
foreach(line ${lines})
  string(STRIP "${line}" sym)
  if(sym MATCHES "^(U|memcpy|memset|memmove|__aeabi_(u?idiv|u?idivmod|uldivmod|ldivmod|llsl|llsr|lasr|lmul|memcpy[48]?|memset[48]?|memmove[48]?|memclr[48]?))$")
    continue()
  endif()
  # Position-independent code on 32-bit ARM (Debian builds PIE by default) refers to the
  # GOT by name; the linker defines it, no library does.
  if(sym STREQUAL "_GLOBAL_OFFSET_TABLE_")
    continue()
  endif()
  if(sym MATCHES ":$")  # the archive member's header
    continue()
  endif()
  list(APPEND bad "${sym}")
endforeach()
if(bad)
  message(FATAL_ERROR "runtime library ${LIB} needs forbidden symbols: ${bad}")
endif()
