#!/usr/bin/env bash
# The Rust target and flags a cross build takes from the C compiler, checked with the Debian
# cross compilers themselves: each case writes a toolchain file as a flight team would
# (CMAKE_SYSTEM_NAME, the compiler, its flags; nothing about Rust), configures the project
# with it and Debian's cargo, and compares what configure derived (its "Rust target" and
# "Rust flags" lines) or refused (the message) with the Rust project's target for that
# processor and ABI. A given target (SUNSAFEPOINT_RUST_TARGET) is checked against the
# compiler's processor family, float ABI and instruction set. Configure only: nothing is
# built. One PASS/FAIL line per case; the exit status is non-zero if any fails or a compiler
# is missing. Needs cmake on PATH and the cross compilers (tests/cross/debian_rust.sh).
#
# Verifies: SSP-BLD-9
set -euo pipefail
cd "$(dirname "$0")/../.."
command -v cmake > /dev/null || { echo "tests/rust_target/run.sh needs cmake on PATH (pip install cmake)" >&2; exit 1; }
work=build/rust_target
rm -rf "$work"
mkdir -p "$work"

# system|compiler and flags|given target|given flags|what configure must say: the target and
# flags, or "refused: <extended regex of the message>"
cases=(
    # Arm M profile
    "Generic|arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard|||thumbv7em-none-eabihf"
    "Generic|arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb|||thumbv7em-none-eabi"
    "Generic|arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=softfp|||thumbv7em-none-eabi"
    "Generic|arm-none-eabi-gcc -mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard|||thumbv7em-none-eabihf -C target-cpu=cortex-m7 -C target-feature=+fp64"
    "Generic|arm-none-eabi-gcc -mcpu=cortex-m3 -mthumb|||thumbv7m-none-eabi"
    "Generic|arm-none-eabi-gcc -mcpu=cortex-m0plus -mthumb|||thumbv6m-none-eabi"
    "Generic|arm-none-eabi-gcc -mcpu=cortex-m33 -mthumb -mfpu=fpv5-sp-d16 -mfloat-abi=hard|||thumbv8m.main-none-eabihf"
    "Generic|arm-none-eabi-gcc -mcpu=cortex-m23 -mthumb|||thumbv8m.base-none-eabi"
    # Arm R profile: the real-time cores of spacecraft computers
    "Generic|arm-none-eabi-gcc -mcpu=cortex-r5 -mfpu=vfpv3-d16 -mfloat-abi=hard|||armv7r-none-eabihf"
    "Generic|arm-none-eabi-gcc -mcpu=cortex-r4f -mfpu=vfpv3-d16 -mfloat-abi=hard|||armv7r-none-eabihf"
    "Generic|arm-none-eabi-gcc -mcpu=cortex-r4|||armv7r-none-eabi"
    "Generic|arm-none-eabi-gcc -mcpu=cortex-r52 -mfloat-abi=hard|||armv8r-none-eabihf"
    "Linux|arm-linux-gnueabihf-gcc -mcpu=cortex-r5 -mfpu=vfpv3-d16 -mfloat-abi=hard|||armv7r-none-eabihf"
    # Arm A profile, 32-bit: Debian's armhf default is a VFPv3-D16 FPU, which the macros do
    # not tell from a D32 one; the object's Tag_FP_arch does
    "Linux|arm-linux-gnueabihf-gcc|||armv7-unknown-linux-gnueabihf -C target-feature=-d32"
    "Linux|arm-linux-gnueabihf-gcc -mfpu=neon-vfpv4|||armv7-unknown-linux-gnueabihf"
    "Linux|arm-linux-gnueabihf-gcc -mfloat-abi=softfp|||armv7-unknown-linux-gnueabi -C target-feature=-d32"
    "Generic|arm-none-eabi-gcc -mcpu=cortex-a9 -mfpu=vfpv3-d16 -mfloat-abi=hard|||armv7a-none-eabihf -C target-feature=-d32"
    # AArch64
    "Linux|aarch64-linux-gnu-gcc|||aarch64-unknown-linux-gnu"
    "Generic|aarch64-linux-gnu-gcc|||aarch64-unknown-none"
    "Generic|aarch64-linux-gnu-gcc -mgeneral-regs-only|||aarch64-unknown-none-softfloat"
    # PowerPC
    "Linux|powerpc-linux-gnu-gcc|||powerpc-unknown-linux-gnu"
    "Linux|powerpc64-linux-gnu-gcc|||powerpc64-unknown-linux-gnu"
    "Linux|powerpc-linux-gnu-gcc -msoft-float|||refused: _SOFT_FLOAT \\(no FPU\\).*no Rust target has PowerPC's soft-float ABI"
    "Generic|powerpc-linux-gnu-gcc|||refused: cannot tell the Rust target.*_ARCH_PPC"
    # RISC-V: the target with the fewest extensions the flags leave out, and flags that drop them
    "Linux|riscv64-linux-gnu-gcc|||riscv64gc-unknown-linux-gnu"
    "Generic|riscv64-unknown-elf-gcc -march=rv64gc -mabi=lp64d|||riscv64gc-unknown-none-elf"
    "Generic|riscv64-unknown-elf-gcc -march=rv64imac -mabi=lp64|||riscv64imac-unknown-none-elf"
    "Generic|riscv64-unknown-elf-gcc -march=rv64imafd -mabi=lp64d|||riscv64gc-unknown-none-elf -C target-feature=-c,-zca,-zcf,-zcd"
    "Generic|riscv64-unknown-elf-gcc -march=rv32imac -mabi=ilp32|||riscv32imac-unknown-none-elf"
    "Generic|riscv64-unknown-elf-gcc -march=rv32imafc -mabi=ilp32f|||riscv32imafc-unknown-none-elf"
    "Generic|riscv64-unknown-elf-gcc -march=rv32imaf -mabi=ilp32f|||riscv32imafc-unknown-none-elf -C target-feature=-c,-zca,-zcf,-zcd"
    "Generic|riscv64-unknown-elf-gcc -march=rv32imc -mabi=ilp32|||riscv32imc-unknown-none-elf"
    "Generic|riscv64-unknown-elf-gcc -march=rv32ima -mabi=ilp32|||riscv32ima-unknown-none-elf"
    "Generic|riscv64-unknown-elf-gcc -march=rv32i -mabi=ilp32|||riscv32i-unknown-none-elf"
    "Generic|riscv64-unknown-elf-gcc -march=rv32emc -mabi=ilp32e|||riscv32emc-unknown-none-elf"
    "Generic|riscv64-unknown-elf-gcc -march=rv32imafd -mabi=ilp32d|||refused: no Rust target for rv32imafd with this float ABI under Generic"
    # SPARC
    "Generic|sparc64-linux-gnu-gcc -m32 -mcpu=leon3|||sparc-unknown-none-elf -C target-cpu=leon3"
    "Generic|sparc64-linux-gnu-gcc -m32 -mcpu=v8|||sparc-unknown-none-elf -C target-cpu=v8"
    # x86: the i686 targets do their doubles in SSE2
    "Linux|i686-linux-gnu-gcc -msse2 -mfpmath=sse|||i686-unknown-linux-gnu"
    "Linux|gcc -m32 -msse2 -mfpmath=sse|||i686-unknown-linux-gnu"
    "Linux|i686-linux-gnu-gcc|||refused: __i386__, __i686__, no __SSE2__.*add -msse2 -mfpmath=sse"
    "Windows|x86_64-w64-mingw32-gcc|||x86_64-pc-windows-gnu"
    # MIPS and s390x Linux
    "Linux|mips-linux-gnu-gcc|||mips-unknown-linux-gnu"
    "Linux|mips64el-linux-gnuabi64-gcc|||mips64el-unknown-linux-gnuabi64"
    "Linux|mips-linux-gnu-gcc -msoft-float|||refused: no Rust target has MIPS's soft-float ABI"
    "Linux|mips-linux-gnu-gcc -march=mips1 -mfp32|||refused: the MIPS Rust targets need release 2"
    "Linux|s390x-linux-gnu-gcc|||s390x-unknown-linux-gnu"
    # Given targets, checked against the compiler
    "Generic|sparc64-linux-gnu-gcc -m32 -mcpu=leon3|sparc-unknown-none-elf||sparc-unknown-none-elf"
    "Linux|arm-linux-gnueabihf-gcc|armv7-unknown-linux-gnueabihf|-C target-feature=-d32|armv7-unknown-linux-gnueabihf -C target-feature=-d32"
    "Linux|arm-linux-gnueabihf-gcc|armv7-unknown-linux-gnueabihf||refused: the instruction set: armv7-unknown-linux-gnueabihf +uses registers or instructions the C compiler's FPU lacks.*-C target-feature=-d32 leaves them out"
    "Generic|riscv64-unknown-elf-gcc -march=rv32imaf -mabi=ilp32f|riscv32imafc-unknown-none-elf||refused: the instruction set: .*uses the extensions c, zca"
    "Generic|arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb|thumbv7em-none-eabihf||refused: the float ABI: thumbv7em-none-eabihf uses the hard-float ABI"
    "Linux|powerpc-linux-gnu-gcc -msoft-float|powerpc-unknown-linux-gnuspe||refused: the float ABI: powerpc-unknown-linux-gnuspe uses the SPE ABI.*the C compiler the soft-float ABI"
    "Linux|i686-linux-gnu-gcc -msse2|armv7-unknown-linux-gnueabihf||refused: the processor: armv7-unknown-linux-gnueabihf is arm, the C compiler's is x86"
    "Linux|i686-linux-gnu-gcc|i686-unknown-linux-gnu||refused: the instruction set: i686-unknown-linux-gnu +does its doubles in SSE2"
    # A compiler whose macros name no family this build knows: its object's ELF machine decides
    "Linux|i686-linux-gnu-gcc -msse2 -U__i386__|armv7-unknown-linux-gnueabihf||refused: the processor: armv7-unknown-linux-gnueabihf is arm \\(ELF machine ARM\\), the C compiler's objects are for Intel 80386"
)

