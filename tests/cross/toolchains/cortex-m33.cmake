# Cortex-M33 (Armv8-M Mainline), hard-float calling convention, single-precision FPU
# (FPv5-SP), bare metal: a flight team's toolchain file, compiler and flags only, as the test
# board mps2-an505 (c_tests/boards/board.cmake) is to run the C checks under.
#   cmake -DCMAKE_TOOLCHAIN_FILE=tests/cross/toolchains/cortex-m33.cmake -DSUNSAFEPOINT_TEST_BOARD=mps2-an505 ...
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_C_FLAGS_INIT "-mcpu=cortex-m33 -mthumb -mfpu=fpv5-sp-d16 -mfloat-abi=hard")
set(CMAKE_CXX_FLAGS_INIT "${CMAKE_C_FLAGS_INIT}")
set(CMAKE_ASM_FLAGS_INIT "${CMAKE_C_FLAGS_INIT}")

# No start code or C library stubs to link a test executable with: compiler checks build a
# static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
