# Cortex-M4F under a flight team's QEMU toolchain file that links with newlib's semihosting
# C library itself (--specs=rdimon.specs), as tests/cross/boards.sh uses it: the test board
# mps2-an386 is not to give that specs file a second time.
include("${CMAKE_CURRENT_LIST_DIR}/../../../cmake/toolchains/cortex-m4f.cmake")
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=rdimon.specs")
