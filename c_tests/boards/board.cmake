# The test board of a bare-metal cross build: start code, link script, a C runtime, and the
# QEMU command line as CTest's emulator, so that a flight team's own toolchain file is enough
# to run the C checks on the target (`-DSUNSAFEPOINT_TEST_BOARD=<board>`):
#   mps2-an386  Cortex-M4F  qemu-system-arm -M mps2-an386        newlib's semihosting C library
#   mps2-an500  Cortex-M7   qemu-system-arm -M mps2-an500        (libnewlib-arm-none-eabi)
#   mps2-an505  Cortex-M33  qemu-system-arm -M mps2-an505
#   leon3       LEON3       qemu-system-sparc -M leon3_generic   this folder's runtime (leon3/)
# On the Cortex-M boards the start code is the bare-metal example's (examples/bare-metal:
# startup.c, and link.ld on the AN386 and AN500; the AN505 has its memory map of its own,
# mps2/an505.ld), and command line and exit status pass through ARM semihosting; on the
# LEON3 the emulator wrapper loads the command line into RAM and reads the exit status from
# the program's last line. Linux targets need no board: their toolchain file's
# CMAKE_CROSSCOMPILING_EMULATOR (qemu-user) runs the programs; so does a bare-metal one's.
#
# The board's link settings compose with the toolchain's own (_sunsafepoint_toolchain_links):
# a C library the toolchain already chose with --specs is kept where it can serve (rdimon.specs
# is not given twice, nano.specs takes rdimon.specs beside it) and refused where it cannot
# (nosys.specs, -nostdlib); a link script of the toolchain's, made for the flight hardware's
# memory map, is left out of the test programs' links, which run on QEMU's.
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
    "QEMU board the C checks of a bare-metal cross build run on: mps2-an386, mps2-an500, mps2-an505 or leon3")
set_property(CACHE SUNSAFEPOINT_TEST_BOARD PROPERTY STRINGS mps2-an386 mps2-an500 mps2-an505 leon3)

set(_board_dir "${CMAKE_CURRENT_LIST_DIR}")
set(SUNSAFEPOINT_TEST_PROGRAMS ON)
set(SUNSAFEPOINT_BOARD_START_SOURCES "")
set(SUNSAFEPOINT_BOARD_LINK_OPTIONS "")
set(SUNSAFEPOINT_BOARD_INCLUDE_DIRS "")

if(SUNSAFEPOINT_TEST_BOARD STREQUAL "")
  # A bare-metal toolchain file that names its own emulator (qemu-arm's user mode serves
  # newlib's semihosting, for A- and R-profile cores) runs the C checks as a Linux one does.
  if(CMAKE_CROSSCOMPILING AND NOT CMAKE_SYSTEM_NAME STREQUAL "Linux" AND NOT CMAKE_SYSTEM_NAME STREQUAL "Windows"
     AND NOT CMAKE_CROSSCOMPILING_EMULATOR)
    set(SUNSAFEPOINT_TEST_PROGRAMS OFF)
    message(STATUS "sunsafepoint: no test board for ${CMAKE_SYSTEM_NAME}: the C checks are not built "
                   "(-DSUNSAFEPOINT_TEST_BOARD=mps2-an386, mps2-an500, mps2-an505 or leon3 runs them under QEMU)")
  endif()
  return()
endif()

if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "SUNSAFEPOINT_TEST_BOARD=${SUNSAFEPOINT_TEST_BOARD} needs a cross build "
                      "(-DCMAKE_TOOLCHAIN_FILE=... for the board's processor)")
endif()

include("${_board_dir}/toolchain_links.cmake")

if(SUNSAFEPOINT_TEST_BOARD MATCHES "^mps2-an(386|500|505)$")
  set(_board_link_script "${PROJECT_SOURCE_DIR}/examples/bare-metal/link.ld")
  if(SUNSAFEPOINT_TEST_BOARD STREQUAL "mps2-an505")
    set(_board_link_script "${_board_dir}/mps2/an505.ld")
  endif()
elseif(SUNSAFEPOINT_TEST_BOARD STREQUAL "leon3")
  set(_board_link_script "${_board_dir}/leon3/leon3.ld")
else()
  message(FATAL_ERROR "SUNSAFEPOINT_TEST_BOARD=${SUNSAFEPOINT_TEST_BOARD}: not a test board "
                      "(mps2-an386, mps2-an500, mps2-an505 or leon3)")
endif()

_sunsafepoint_toolchain_links(_toolchain)
if(_toolchain_SCRIPTS)
  # Refusing would ask for a second toolchain file just for the tests: the toolchain's script
  # describes the flight hardware, while the test programs load into QEMU's memory map, which
  # is the board's to give (and two scripts would both place the sections).
  list(JOIN _toolchain_SCRIPTS ", " _shown)
  message(STATUS "sunsafepoint: the toolchain's link script, ${_shown}, is left out of the test programs' links: "
                 "they run on QEMU's ${SUNSAFEPOINT_TEST_BOARD} with ${_board_link_script}")
endif()

