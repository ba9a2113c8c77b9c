# The test board of a bare-metal cross build: start code, link script, a C runtime, and the
# QEMU command line as CTest's emulator, so that a flight team's own toolchain file is enough
# to run the C checks on the target (`-DSUNSAFEPOINT_TEST_BOARD=<board>`):
#   mps2-an386  Cortex-M4F  qemu-system-arm -M mps2-an386        newlib's semihosting C library
#   mps2-an500  Cortex-M7   qemu-system-arm -M mps2-an500        (libnewlib-arm-none-eabi)
#   leon3       LEON3       qemu-system-sparc -M leon3_generic   this folder's runtime (leon3/)
# On the Cortex-M boards the start code is the bare-metal example's (examples/bare-metal:
# startup.c, link.ld), and command line and exit status pass through ARM semihosting; on
# the LEON3 the emulator wrapper loads the command line into RAM and reads the exit status
# from the program's last line. Linux targets need no board: their toolchain file's
# CMAKE_CROSSCOMPILING_EMULATOR (qemu-user) runs the programs.
#
# Sets, for c_tests/:
#   SUNSAFEPOINT_TEST_PROGRAMS         whether test programs can be linked and run here
#   CMAKE_CROSSCOMPILING_EMULATOR      the board's QEMU command (in c_tests/ and below)
#   SUNSAFEPOINT_BOARD_START_SOURCES   start code, for a freestanding program (-nostdlib)
#   SUNSAFEPOINT_BOARD_LINK_OPTIONS    its link script and options
#   SUNSAFEPOINT_BOARD_INCLUDE_DIRS    headers of the start code
# and the object library sunsafepoint_test_board: the runtime for a program with a C-style
# main (argc, argv) and <stdio.h>; linking it renames the program's main to
# sunsafepoint_test_main, which the board's own main calls with the command line.
set(SUNSAFEPOINT_TEST_BOARD "$ENV{SUNSAFEPOINT_TEST_BOARD}" CACHE STRING
    "QEMU board the C checks of a bare-metal cross build run on: mps2-an386, mps2-an500 or leon3")
set_property(CACHE SUNSAFEPOINT_TEST_BOARD PROPERTY STRINGS mps2-an386 mps2-an500 leon3)

set(_board_dir "${CMAKE_CURRENT_LIST_DIR}")
set(SUNSAFEPOINT_TEST_PROGRAMS ON)
set(SUNSAFEPOINT_BOARD_START_SOURCES "")
set(SUNSAFEPOINT_BOARD_LINK_OPTIONS "")
set(SUNSAFEPOINT_BOARD_INCLUDE_DIRS "")

if(SUNSAFEPOINT_TEST_BOARD STREQUAL "")
  if(CMAKE_CROSSCOMPILING AND NOT CMAKE_SYSTEM_NAME STREQUAL "Linux" AND NOT CMAKE_SYSTEM_NAME STREQUAL "Windows")
    set(SUNSAFEPOINT_TEST_PROGRAMS OFF)
    message(STATUS "sunsafepoint: no test board for ${CMAKE_SYSTEM_NAME}: the C checks are not built "
                   "(-DSUNSAFEPOINT_TEST_BOARD=mps2-an386, mps2-an500 or leon3 runs them under QEMU)")
  endif()
  return()
endif()

if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "SUNSAFEPOINT_TEST_BOARD=${SUNSAFEPOINT_TEST_BOARD} needs a cross build "
                      "(-DCMAKE_TOOLCHAIN_FILE=... for the board's processor)")
endif()

if(SUNSAFEPOINT_TEST_BOARD MATCHES "^mps2-an(386|500)$")
  set(SUNSAFEPOINT_BOARD_START_SOURCES "${PROJECT_SOURCE_DIR}/examples/bare-metal/startup.c")
  set(SUNSAFEPOINT_BOARD_INCLUDE_DIRS "${PROJECT_SOURCE_DIR}/examples/bare-metal")
  set(SUNSAFEPOINT_BOARD_LINK_OPTIONS "-T${PROJECT_SOURCE_DIR}/examples/bare-metal/link.ld" -Wl,--gc-sections
      -Wl,--no-warn-execstack)
  add_library(sunsafepoint_test_board OBJECT ${SUNSAFEPOINT_BOARD_START_SOURCES} "${_board_dir}/mps2/semihosting.c")
  target_include_directories(sunsafepoint_test_board PRIVATE ${SUNSAFEPOINT_BOARD_INCLUDE_DIRS})
  # newlib with semihosting system calls (librdimon), without its start files: the
  # example's start code is the one that knows the memory map and the FPU.
  target_link_options(sunsafepoint_test_board INTERFACE --specs=rdimon.specs -nostartfiles ${SUNSAFEPOINT_BOARD_LINK_OPTIONS})
  set(CMAKE_CROSSCOMPILING_EMULATOR bash "${_board_dir}/mps2/qemu.sh" "${SUNSAFEPOINT_TEST_BOARD}")
elseif(SUNSAFEPOINT_TEST_BOARD STREQUAL "leon3")
  # Where qemu.sh loads the command line: just above the megabyte that leon3.ld uses.
  set(_command_line_address 0x40100000)
  set(SUNSAFEPOINT_BOARD_START_SOURCES "${_board_dir}/leon3/start.c")
  set(SUNSAFEPOINT_BOARD_INCLUDE_DIRS "${_board_dir}/leon3")
  set(SUNSAFEPOINT_BOARD_LINK_OPTIONS -nostdlib "-T${_board_dir}/leon3/leon3.ld" -Wl,--gc-sections
      -Wl,--no-warn-execstack -Wl,--build-id=none)
  add_library(sunsafepoint_test_board OBJECT ${SUNSAFEPOINT_BOARD_START_SOURCES} "${_board_dir}/leon3/runtime.c")
  target_include_directories(sunsafepoint_test_board PRIVATE ${SUNSAFEPOINT_BOARD_INCLUDE_DIRS})
  # The runtime's <stdio.h>, <string.h> and <math.h>, for the runtime and its programs.
  target_include_directories(sunsafepoint_test_board SYSTEM PUBLIC "${_board_dir}/leon3/include")
  target_link_options(sunsafepoint_test_board INTERFACE ${SUNSAFEPOINT_BOARD_LINK_OPTIONS}
                      "-Wl,--defsym=__command_line=${_command_line_address}")
  set(CMAKE_CROSSCOMPILING_EMULATOR bash "${_board_dir}/leon3/qemu.sh" ${_command_line_address})
else()
  message(FATAL_ERROR "SUNSAFEPOINT_TEST_BOARD=${SUNSAFEPOINT_TEST_BOARD}: not a test board "
                      "(mps2-an386, mps2-an500 or leon3)")
endif()
target_compile_options(sunsafepoint_test_board PRIVATE -ffunction-sections -fdata-sections)
target_compile_definitions(sunsafepoint_test_board INTERFACE main=sunsafepoint_test_main)
message(STATUS "sunsafepoint: C checks on the ${SUNSAFEPOINT_TEST_BOARD} board, run by: ${CMAKE_CROSSCOMPILING_EMULATOR}")
