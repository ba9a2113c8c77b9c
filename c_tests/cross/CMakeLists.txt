# The cross check (check.c): the policy checks and 50,000 hashed cases, without libm, then
# each export's worst paths with the stack painted (stack.c). In a
# host build the program is the reference; in a cross build it runs on the target, and with
# SUNSAFEPOINT_CROSS_REFERENCE (the host program's output) the test cross.bit_identity
# compares its output with the host's line for line (bit_identity.cmake). On a test board it
# is a freestanding image (-nostdlib) over the board's start code.
set(SUNSAFEPOINT_CROSS_REFERENCE "" CACHE FILEPATH
    "Output of the host's cross_check, which cross.bit_identity compares the target's with")

if(SUNSAFEPOINT_TEST_BOARD MATCHES "^mps2-")
  set(_platform cortex_m.c)
elseif(SUNSAFEPOINT_TEST_BOARD STREQUAL "leon3")
  set(_platform leon3.c)
else()
  set(_platform hosted.c)
endif()
add_executable(cross_check check.c stack.c ${_platform} ${SUNSAFEPOINT_BOARD_START_SOURCES})
add_dependencies(sunsafepoint_c_tests cross_check)
target_link_libraries(cross_check PRIVATE sunsafepoint::static)
target_include_directories(cross_check PRIVATE ${SUNSAFEPOINT_BOARD_INCLUDE_DIRS})
set_target_properties(cross_check PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
# The four basic operations only, as the library's Rust (no contraction into FMA).
target_compile_options(cross_check PRIVATE -O2 -Wall -Wextra -Werror -ffp-contract=off -ffunction-sections -fdata-sections)
# The link map, for the library's share of the image (tests/cross/library_text.py).
target_link_options(cross_check PRIVATE "-Wl,-Map=$<TARGET_FILE:cross_check>.map" -Wl,--gc-sections)
if(SUNSAFEPOINT_BOARD_START_SOURCES)
  target_compile_options(cross_check PRIVATE -ffreestanding -fno-unwind-tables -fno-asynchronous-unwind-tables)
  target_link_options(cross_check PRIVATE -nostdlib ${SUNSAFEPOINT_BOARD_LINK_OPTIONS})
endif()

if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME cross.check COMMAND cross_check)
elseif(SUNSAFEPOINT_CROSS_REFERENCE)
  string(JOIN "|" _emulator ${CMAKE_CROSSCOMPILING_EMULATOR})
  add_test(NAME cross.bit_identity
    COMMAND "${CMAKE_COMMAND}" "-DEMULATOR=${_emulator}" "-DPROGRAM=$<TARGET_FILE:cross_check>"
            "-DREFERENCE=${SUNSAFEPOINT_CROSS_REFERENCE}" "-DOUTPUT=$<TARGET_FILE:cross_check>.out"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/bit_identity.cmake")
  set_tests_properties(cross.bit_identity PROPERTIES TIMEOUT 600)
endif()

# cross.object_coverage (tests/cross/object_coverage.py): the cross check run again under
# QEMU, traced: every branch direction and IT-conditional instruction of the library's code
# taken both ways, or a row of tests/cross/object_coverage_exceptions.txt for this processor,
# the value of SUNSAFEPOINT_OBJECT_COVERAGE (tests/cross/run.sh sets it on the flight
# processors).
set(SUNSAFEPOINT_OBJECT_COVERAGE "" CACHE STRING
    "Processor name under which cross.object_coverage reads its justified exceptions (empty: no such test)")
if(CMAKE_CROSSCOMPILING AND SUNSAFEPOINT_OBJECT_COVERAGE)
  # Its path, not the imported target, which CTest would run under the emulator.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  if(NOT SUNSAFEPOINT_BOARD_START_SOURCES)
    # qemu-user loads a PIE where it likes; the trace's address filter needs the link's.
    target_link_options(cross_check PRIVATE -no-pie)
  endif()
  string(REGEX REPLACE "objdump$" "" _tools "${CMAKE_OBJDUMP}")
  add_test(NAME cross.object_coverage
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/tests/cross/object_coverage.py"
            --processor "${SUNSAFEPOINT_OBJECT_COVERAGE}" --tools "${_tools}" --map "$<TARGET_FILE:cross_check>.map"
            --exceptions "${PROJECT_SOURCE_DIR}/tests/cross/object_coverage_exceptions.txt"
            "$<TARGET_FILE:cross_check>" "$<TARGET_FILE:sunsafepoint::static>"
            -- ${CMAKE_CROSSCOMPILING_EMULATOR} "$<TARGET_FILE:cross_check>")
  set_tests_properties(cross.object_coverage PROPERTIES TIMEOUT 600)
endif()
