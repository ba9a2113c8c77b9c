#!/usr/bin/env bash
# The C library on five other processors, under QEMU, checked against the x86-64 host.
#
# Builds libsunsafepoint.a with Debian's Rust toolchain (rustc-web, with the standard
# library's source for -Zbuild-std=core) for
#   thumbv7em-none-eabihf                 Cortex-M4F (doubles in software)   qemu-system-arm -M mps2-an386
#   thumbv7em-none-eabihf, cortex-m7+fp64 Cortex-M7 (double-precision FPU)   qemu-system-arm -M mps2-an500
#   powerpc-unknown-linux-gnu             32-bit big-endian PowerPC          qemu-ppc (static program)
#   sparc-unknown-none-elf, leon3         SPARC V8 LEON3 (big-endian)        qemu-system-sparc -M leon3_generic
#   riscv64gc-unknown-linux-gnu           RISC-V RV64GC                      qemu-riscv64 (static program)
# links c_tests/cross/check.c (the memo checks 1-7 and 50,000 hashed cases) for each with
# -Wl,--gc-sections, runs it, and compares its output line for line with the same program
# built for x86-64 against the host's `cargo build --release` library: every case's
# status, output message and config must be bit-identical. Expected values are never
# stored: they come from the host run. A link that fails with an undefined reference to
# `sunsafepoint_panic_is_reachable` means a panic path is reachable from an exported
# function (capi/runtime). Then it builds and runs the bare-metal example (a 10 Hz guidance
# loop, examples/bare-metal) on the Cortex-M4F. One result line per target (and one for the
# example); the exit status is non-zero if any fails. Installs missing Debian packages
# (apt-get, --no-install-recommends).
set -euo pipefail
cd "$(dirname "$0")/../.."
start=$SECONDS
out=target/cross/test
lock_before=$(git hash-object Cargo.lock 2> /dev/null || true)
status_before=$(git status --porcelain 2> /dev/null || true)

# ---- Packages and libraries ---------------------------------------------------------------
# The bare-metal programs need no newlib, and qemu-user runs the RISC-V program, so neither
# libnewlib-arm-none-eabi nor qemu-system-misc is installed.
source tests/cross/debian_rust.sh
install_missing "${CROSS_PACKAGES[@]}"
build_cross_libraries "$out"
# The host library (for the expected values) builds alongside the Cortex-M7 build, which is
# mostly one compiler process at a time (core), so the two share the two cores well.
echo "building the host library (cargo build --release -p sunsafepoint-capi) and the Cortex-M7 library"
cargo build --release --locked --quiet -p sunsafepoint-capi > "$out/cargo-host.log" 2>&1 &
host_build=$!
if ! build_m7_library "$out"; then
    wait "$host_build" || true
    exit 1
fi
if ! wait "$host_build"; then
    cat "$out/cargo-host.log"
    echo "FAIL: the host build failed"
    exit 1
fi
build_done=$SECONDS

# ---- Programs -----------------------------------------------------------------------------
cflags=(-std=c99 -O2 -Wall -Wextra -Werror -ffp-contract=off -Iinclude -ffunction-sections -fdata-sections)
bare=(-ffreestanding -nostdlib -fno-unwind-tables -fno-asynchronous-unwind-tables -Wl,--gc-sections
    -Wl,--no-warn-execstack -Wl,--build-id=none)
src=(c_tests/cross/check.c)

mkdir -p "$out/host"
rm -f "$out/host/cross_check" "$out/host/out.txt"
host_cases=0
failed=0
if ! gcc "${cflags[@]}" "${src[@]}" c_tests/cross/hosted.c target/release/libsunsafepoint.a -o "$out/host/cross_check" \
    > "$out/host/link.txt" 2>&1; then
    failed=1
    echo "FAIL x86_64-unknown-linux-gnu (the host): the test program does not link"
    if grep -q sunsafepoint_panic_is_reachable "$out/host/link.txt"; then
        echo "    a panic is reachable from an exported function (undefined sunsafepoint_panic_is_reachable):"
    fi
    grep -E "undefined reference|error" "$out/host/link.txt" | head -5 | sed 's/^/    /'
elif ! "$out/host/cross_check" > "$out/host/out.txt"; then
    failed=1
    echo "FAIL x86_64-unknown-linux-gnu (the host): the test program failed"
    grep -E '^(FAIL|memo check .*FAILED)' "$out/host/out.txt" | head -5 | sed 's/^/    /'
else
    host_cases=$(grep -c '^[0-9]' "$out/host/out.txt")
fi

# link NAME COMPILER FLAGS... : links $out/NAME/cross_check.elf with its map; 1 if it fails.
link() {
    local name=$1 compiler=$2
    shift 2
    "$compiler" "${cflags[@]}" "$@" "-Wl,-Map=$out/$name/cross_check.map" -o "$out/$name/cross_check.elf" \
        "$out/$name/libsunsafepoint.a" > "$out/$name/link.txt" 2>&1
}

