# cmake -DCOMPILER=... -DLANGUAGE=c|c++ -DSTD=... -DHEADER=... -P header_alone.cmake
# Compiles the header as the whole translation unit, in one language and standard with
# every warning an error, so it cannot lean on anything included before it.
# Verifies: SSP-ABI-7
set(flags -Wall -Wextra -Wpedantic -Werror)
if(LANGUAGE STREQUAL "c")
  list(APPEND flags -Wstrict-prototypes)
endif()
execute_process(COMMAND "${COMPILER}" -std=${STD} ${flags} -fsyntax-only -x ${LANGUAGE} "${HEADER}"
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${HEADER} does not compile on its own as ${LANGUAGE} (-std=${STD})")
endif()