if(SUNSAFEPOINT_TEST_BOARD MATCHES "^mps2-")
  # The test programs read their command line and write their results through semihosting:
  # newlib's librdimon.
  if(_toolchain_NOSYS)
    list(JOIN _toolchain_NOSYS ", " _shown)
    message(FATAL_ERROR "SUNSAFEPOINT_TEST_BOARD=${SUNSAFEPOINT_TEST_BOARD}: the toolchain links with ${_shown}, "
                        "newlib's system calls as stubs, and the board's test programs read their command line and "
                        "write their results through semihosting (newlib's librdimon, --specs=rdimon.specs), which "
                        "does not link beside nosys.specs. Configure the tests with a toolchain file without "
                        "--specs=nosys.specs (the flight images can take it with target_link_options), or without "
                        "SUNSAFEPOINT_TEST_BOARD (the C checks are then not built).")
  endif()
  if(_toolchain_NO_LIBS)
    list(JOIN _toolchain_NO_LIBS ", " _shown)
    message(FATAL_ERROR "SUNSAFEPOINT_TEST_BOARD=${SUNSAFEPOINT_TEST_BOARD}: the toolchain links with ${_shown}, "
                        "without the C library, and the board's test programs need newlib's (stdio over "
                        "semihosting). Configure the tests with a toolchain file without it, or without "
                        "SUNSAFEPOINT_TEST_BOARD (the C checks are then not built).")
  endif()
  # rdimon.specs given twice fails every link ("attempt to rename spec 'link_gcc_c_sequence'
  # to already defined spec"): given by the board only where the toolchain's flags lack it.
  set(_shown "")
  if(_toolchain_SPECS)
    list(JOIN _toolchain_SPECS ", " _shown)
    set(_shown "the toolchain's ${_shown}")
  endif()
  if(_toolchain_RDIMON STREQUAL "ALL")
    set(_board_c_library "")
  elseif(_toolchain_RDIMON)
    list(JOIN _toolchain_RDIMON "," _configs)
    set(_board_c_library "$<$<NOT:$<CONFIG:${_configs}>>:--specs=rdimon.specs>")
    string(APPEND _shown "; the board's --specs=rdimon.specs in other configurations than ${_configs}")
  else()
    set(_board_c_library --specs=rdimon.specs)
    string(APPEND _shown "; the board's --specs=rdimon.specs")
  endif()
  if(_toolchain_SPECS MATCHES "(^|[/;=])nano\\.specs ")
    # newlib-nano's printf has no floating point unless asked: the checks' failure
    # messages print values.
    list(APPEND _board_c_library -Wl,--undefined=_printf_float)
    string(APPEND _shown ", -Wl,--undefined=_printf_float")
  endif()
  string(REGEX REPLACE "^; " "" _shown "${_shown}")
  message(STATUS "sunsafepoint: the test programs' C library: ${_shown}")

  set(SUNSAFEPOINT_BOARD_START_SOURCES "${PROJECT_SOURCE_DIR}/examples/bare-metal/startup.c")
  set(SUNSAFEPOINT_BOARD_INCLUDE_DIRS "${PROJECT_SOURCE_DIR}/examples/bare-metal")
  set(SUNSAFEPOINT_BOARD_LINK_OPTIONS "-T${_board_link_script}" -Wl,--gc-sections -Wl,--no-warn-execstack)
  add_library(sunsafepoint_test_board OBJECT ${SUNSAFEPOINT_BOARD_START_SOURCES} "${_board_dir}/mps2/semihosting.c")
  target_include_directories(sunsafepoint_test_board PRIVATE ${SUNSAFEPOINT_BOARD_INCLUDE_DIRS})
  # newlib with semihosting system calls (librdimon), without its start files: the
  # example's start code is the one that knows the memory map and the FPU.
  target_link_options(sunsafepoint_test_board INTERFACE ${_board_c_library} -nostartfiles
                      ${SUNSAFEPOINT_BOARD_LINK_OPTIONS})
  set(CMAKE_CROSSCOMPILING_EMULATOR bash "${_board_dir}/mps2/qemu.sh" "${SUNSAFEPOINT_TEST_BOARD}")
else()
  # Where qemu.sh loads the command line: just above the megabyte that leon3.ld uses.
  set(_command_line_address 0x40100000)
  set(SUNSAFEPOINT_BOARD_START_SOURCES "${_board_dir}/leon3/start.c")
  set(SUNSAFEPOINT_BOARD_INCLUDE_DIRS "${_board_dir}/leon3")
  set(SUNSAFEPOINT_BOARD_LINK_OPTIONS -nostdlib "-T${_board_link_script}" -Wl,--gc-sections
      -Wl,--no-warn-execstack -Wl,--build-id=none)
  add_library(sunsafepoint_test_board OBJECT ${SUNSAFEPOINT_BOARD_START_SOURCES} "${_board_dir}/leon3/runtime.c")
  target_include_directories(sunsafepoint_test_board PRIVATE ${SUNSAFEPOINT_BOARD_INCLUDE_DIRS})
  # The runtime's <stdio.h>, <string.h> and <math.h>, for the runtime and its programs.
  target_include_directories(sunsafepoint_test_board SYSTEM PUBLIC "${_board_dir}/leon3/include")
  target_link_options(sunsafepoint_test_board INTERFACE ${SUNSAFEPOINT_BOARD_LINK_OPTIONS}
                      "-Wl,--defsym=__command_line=${_command_line_address}")
  set(CMAKE_CROSSCOMPILING_EMULATOR bash "${_board_dir}/leon3/qemu.sh" ${_command_line_address})
endif()
target_compile_options(sunsafepoint_test_board PRIVATE -ffunction-sections -fdata-sections)
target_compile_definitions(sunsafepoint_test_board INTERFACE main=sunsafepoint_test_main)
message(STATUS "sunsafepoint: C checks on the ${SUNSAFEPOINT_TEST_BOARD} board, run by: ${CMAKE_CROSSCOMPILING_EMULATOR}")
