# Cortex-M4F under a flight team's toolchain file that picks newlib-nano (--specs=nano.specs)
# for everything it compiles and links, as tests/cross/boards.sh uses it: the test board
# mps2-an386 composes its semihosting library (--specs=rdimon.specs) with it.
include("${CMAKE_CURRENT_LIST_DIR}/../../../cmake/toolchains/cortex-m4f.cmake")
string(APPEND CMAKE_C_FLAGS_INIT " --specs=nano.specs")
