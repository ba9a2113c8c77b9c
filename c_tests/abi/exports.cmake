# cmake -DNM=... -DOBJDUMP=... -DLIBRARY=... -DSONAME=... -DHEADER=... -P exports.cmake
# Fails unless the shared library's defined dynamic symbols are exactly the functions the
# header declares (give or take the symbols the linker itself defines), and its SONAME is
# SONAME.
# Verifies: SSP-ABI-4

execute_process(COMMAND "${NM}" -D --defined-only "${LIBRARY}"
  OUTPUT_VARIABLE nm_output RESULT_VARIABLE nm_result)
if(NOT nm_result EQUAL 0)
  message(FATAL_ERROR "${NM} -D --defined-only ${LIBRARY} failed")
endif()

# Lines are "address type name" (with @version suffixes on versioned symbols).
set(linker_defined _init _fini _edata _end __bss_start)
set(exported "")
string(REPLACE "\n" ";" nm_lines "${nm_output}")
foreach(line IN LISTS nm_lines)
  if(line MATCHES "^[0-9a-fA-F]* +([A-Za-z]) +([^@ ]+)")
    set(type "${CMAKE_MATCH_1}")
    set(name "${CMAKE_MATCH_2}")
    if(name IN_LIST linker_defined)
      continue()
    endif()
    if(NOT type STREQUAL "T")
      message(SEND_ERROR "exported non-function symbol: ${line}")
    endif()
    list(APPEND exported "${name}")
  endif()
endforeach()

# Function declarations in the header start a line: "<type words> [*]SunSafePoint_name(",
# such as "int32_t SunSafePoint_reset(" or "const char *SunSafePoint_statusName(".
file(STRINGS "${HEADER}" declarations REGEX "^([A-Za-z_][A-Za-z0-9_]* )+\\*?SunSafePoint_[A-Za-z0-9_]*\\(")
set(declared "")
foreach(line IN LISTS declarations)
  string(REGEX MATCH "SunSafePoint_[A-Za-z0-9_]*" name "${line}")
  list(APPEND declared "${name}")
endforeach()

list(SORT exported)
list(SORT declared)
message(STATUS "exported: ${exported}")
message(STATUS "declared: ${declared}")
if(declared STREQUAL "")
  message(FATAL_ERROR "no SunSafePoint_* declarations found in ${HEADER}")
endif()
if(NOT exported STREQUAL declared)
  message(FATAL_ERROR "the shared library's exports differ from the header's functions")
endif()

execute_process(COMMAND "${OBJDUMP}" -p "${LIBRARY}" OUTPUT_VARIABLE dynamic RESULT_VARIABLE objdump_result)
if(NOT objdump_result EQUAL 0 OR NOT dynamic MATCHES "\n *SONAME +([^\n ]+)")
  message(FATAL_ERROR "no SONAME in ${LIBRARY}")
endif()
if(NOT CMAKE_MATCH_1 STREQUAL SONAME)
  message(FATAL_ERROR "SONAME is ${CMAKE_MATCH_1}, want ${SONAME}")
endif()
message(STATUS "SONAME: ${CMAKE_MATCH_1}")