# ---- Runs ---------------------------------------------------------------------------------

# first_difference TARGET HOST: the number of the first line that differs (or is missing).
first_difference() {
    awk 'NR == FNR { t[FNR] = $0; n = FNR; next }
         !found && (FNR > n || t[FNR] != $0) { print FNR; found = 1; exit }
         END { if (!found && n > FNR) print FNR + 1 }' "$1" "$2"
}

# check NAME TRIPLE PROCESSOR EMULATOR STARTED COMMAND... : runs COMMAND (the target's
# output goes to its standard output, or for semihosting to out.txt), compares, reports.
check() {
    local name=$1 triple=$2 processor=$3 emulator=$4 started=$5
    shift 5
    local output="$out/$name/out.txt" memo line index
    rm -f "$output"
    if [ "$name" = m4f ] || [ "$name" = m7 ]; then
        timeout 180 "$@" > "$out/$name/run.txt" 2>&1 || true
        touch "$output"
    else
        timeout 180 "$@" > "$output" 2> "$out/$name/run.txt" || true
    fi
    memo=$(grep -c '^memo check .*: PASSED$' "$output" || true)
    if [ "$host_cases" -eq 0 ]; then
        failed=1
        printf 'FAIL %-27s %-15s %-35s memo checks %s/14 passed; no host output to compare with [%d s]\n' \
            "$triple" "$processor" "$emulator" "$memo" $((SECONDS - started))
    elif cmp -s "$output" "$out/host/out.txt"; then
        printf 'PASS %-27s %-15s %-35s memo checks %s/14 passed, %s cases bit-identical to x86-64 [%d s]\n' \
            "$triple" "$processor" "$emulator" "$memo" "$host_cases" $((SECONDS - started))
    else
        failed=1
        printf 'FAIL %-27s %-15s %-35s memo checks %s/14 passed, output differs from x86-64 [%d s]\n' \
            "$triple" "$processor" "$emulator" "$memo" $((SECONDS - started))
        grep -E '^(FAIL|FAULT|memo check .*FAILED)' "$output" | head -5 | sed 's/^/    /' || true
        line=$(first_difference "$output" "$out/host/out.txt")
        echo "    first difference, line $line: target \"$(sed -n "${line}p" "$output")\", host \"$(sed -n "${line}p" "$out/host/out.txt")\""
        index=$(sed -n "${line}p" "$out/host/out.txt" | sed -n 's/^\([0-9][0-9]*\) .*/\1/p')
        if [ -n "$index" ]; then
            echo "    case $index on the host (inputs, expected outputs):"
            "$out/host/cross_check" "$index" | sed -n "/^case $index /,/^$index /p" | sed 's/^/    /' || true
        fi
        tail -n 3 "$out/$name/run.txt" | sed 's/^/    emulator: /'
    fi
    echo "    $(python3 tests/cross/library_text.py "$out/$name/cross_check.map" "$out/$name/libsunsafepoint.a" 2>&1)"
}

# uses NAME OBJDUMP PATTERN WHAT: the linked update uses the processor's square root and
# fused multiply-add where build.rs is to find them (PATTERN, an extended regex of mnemonics);
# a build that no longer finds them fails here, as its bits would not show it.
uses() {
    if [ "$("$2" -d --disassemble=SunSafePoint_updateNav "$out/$1/cross_check.elf" | grep -cE "$3")" -gt 0 ]; then
        echo "    the update uses the processor's $4"
    else
        failed=1
        echo "FAIL $1: the update does not use the processor's $4 ($3)"
    fi
}

# link_failed NAME TRIPLE PROCESSOR EMULATOR: the result line of a target whose link failed.
link_failed() {
    failed=1
    printf 'FAIL %-27s %-15s %-35s the test program does not link\n' "$2" "$3" "$4"
    if grep -q sunsafepoint_panic_is_reachable "$out/$1/link.txt"; then
        echo "    a panic is reachable from an exported function (undefined sunsafepoint_panic_is_reachable):"
    fi
    grep -E "undefined reference|error" "$out/$1/link.txt" | head -5 | sed 's/^/    /'
}

# The Cortex-M start code and memory map are the bare-metal example's.
cortex_m=(-mthumb -mfloat-abi=hard c_tests/cross/cortex_m.c examples/bare-metal/startup.c -T examples/bare-metal/link.ld)
semihosting=(-nographic -monitor none -serial null -semihosting-config enable=on,target=native,chardev=console)

t=$SECONDS
if link m4f arm-none-eabi-gcc -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 "${cortex_m[@]}" "${bare[@]}" "${src[@]}"; then
    check m4f thumbv7em-none-eabihf Cortex-M4F "qemu-system-arm -M mps2-an386" "$t" \
        qemu-system-arm -M mps2-an386 "${semihosting[@]}" -chardev "file,id=console,path=$out/m4f/out.txt" \
        -kernel "$out/m4f/cross_check.elf"
