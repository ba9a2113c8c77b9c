# The freestanding library: what a C program without any C library gets from
# libsunsafepoint.a, and what the C libraries depend on (docs/freestanding.md).
#   freestanding.bare_program     bare_program.c linked -static -nostdlib -nostartfiles
#                                 -Wl,--gc-sections with only the archive and libgcc, run
#   freestanding.library_size     the library's bytes in that program, from its link map
#   freestanding.archive_members  no std, alloc, unwind or backtrace members; all exports
#   freestanding.shared_needed    libsunsafepoint.so needs at most libc
#   freestanding.static_link      `cc -static app.c libsunsafepoint.a -lm` without warnings
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(tool AR NM READELF)
  if(NOT CMAKE_${tool})
    string(TOLOWER ${tool} _tool)
    find_program(CMAKE_${tool} ${_tool} REQUIRED)
  endif()
endforeach()

# The bare program has its own _start, written for x86-64 Linux (the test machines).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  set(_map "${CMAKE_CURRENT_BINARY_DIR}/bare_program.map")
  add_executable(freestanding_bare_program bare_program.c)
  set_target_properties(freestanding_bare_program PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  # No stack protector: its canary lives in the C library's thread control block.
  target_compile_options(freestanding_bare_program PRIVATE -ffreestanding -fno-stack-protector
    -Wall -Wextra -Wpedantic -Werror)
  target_link_options(freestanding_bare_program PRIVATE -static -nostdlib -nostartfiles
    -Wl,--gc-sections "-Wl,-Map=${_map}")
  target_link_libraries(freestanding_bare_program PRIVATE sunsafepoint::static gcc)
  add_test(NAME freestanding.bare_program COMMAND freestanding_bare_program)
  add_test(NAME freestanding.library_size
    COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/tests/freestanding/library_size.py" "${_map}" "${SUNSAFEPOINT_STATIC_LIB}")
endif()

add_test(NAME freestanding.archive_members
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/archive_members.sh" "${CMAKE_AR}" "${CMAKE_NM}"
          "${SUNSAFEPOINT_STATIC_LIB}" "${SUNSAFEPOINT_INCLUDE_DIR}/sunsafepoint.h")
add_test(NAME freestanding.shared_needed
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/shared_needed.sh" "${CMAKE_READELF}" "${SUNSAFEPOINT_SHARED_LIB}")
add_test(NAME freestanding.static_link
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/static_link.sh" "${CMAKE_C_COMPILER}"
          "${PROJECT_SOURCE_DIR}/c_tests/memo/check1_nominal.c" "${SUNSAFEPOINT_STATIC_LIB}"
          "${SUNSAFEPOINT_INCLUDE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/static_link")
