# RV32IMAF (single-precision F, no compressed instructions), bare metal: a core that traps
# on a 16-bit instruction. Built and linked only (no test board).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR riscv32)
set(CMAKE_C_COMPILER riscv64-unknown-elf-gcc)
set(CMAKE_C_FLAGS_INIT "-march=rv32imaf -mabi=ilp32f")
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
