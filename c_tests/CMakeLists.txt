# The C and C++ test programs, one folder per kind:
#   memo/          the memo's checks (section 4), Basilisk's two extra unit cases, and the
#                  input-policy checks (bad input, parameter edits, overlapping buffers)
#   abi/           the header, the version, the exports, the payload layouts against
#                  Basilisk's, the status names, the Legacy Code Tool call sequence
#   freestanding/  the library in a program without a C library, and what it links
#   consumers/     a downstream CMake project (built by tests/install)
#   cross/         the cross test program and its start code (tests/cross/run.sh)
#   windows/       an FMI master for the FMUs' Windows and Linux binaries (tests/windows/run.sh)
#   common/        what the programs share: the input messages of an update, and its entry point

# The C side under AddressSanitizer and UndefinedBehaviorSanitizer (gcc or clang), in a
# build directory of its own: every finding aborts the test.
option(SUNSAFEPOINT_SANITIZE "Build and run the C tests under ASan and UBSan" OFF)
set(_sunsafepoint_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# Builds every C test program: `cmake --build <dir> --target sunsafepoint_c_tests`.
add_custom_target(sunsafepoint_c_tests)

add_subdirectory(memo)
add_subdirectory(abi)
add_subdirectory(freestanding)

# No panic path reachable from the exported functions of the release library (see
# tests/no_panic_reachable.py and docs/verification.md).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME release.no_panic_reachable
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/tests/no_panic_reachable.py" "${SUNSAFEPOINT_SHARED_LIB}")
