# The C and C++ test programs, one folder per kind:
#   memo/          the memo's checks (section 4), Basilisk's two extra unit cases, and the
#                  input-policy checks (bad input, parameter edits, overlapping buffers)
#   abi/           the header, the version, the exports, the payload layouts against
#                  Basilisk's, the status names, the Legacy Code Tool call sequence
#   freestanding/  the library in a program without a C library, and what it links
#   consumers/     a downstream CMake project (built by tests/install)
#   cross/         the cross check: 50,000 cases, bit for bit against the host (tests/cross/run.sh)
#   support/       the test support's own check (tests/support/c/portable_math.h against libm)
#   boards/        the QEMU boards a bare-metal cross build runs the checks on (board.cmake)
#   windows/       an FMI master for the FMUs' Windows and Linux binaries (tests/windows/run.sh)
#   common/        what the programs share: the input messages of an update, and its entry point
#
# A cross build (CMAKE_CROSSCOMPILING) builds memo/ and cross/ for the target and runs them
# there, through the toolchain's CMAKE_CROSSCOMPILING_EMULATOR or the test board's QEMU;
# what runs on the host or inspects host binaries (abi/, freestanding/, support/, the
# no-panic check of the shared library) is left out.

# The C side under AddressSanitizer and UndefinedBehaviorSanitizer (gcc or clang), in a
# build directory of its own: every finding aborts the test.
option(SUNSAFEPOINT_SANITIZE "Build and run the C tests under ASan and UBSan" OFF)
set(_sunsafepoint_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# Builds every C test program: `cmake --build <dir> --target sunsafepoint_c_tests`.
add_custom_target(sunsafepoint_c_tests)

include(boards/board.cmake)
if(SUNSAFEPOINT_TEST_PROGRAMS)
  add_subdirectory(memo)
  add_subdirectory(cross)
endif()

if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(support)
  add_subdirectory(abi)
  add_subdirectory(freestanding)

  # No panic path reachable from the exported functions of the release library (see
  # tests/no_panic_reachable.py and docs/verification.md).
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME release.no_panic_reachable
    COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/tests/no_panic_reachable.py" "${SUNSAFEPOINT_SHARED_LIB}")
endif()