passed=0
failed=0
missing=()
index=0
for entry in "${cases[@]}"; do
    IFS='|' read -r system compiler given given_flags want <<< "$entry"
    index=$((index + 1))
    read -r -a words <<< "$compiler"
    if ! command -v "${words[0]}" > /dev/null; then
        missing+=("${words[0]}")
        echo "FAIL $system $compiler: ${words[0]} is not installed"
        failed=$((failed + 1))
        continue
    fi
    dir="$work/$index"
    mkdir -p "$dir"
    cat > "$dir/toolchain.cmake" << EOF
set(CMAKE_SYSTEM_NAME $system)
set(CMAKE_C_COMPILER ${words[0]})
set(CMAKE_C_FLAGS_INIT "${words[*]:1}")
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
EOF
    args=(-DCMAKE_TOOLCHAIN_FILE="$PWD/$dir/toolchain.cmake" -DBUILD_TESTING=OFF -DSUNSAFEPOINT_CARGO=/usr/bin/cargo)
    [ -z "$given" ] || args+=(-DSUNSAFEPOINT_RUST_TARGET="$given")
    [ -z "$given_flags" ] || args+=(-DSUNSAFEPOINT_RUSTFLAGS="$given_flags")
    label="$system $compiler${given:+, SUNSAFEPOINT_RUST_TARGET=$given}${given_flags:+, SUNSAFEPOINT_RUSTFLAGS=$given_flags}"
    if cmake -S . -B "$dir/build" "${args[@]}" > "$dir/configure.log" 2>&1; then
        triple=$(sed -n 's/^-- sunsafepoint: Rust target \([^,]*\),.*/\1/p' "$dir/configure.log")
        flags=$(sed -n 's/^-- sunsafepoint: Rust flags \(.*\), \(derived\|given\|none given\).*/\1/p' "$dir/configure.log")
        [ "$flags" != "(none)" ] || flags=""
        got="$triple${flags:+ $flags}"
    else
        got="refused: $(tr -s ' \n' ' ' < "$dir/configure.log" | sed 's/.*CMake Error at [^:]*:[0-9]* ([a-z_]*): //')"
    fi
    if [[ "$want" == refused:* ]]; then
        ok=0
        [[ "$got" == refused:* ]] && grep -qE -- "${want#refused: }" <<< "$got" && ok=1
    else
        ok=0
        [ "$got" = "$want" ] && ok=1
    fi
    if [ "$ok" -eq 1 ]; then
        passed=$((passed + 1))
        echo "PASS $label: ${got:0:160}"
    else
        failed=$((failed + 1))
        echo "FAIL $label: want '$want', got '${got:0:600}' ($dir/configure.log)"
    fi
done
[ ${#missing[@]} -eq 0 ] || echo "missing compilers: ${missing[*]} (tests/cross/debian_rust.sh installs them)"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
