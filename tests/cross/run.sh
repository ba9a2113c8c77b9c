#!/usr/bin/env bash
# The C library on five other processors under QEMU, built as an integrator builds it: per
# processor, CMake with the project's toolchain file (cmake/toolchains/, compiler and flags
# only: the Rust target is derived from the C compiler) and, on bare metal, a test board
# (c_tests/boards/), then the build and CTest on the target:
#   m4f      cortex-m4f.cmake         SUNSAFEPOINT_TEST_BOARD=mps2-an386   Cortex-M4F (doubles in software)
#   m7       cortex-m7.cmake          SUNSAFEPOINT_TEST_BOARD=mps2-an500   Cortex-M7 (double-precision FPU)
#   ppc      powerpc-linux-gnu.cmake  (qemu-ppc, the toolchain's emulator) 32-bit big-endian PowerPC
#   leon3    leon3.cmake              SUNSAFEPOINT_TEST_BOARD=leon3        SPARC V8 LEON3 (big-endian)
#   riscv64  riscv64-linux-gnu.cmake  (qemu-riscv64)                       RISC-V RV64GC
# CTest runs there the memo and policy checks (memo.*, policy.*, both wirings) and
# cross.bit_identity: c_tests/cross/check.c (the memo checks 1-7 and 50,000 hashed cases)
# compared line for line with the same program built for x86-64 (every case's status, output
# message and config bit-identical; expected values are never stored). A link that fails
# with an undefined reference to `sunsafepoint_panic_is_reachable` means a panic path is
# reachable from an exported function (capi/runtime). Then, per processor, the derived Rust
# target, that the update uses the processor's square root and fused multiply-add where
# build.rs is to find them, and the library's share of the image; and the bare-metal example
# (a 10 Hz guidance loop, examples/bare-metal) on the Cortex-M4F, and the integrator's
# example (examples/integrator) on the PowerPC and the Cortex-M4F. One result line per
# processor (and one per example); the exit status is non-zero if any fails. Installs
# missing Debian packages (apt-get, --no-install-recommends). Needs cmake on PATH.
set -euo pipefail
cd "$(dirname "$0")/../.."
start=$SECONDS
out=target/cross
builds=build/cross
lock_before=$(git hash-object Cargo.lock 2> /dev/null || true)
status_before=$(git status --porcelain 2> /dev/null || true)

source tests/cross/debian_rust.sh
install_missing "${CROSS_PACKAGES[@]}"
mkdir -p "$out"

names=(m4f m7 ppc leon3 riscv64) # CROSS_PROCESSORS of debian_rust.sh

# ---- The reference: the cross check built for the host ------------------------------------
cmake -S . -B "$builds/host" -DCMAKE_BUILD_TYPE=Release -DSUNSAFEPOINT_CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$PWD/target}" \
    > "$out/host-configure.log" 2>&1 || { cat "$out/host-configure.log"; echo "FAIL: the host build does not configure"; exit 1; }

# ---- Configure every processor, then build in two lanes (one per cargo target directory) ----
failed=0
for name in "${names[@]}"; do
    configure_cross "$name" "$builds/$name" "$out/$name-configure.log" -DSUNSAFEPOINT_CROSS_REFERENCE="$PWD/$out/host.txt"
done
echo "building the host reference and the five processors' libraries and tests ($(/usr/bin/rustc --version))"
# lane NAME...: builds each, in turn, into $out/NAME-build.log; fails at the first that fails.
lane() {
    local name
    for name in "$@"; do
        if ! cmake --build "$builds/$name" -j2 ${targets:+--target $targets} > "$out/$name-build.log" 2>&1; then
            echo "FAIL $name: the build failed ($out/$name-build.log):"
            grep -E "undefined reference|error" "$out/$name-build.log" | head -5 | sed 's/^/    /'
            if grep -q sunsafepoint_panic_is_reachable "$out/$name-build.log"; then
                echo "    a panic is reachable from an exported function (undefined sunsafepoint_panic_is_reachable)"
            fi
            return 1
        fi
    done
}
(targets=cross_check lane host && lane m4f ppc) &
lane_a=$!
lane m7 leon3 riscv64 || failed=1
wait "$lane_a" || failed=1
build_done=$SECONDS
[ "$failed" -eq 0 ] || exit 1
"$builds/host/c_tests/cross/cross_check" > "$out/host.txt"

