# LEON3 (SPARC V8 with hardware floating point), bare metal, built with Debian's SPARC
# compiler in 32-bit mode. It has no 32-bit C library or libgcc: programs are freestanding
# and bring their own start code and link script.
#   cmake -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/leon3.cmake ...
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR sparc)

set(CMAKE_C_COMPILER sparc64-linux-gnu-gcc)
set(CMAKE_ASM_COMPILER sparc64-linux-gnu-gcc)
set(CMAKE_C_FLAGS_INIT "-m32 -mcpu=leon3 -ffreestanding -fno-pie")
set(CMAKE_ASM_FLAGS_INIT "${CMAKE_C_FLAGS_INIT}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-nostdlib -no-pie -static")

set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
