# cmake -DMODULE=<cmake/SunsafepointRustTarget.cmake> -P derive.cmake
# The Rust target and flags derived from C compilers' predefined macros, for the processors
# of docs/integration.md. Each case holds the macros that decide, as the named compiler and
# flags print them (`<cc> <flags> -dM -E - </dev/null`, GCC 12), and the target the Rust
# project documents for that processor and ABI.
# Verifies: SSP-BLD-9
include("${MODULE}")

set(cases
  "arm-none-eabi-gcc -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard|Generic|thumbv7em-none-eabihf||__arm__ 1,__ARM_ARCH 7,__ARM_ARCH_PROFILE 77,__ARM_ARCH_7EM__ 1,__ARM_PCS_VFP 1,__ARM_FP 4,__ARM_FEATURE_FMA 1,__BYTE_ORDER__ __ORDER_LITTLE_ENDIAN__,__SIZEOF_POINTER__ 4"
  "arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb|Generic|thumbv7em-none-eabi||__arm__ 1,__ARM_ARCH 7,__ARM_ARCH_PROFILE 77,__ARM_ARCH_7EM__ 1,__SOFTFP__ 1,__BYTE_ORDER__ __ORDER_LITTLE_ENDIAN__,__SIZEOF_POINTER__ 4"
  "arm-none-eabi-gcc -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=softfp|Generic|thumbv7em-none-eabi||__arm__ 1,__ARM_ARCH 7,__ARM_ARCH_PROFILE 77,__ARM_ARCH_7EM__ 1,__ARM_FP 4,__ARM_FEATURE_FMA 1,__BYTE_ORDER__ __ORDER_LITTLE_ENDIAN__,__SIZEOF_POINTER__ 4"
  "arm-none-eabi-gcc -mcpu=cortex-m3 -mthumb|Generic|thumbv7m-none-eabi||__arm__ 1,__ARM_ARCH 7,__ARM_ARCH_PROFILE 77,__ARM_ARCH_7M__ 1,__SOFTFP__ 1,__BYTE_ORDER__ __ORDER_LITTLE_ENDIAN__,__SIZEOF_POINTER__ 4"
  "arm-none-eabi-gcc -mcpu=cortex-m0 -mthumb|Generic|thumbv6m-none-eabi||__arm__ 1,__ARM_ARCH 6,__ARM_ARCH_PROFILE 77,__ARM_ARCH_6M__ 1,__SOFTFP__ 1,__BYTE_ORDER__ __ORDER_LITTLE_ENDIAN__,__SIZEOF_POINTER__ 4"
  "arm-none-eabi-gcc -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard|Generic|thumbv7em-none-eabihf|-C,target-cpu=cortex-m7,-C,target-feature=+fp64|__arm__ 1,__ARM_ARCH 7,__ARM_ARCH_PROFILE 77,__ARM_ARCH_7EM__ 1,__ARM_PCS_VFP 1,__ARM_FP 14,__ARM_FEATURE_FMA 1,__BYTE_ORDER__ __ORDER_LITTLE_ENDIAN__,__SIZEOF_POINTER__ 4"
  "powerpc-linux-gnu-gcc|Linux|powerpc-unknown-linux-gnu||_ARCH_PPC 1,__BIG_ENDIAN__ 1,__BYTE_ORDER__ __ORDER_BIG_ENDIAN__,__SIZEOF_POINTER__ 4,__linux__ 1"
  "powerpc-linux-gnu-gcc -msoft-float|Linux|||_ARCH_PPC 1,_SOFT_FLOAT 1,__NO_FPRS__ 1,__BIG_ENDIAN__ 1,__BYTE_ORDER__ __ORDER_BIG_ENDIAN__,__SIZEOF_POINTER__ 4,__linux__ 1"
  "powerpc-linux-gnu-gcc|Generic|||_ARCH_PPC 1,__BIG_ENDIAN__ 1,__BYTE_ORDER__ __ORDER_BIG_ENDIAN__,__SIZEOF_POINTER__ 4"
  "riscv64-linux-gnu-gcc|Linux|riscv64gc-unknown-linux-gnu||__riscv 1,__riscv_xlen 64,__riscv_flen 64,__riscv_float_abi_double 1,__riscv_mul 1,__riscv_atomic 1,__riscv_compressed 1,__BYTE_ORDER__ __ORDER_LITTLE_ENDIAN__,__SIZEOF_POINTER__ 8"
  "riscv64-linux-gnu-gcc -march=rv64imac -mabi=lp64|Generic|riscv64imac-unknown-none-elf||__riscv 1,__riscv_xlen 64,__riscv_float_abi_soft 1,__riscv_mul 1,__riscv_atomic 1,__riscv_compressed 1,__BYTE_ORDER__ __ORDER_LITTLE_ENDIAN__,__SIZEOF_POINTER__ 8"
  "sparc64-linux-gnu-gcc -m32 -mcpu=leon3|Generic|sparc-unknown-none-elf|-C,target-cpu=leon3|__sparc__ 1,__sparc_v8__ 1,__leon__ 1,__BYTE_ORDER__ __ORDER_BIG_ENDIAN__,__SIZEOF_POINTER__ 4"
  "sparc64-linux-gnu-gcc -m32 -mcpu=v8|Generic|sparc-unknown-none-elf|-C,target-cpu=v8|__sparc__ 1,__sparc_v8__ 1,__BYTE_ORDER__ __ORDER_BIG_ENDIAN__,__SIZEOF_POINTER__ 4"
  "x86_64-w64-mingw32-gcc|Windows|x86_64-pc-windows-gnu||__x86_64__ 1,_WIN32 1,__MINGW64__ 1,__BYTE_ORDER__ __ORDER_LITTLE_ENDIAN__,__SIZEOF_POINTER__ 8")

set(MINGW 1) # the MinGW case: CMake sets it for a GCC targeting Windows
foreach(case IN LISTS cases)
  # compiler|CMAKE_SYSTEM_NAME|triple|flags, comma-separated|macros, comma-separated
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 compiler)
  list(GET fields 1 system)
  list(GET fields 2 want_triple)
  list(GET fields 3 want_flags)
  list(GET fields 4 macros)
  string(REPLACE "," ";" want_flags "${want_flags}")
  string(REPLACE "," "\n#define " macros "#define ${macros}")
  sunsafepoint_c_abi(c "${macros}\n")
  sunsafepoint_rust_triple(triple "${c_ARCH}" "${c_FLOAT}" "${system}")
  set(flags "")
  if(triple)
    set(flags "${c_RUSTFLAGS}")
  endif()
  if(triple STREQUAL want_triple AND flags STREQUAL want_flags)
    message(STATUS "ok   ${compiler} (${system}): '${triple}' '${flags}'")
  else()
    message(SEND_ERROR "${compiler} (${system}): got '${triple}' '${flags}', want '${want_triple}' '${want_flags}' (${c_WHY})")
  endif()
endforeach()