# ---- CTest on each target, and what the images use ----------------------------------------
for name in "${names[@]}"; do
    cross_processor "$name"
    t=$SECONDS
    derived=$(sed -n 's/^-- sunsafepoint: Rust target \([^,]*\),.*/\1/p' "$out/$name-configure.log")
    flags=$(sed -n 's/^-- sunsafepoint: Rust flags \(.*\)/\1/p' "$out/$name-configure.log")
    if ctest --test-dir "$builds/$name" --output-on-failure --timeout 300 -j2 > "$out/$name-ctest.log" 2>&1; then
        result=PASS
    else
        result=FAIL
        failed=1
    fi
    if [ "$derived" != "$triple" ]; then
        result=FAIL
        failed=1
    fi
    setup="cmake/toolchains/$toolchain.cmake"
    [ "$board" = - ] || setup+=", SUNSAFEPOINT_TEST_BOARD=$board"
    printf '%s %-8s %s: %s [%d s]\n' "$result" "$name" "$setup" \
        "$(grep -E '^[0-9]+% tests passed' "$out/$name-ctest.log" || echo "ctest did not finish")" $((SECONDS - t))
    echo "    Rust target $derived (expected $triple), flags $flags"
    echo "    cross.bit_identity: $(grep -h -m1 -E 'cases bit-identical|differs from the host' \
        "$builds/$name/Testing/Temporary/LastTest.log" || echo "no result")"
    if [ "$result" = FAIL ]; then
        grep -E "^FAIL|Failed|\*\*\*" "$out/$name-ctest.log" | head -8 | sed 's/^/    /' || true
        # The first case that differs, as the host computes it (inputs, expected outputs).
        line=$(sed -n "s/.*differs from the host's at line \([0-9][0-9]*\).*/\1/p" "$out/$name-ctest.log" | head -n 1)
        index=$([ -z "$line" ] || sed -n "${line}p" "$out/host.txt" | sed -n 's/^\([0-9][0-9]*\) .*/\1/p')
        if [ -n "$index" ]; then
            echo "    case $index on the host (inputs, expected outputs):"
            "$builds/host/c_tests/cross/cross_check" "$index" | sed -n "/^case $index /,/^$index /p" | sed 's/^/    /' || true
        fi
    fi
    image="$builds/$name/c_tests/cross/cross_check"
    objdump="$(sed -n 's/^CMAKE_OBJDUMP:FILEPATH=//p' "$builds/$name/CMakeCache.txt")"
    for check in "square root:$sqrt_pattern" "fused multiply-add:$fma_pattern"; do
        pattern=${check#*:}
        [ "$pattern" != - ] || continue
        if [ "$("$objdump" -d --disassemble=SunSafePoint_updateNav "$image" | grep -cE "$pattern")" -gt 0 ]; then
            echo "    the update uses the processor's ${check%%:*}"
        else
            failed=1
            echo "FAIL $name: the update does not use the processor's ${check%%:*} ($pattern)"
        fi
    done
    echo "    $(python3 tests/cross/library_text.py "$image.map" "$(cross_library "$name")" 2>&1)"
done

# ---- The bare-metal example (examples/bare-metal): a 10 Hz guidance loop on the M4F ----------
t=$SECONDS
example=target/bare-metal/guidance_loop.elf
if SUNSAFEPOINT_LIB="$(cross_library m4f)" bash examples/bare-metal/build.sh \
    > "$out/example-build.txt" 2>&1 &&
    timeout 120 qemu-system-arm -M mps2-an386 -nographic -monitor none -serial null -icount shift=4,sleep=off \
        -semihosting-config enable=on,target=native -kernel "$example" > "$out/example.txt" 2>&1 &&
    grep -q "^sun acquired" "$out/example.txt"; then
    printf 'PASS %-8s examples/bare-metal: %s [%d s]\n' m4f "$(tail -n 1 "$out/example.txt")" $((SECONDS - t))
else
    failed=1
    printf 'FAIL %-8s examples/bare-metal [%d s]\n' m4f $((SECONDS - t))
    tail -n 5 "$out/example-build.txt" "$out/example.txt" 2> /dev/null | sed 's/^/    /'
fi

# ---- The integrator's example (examples/integrator) on one Linux and one bare-metal processor --
# A mission's two apps under the processor's toolchain file, taking the library by
# add_subdirectory and by find_package of a cross install, bit for bit as on the host; the
# install refused under another processor's toolchain file. The cargo builds are the ones above.
# integrator NAME OTHER_TOOLCHAIN RUNNER...
integrator() {
    local name=$1 other=$2
    shift 2
    cross_processor "$name"
    t=$SECONDS
    if SUNSAFEPOINT_CARGO=/usr/bin/cargo SUNSAFEPOINT_CARGO_TARGET_DIR="$PWD/target/$cargo_dir" \
        bash examples/integrator/run.sh "$name" "cmake/toolchains/$toolchain.cmake" "cmake/toolchains/$other.cmake" \
        "$@" > "$out/integrator-$name.txt" 2>&1; then
        printf 'PASS %-8s examples/integrator: add_subdirectory and find_package bit-identical to the host, %s refused [%d s]\n' \
            "$name" "$other" $((SECONDS - t))
    else
        failed=1
        printf 'FAIL %-8s examples/integrator [%d s]\n' "$name" $((SECONDS - t))
        grep -E "^FAIL" "$out/integrator-$name.txt" | head -5 | sed 's/^/    /' || tail -n 5 "$out/integrator-$name.txt" | sed 's/^/    /'
    fi
}
integrator ppc cortex-m4f qemu-ppc -L /usr/powerpc-linux-gnu
integrator m4f cortex-m7 qemu-system-arm -M mps2-an386 -nographic -monitor none -serial null \
    -semihosting-config enable=on,target=native -kernel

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
