#!/usr/bin/env bash
# Builds the bare-metal example, a 10 Hz guidance loop for a Cortex-M4F (main.c, startup.c,
# link.ld), into target/bare-metal/guidance_loop.elf, and prints the QEMU command that runs
# it. The library comes from SUNSAFEPOINT_LIB if set (tests/cross/run.sh passes the one it
# built), else from rustup's thumbv7em-none-eabihf target if installed
# (`rustup target add thumbv7em-none-eabihf`), else from Debian's Rust toolchain
# (rustc-web, cargo-web, rust-web-src) with -Zbuild-std=core. Needs gcc-arm-none-eabi.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=target/bare-metal
lib=${SUNSAFEPOINT_LIB:-}
if [ -z "$lib" ]; then
    if rustup target list --installed 2> /dev/null | grep -qx thumbv7em-none-eabihf; then
        cargo build --release --locked -p sunsafepoint-capi --target thumbv7em-none-eabihf
        lib=target/thumbv7em-none-eabihf/release/libsunsafepoint.a
    else
        env -u RUSTFLAGS -u CARGO_TARGET_THUMBV7EM_NONE_EABIHF_RUSTFLAGS PATH="/usr/bin:$PATH" RUSTC=/usr/bin/rustc \
            RUSTC_BOOTSTRAP=1 /usr/bin/cargo build --release --locked -p sunsafepoint-capi \
            --target thumbv7em-none-eabihf -Zbuild-std=core --target-dir target/cross
        lib=target/cross/thumbv7em-none-eabihf/release/libsunsafepoint.a
    fi
fi
mkdir -p "$out"
arm-none-eabi-gcc -std=c99 -O2 -Wall -Wextra -Werror -ffp-contract=off -mcpu=cortex-m4 -mthumb -mfloat-abi=hard \
    -mfpu=fpv4-sp-d16 -ffreestanding -nostdlib -ffunction-sections -fdata-sections -Wl,--gc-sections \
    -Wl,--no-warn-execstack -T examples/bare-metal/link.ld -Iinclude examples/bare-metal/startup.c \
    examples/bare-metal/main.c "$lib" -o "$out/guidance_loop.elf"
echo "built $out/guidance_loop.elf; run it with"
echo "  qemu-system-arm -M mps2-an386 -nographic -monitor none -serial null -icount shift=4,sleep=off \\"
echo "      -semihosting-config enable=on,target=native -kernel $out/guidance_loop.elf"
