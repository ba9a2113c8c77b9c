# Armv7-A hard-float Linux with glibc, with the compiler's defaults (Debian's armhf: a
# VFPv3-D16 FPU, Thumb-2). The test programs run under qemu-arm on a VFPv3-D16 CPU model:
# QEMU's A-profile models all have D32, which would hide code that uses d16-d31.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_FIND_ROOT_PATH /usr/arm-linux-gnueabihf)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-arm -cpu cortex-r5f -L /usr/arm-linux-gnueabihf)
