#!/usr/bin/env bash
# Builds the bare-metal example, a 10 Hz guidance loop for a Cortex-M4F (main.c, startup.c,
# link.ld), into target/bare-metal/guidance_loop.elf, and prints the QEMU command that runs
# it. The library comes from SUNSAFEPOINT_LIB if set (tests/cross/run.sh passes the one it
# built), else from the project's CMake build under its Cortex-M4F toolchain file
# (cmake/toolchains/cortex-m4f.cmake, into build/bare-metal), which derives the Rust target
# and takes `core` from rustup's thumbv7em-none-eabihf target if installed
# (`rustup target add thumbv7em-none-eabihf`), else builds it from the standard library's
# source (Debian's rustc-web, cargo-web, rust-web-src: SUNSAFEPOINT_CARGO=/usr/bin/cargo in
# the environment). Needs gcc-arm-none-eabi.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=target/bare-metal
lib=${SUNSAFEPOINT_LIB:-}
if [ -z "$lib" ]; then
    cmake -S . -B build/bare-metal -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/cortex-m4f.cmake -DCMAKE_BUILD_TYPE=Release \
        -DBUILD_TESTING=OFF > /dev/null
    cmake --build build/bare-metal --target sunsafepoint_cargo_build
    lib=build/bare-metal/cargo/thumbv7em-none-eabihf/release/libsunsafepoint.a
fi
mkdir -p "$out"
arm-none-eabi-gcc -std=c99 -O2 -Wall -Wextra -Werror -ffp-contract=off -mcpu=cortex-m4 -mthumb -mfloat-abi=hard \
    -mfpu=fpv4-sp-d16 -ffreestanding -nostdlib -ffunction-sections -fdata-sections -Wl,--gc-sections \
    -Wl,--no-warn-execstack -T examples/bare-metal/link.ld -Iinclude examples/bare-metal/startup.c \
    examples/bare-metal/main.c "$lib" -o "$out/guidance_loop.elf"
echo "built $out/guidance_loop.elf; run it with"
echo "  qemu-system-arm -M mps2-an386 -nographic -monitor none -serial null -icount shift=4,sleep=off \\"
echo "      -semihosting-config enable=on,target=native -kernel $out/guidance_loop.elf"
