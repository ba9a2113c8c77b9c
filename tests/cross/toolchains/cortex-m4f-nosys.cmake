# Cortex-M4F under a flight team's toolchain file that links with newlib's system-call stubs
# (--specs=nosys.specs), as tests/cross/boards.sh uses it: the test board mps2-an386, whose
# programs talk through semihosting, is to refuse it at configure.
include("${CMAKE_CURRENT_LIST_DIR}/../../../cmake/toolchains/cortex-m4f.cmake")
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=nosys.specs")
