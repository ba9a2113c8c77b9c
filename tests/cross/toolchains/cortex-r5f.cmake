# Cortex-R5F (Armv7-R, VFPv3-D16, hard-float calls), bare metal with newlib and ARM
# semihosting (rdimon.specs: its own start files, command line and exit status). The test
# programs run under qemu-arm's user mode, which serves semihosting, on its Cortex-R5F model.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_C_FLAGS_INIT "-mcpu=cortex-r5 -mfpu=vfpv3-d16 -mfloat-abi=hard")
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=rdimon.specs")
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-arm -cpu cortex-r5f)
