# cmake -DMODULE=<cmake/SunsafepointRustTarget.cmake> -DRUSTC=<rustc> -P refuse.cmake
# A hard-float Rust target given for a soft-float C compiler (arm-none-eabi-gcc
# -mcpu=cortex-m4 -mthumb: __SOFTFP__) is refused, naming the float ABI; the registered test
# matches the message.
# Verifies: SSP-BLD-9
include("${MODULE}")
sunsafepoint_c_abi(c "#define __arm__ 1\n#define __ARM_ARCH 7\n#define __ARM_ARCH_PROFILE 77\n#define __ARM_ARCH_7EM__ 1\n#define __SOFTFP__ 1\n#define __BYTE_ORDER__ __ORDER_LITTLE_ENDIAN__\n#define __SIZEOF_POINTER__ 4\n")
sunsafepoint_check_rust_target("${RUSTC}" thumbv7em-none-eabi c "arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb")
message(STATUS "thumbv7em-none-eabi accepted")
sunsafepoint_check_rust_target("${RUSTC}" thumbv7em-none-eabihf c "arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb")