else link_failed m4f thumbv7em-none-eabihf Cortex-M4F "qemu-system-arm -M mps2-an386"; fi

t=$SECONDS
if link m7 arm-none-eabi-gcc -mcpu=cortex-m7 -mfpu=fpv5-d16 "${cortex_m[@]}" "${bare[@]}" "${src[@]}"; then
    check m7 "thumbv7em-none-eabihf+fp64" Cortex-M7 "qemu-system-arm -M mps2-an500" "$t" \
        qemu-system-arm -M mps2-an500 "${semihosting[@]}" -chardev "file,id=console,path=$out/m7/out.txt" \
        -kernel "$out/m7/cross_check.elf"
    uses m7 arm-none-eabi-objdump 'vsqrt\.f64' 'square root' && uses m7 arm-none-eabi-objdump 'vfn?m[as]\.f64' 'fused multiply-add'
else link_failed m7 "thumbv7em-none-eabihf+fp64" Cortex-M7 "qemu-system-arm -M mps2-an500"; fi

t=$SECONDS
if link ppc powerpc-linux-gnu-gcc -static -Wl,--gc-sections "${src[@]}" c_tests/cross/hosted.c; then
    check ppc powerpc-unknown-linux-gnu "PowerPC 32 BE" "qemu-ppc" "$t" qemu-ppc "$out/ppc/cross_check.elf"
    uses ppc powerpc-linux-gnu-objdump '\bfn?m(add|sub)\b' 'fused multiply-add'
else link_failed ppc powerpc-unknown-linux-gnu "PowerPC 32 BE" "qemu-ppc"; fi

t=$SECONDS
# The LEON3 program shuts QEMU down itself (ta 0 with traps disabled).
if link leon3 sparc64-linux-gnu-gcc -m32 -mcpu=leon3 -fno-pie -no-pie -static -T c_tests/cross/leon3.ld "${bare[@]}" \
    "${src[@]}" c_tests/cross/leon3.c; then
    check leon3 sparc-unknown-none-elf "SPARC V8 LEON3" "qemu-system-sparc -M leon3_generic" "$t" \
        qemu-system-sparc -M leon3_generic -nographic -monitor none -kernel "$out/leon3/cross_check.elf"
    uses leon3 sparc64-linux-gnu-objdump '\bfsqrtd\b' 'square root'
else link_failed leon3 sparc-unknown-none-elf "SPARC V8 LEON3" "qemu-system-sparc -M leon3_generic"; fi

t=$SECONDS
if link riscv64 riscv64-linux-gnu-gcc -static -Wl,--gc-sections "${src[@]}" c_tests/cross/hosted.c; then
    check riscv64 riscv64gc-unknown-linux-gnu "RISC-V RV64GC" "qemu-riscv64" "$t" qemu-riscv64 "$out/riscv64/cross_check.elf"
    uses riscv64 riscv64-linux-gnu-objdump 'fsqrt\.d' 'square root' && uses riscv64 riscv64-linux-gnu-objdump 'fn?m(add|sub)\.d' 'fused multiply-add'
else link_failed riscv64 riscv64gc-unknown-linux-gnu "RISC-V RV64GC" "qemu-riscv64"; fi

# ---- The bare-metal example (examples/bare-metal): a 10 Hz guidance loop on the M4F ----------
t=$SECONDS
example=target/bare-metal/guidance_loop.elf
if SUNSAFEPOINT_LIB="$out/m4f/libsunsafepoint.a" bash examples/bare-metal/build.sh > "$out/example-build.txt" 2>&1 &&
    timeout 120 qemu-system-arm -M mps2-an386 -nographic -monitor none -serial null -icount shift=4,sleep=off \
        -semihosting-config enable=on,target=native -kernel "$example" > "$out/example.txt" 2>&1 &&
    grep -q "^sun acquired" "$out/example.txt"; then
    printf 'PASS %-27s %-15s %-35s examples/bare-metal: %s [%d s]\n' thumbv7em-none-eabihf Cortex-M4F \
        "qemu-system-arm -M mps2-an386" "$(tail -n 1 "$out/example.txt")" $((SECONDS - t))
else
    failed=1
    printf 'FAIL %-27s %-15s %-35s examples/bare-metal [%d s]\n' thumbv7em-none-eabihf Cortex-M4F \
        "qemu-system-arm -M mps2-an386" $((SECONDS - t))
    tail -n 5 "$out/example-build.txt" "$out/example.txt" 2> /dev/null | sed 's/^/    /'
fi

# ---- The tree -----------------------------------------------------------------------------
if [ -n "$lock_before" ] && [ "$(git hash-object Cargo.lock)" != "$lock_before" ]; then
    echo "FAIL: the builds changed Cargo.lock"
    failed=1
fi
if [ "$(git status --porcelain 2> /dev/null || true)" != "$status_before" ]; then
    echo "FAIL: the builds changed the source tree (git status)"
    failed=1
fi
echo "cross test: builds $((build_done - start)) s, total $((SECONDS - start)) s"
exit $failed
