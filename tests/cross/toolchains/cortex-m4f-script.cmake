# Cortex-M4F under a flight team's toolchain file that links its release images with the
# flight computer's memory map (-T, here a script that does not exist: the test board's
# programs are never to open it), as tests/cross/boards.sh uses it: the test board
# mps2-an386 leaves the script out of its programs' links, which run on QEMU's memory map.
include("${CMAKE_CURRENT_LIST_DIR}/../../../cmake/toolchains/cortex-m4f.cmake")
set(CMAKE_EXE_LINKER_FLAGS_RELEASE_INIT "-T${CMAKE_CURRENT_LIST_DIR}/flight-computer.ld -Wl,--print-memory-usage")
