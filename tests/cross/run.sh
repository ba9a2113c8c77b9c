#!/usr/bin/env bash
# The C library on other processors under QEMU, built as an integrator builds it: per
# processor, CMake with a toolchain file (compiler and flags only: the Rust target is derived
# from the C compiler, and the library's objects are checked against the C compiler's after
# the build) and, on bare metal, a test board (c_tests/boards/), then the build and CTest on
# the target. The processors (CROSS_PROCESSORS in tests/cross/debian_rust.sh):
#   m4f      cortex-m4f.cmake, mps2-an386      Cortex-M4F (doubles in software)
#   m7       cortex-m7.cmake, mps2-an500       Cortex-M7 (double-precision FPU)
#   ppc      powerpc-linux-gnu.cmake           32-bit big-endian PowerPC (qemu-ppc)
#   leon3    leon3.cmake, leon3                SPARC V8 LEON3 (big-endian)
#   riscv64  riscv64-linux-gnu.cmake           RISC-V RV64GC (qemu-riscv64)
#   a64      aarch64-linux-gnu.cmake           AArch64 Linux (qemu-aarch64)
#   armv7    armv7-linux-gnueabihf.cmake       Armv7-A Linux, VFPv3-D16 (qemu-arm -cpu cortex-r5f)
#   r5f      cortex-r5f.cmake                  Cortex-R5F, newlib semihosting (qemu-arm -cpu cortex-r5f)
#   m33      cortex-m33.cmake, mps2-an505      Cortex-M33
#   i686     i686-linux-gnu.cmake              32-bit x86 Linux with SSE2 (qemu-i386)
#   rv32imaf rv32imaf.cmake                    RV32IMAF without compressed instructions: built
#                                              and linked only, its code checked for 16-bit ones
# and the Cortex-M4F's test board under toolchain files with link settings of their own
# (tests/cross/boards.sh).
# CTest runs there the memo and policy checks (memo.*, policy.*, both wirings) and
# cross.bit_identity: c_tests/cross/check.c (the policy checks and 50,000 hashed cases)
# compared line for line with the same program built for x86-64 (every case's status, output
# message and config bit-identical; expected values are never stored); on the five flight
# processors (m4f, m7, ppc, leon3, riscv64) also cross.object_coverage: the same program's
# run traced, every branch direction of the library's code taken both ways or justified in
# tests/cross/object_coverage_exceptions.txt (tests/cross/object_coverage.py). A link that fails
# with an undefined reference to `sunsafepoint_panic_is_reachable` means a panic path is
# reachable from an exported function (capi/runtime). Then, per processor, the derived Rust
# target, that the update uses the processor's square root and fused multiply-add where
# build.rs is to find them, the library's share of the image, and each export's worst-case
# stack bounded from the image's code (tests/cross/stack_bound.py), whose table
# docs/targets.md must show. Before the builds, the
# derivation test (tests/rust_target/run.sh) with the cross compilers; after them, the
# bare-metal example (a 10 Hz guidance loop, examples/bare-metal) on the Cortex-M4F, the
# integrator's example (examples/integrator) on the PowerPC and the Cortex-M4F, and one
# install prefix holding several processors' installs, each found under its own toolchain
# file. One result line per processor and check; the exit status is non-zero if any fails.
# Installs missing Debian packages (apt-get, --no-install-recommends). Needs cmake on PATH.
set -euo pipefail
cd "$(dirname "$0")/../.."
command -v cmake > /dev/null || { echo "tests/cross/run.sh needs cmake on PATH (pip install cmake)" >&2; exit 1; }
start=$SECONDS
out=target/cross
builds=build/cross
lock_before=$(git hash-object Cargo.lock 2> /dev/null || true)
status_before=$(git status --porcelain 2> /dev/null || true)

source tests/cross/debian_rust.sh
install_missing "${CROSS_PACKAGES[@]}"
mkdir -p "$out"

# The processors, and the two build lanes: one per cargo target directory.
names=()
lane_a=()
lane_b=()
for entry in "${CROSS_PROCESSORS[@]}"; do
    read -r name _ _ cargo_dir _ <<< "$entry"
    names+=("$name")
    if [ "$cargo_dir" = cross-a ]; then lane_a+=("$name"); else lane_b+=("$name"); fi
done

# ---- The reference: the cross check built for the host; the derivation test ---------------
cmake -S . -B "$builds/host" -DCMAKE_BUILD_TYPE=Release -DSUNSAFEPOINT_CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$PWD/target}" \
    > "$out/host-configure.log" 2>&1 || { cat "$out/host-configure.log"; echo "FAIL: the host build does not configure"; exit 1; }
failed=0
t=$SECONDS
if ctest --test-dir "$builds/host" -L cross_compilers -V > "$out/rust_target.log" 2>&1; then
    printf 'PASS tests/rust_target/run.sh: %s [%d s]\n' "$(grep -oE '[0-9]+ passed, [0-9]+ failed' "$out/rust_target.log")" $((SECONDS - t))
else
    failed=1
    printf 'FAIL tests/rust_target/run.sh [%d s]:\n' $((SECONDS - t))
    grep -E "FAIL|passed, " "$out/rust_target.log" | sed 's/^/    /'
fi

# ---- Configure every processor, then build in the two lanes --------------------------------
# The flight processors also run cross.object_coverage (tests/cross/object_coverage.py).
flight=" m4f m7 ppc leon3 riscv64 "
for name in "${names[@]}"; do
    coverage_arg=()
    [[ "$flight" != *" $name "* ]] || coverage_arg=(-DSUNSAFEPOINT_OBJECT_COVERAGE="$name")
    configure_cross "$name" "$builds/$name" "$out/$name-configure.log" -DSUNSAFEPOINT_CROSS_REFERENCE="$PWD/$out/host.txt" \
        "${coverage_arg[@]}"
done
# The libraries of the checks below the processors', built in the same lanes: x86-64 with
# the FMA extension, with core installed and built from source (one object whichever way
# core is obtained), and LEON3 with a given Rust target (one install prefix).
for core in auto source; do
    cmake -S . -B "$builds/core-$core" -DSUNSAFEPOINT_CARGO=/usr/bin/cargo -DBUILD_TESTING=OFF \
        -DSUNSAFEPOINT_RUST_TARGET=x86_64-unknown-linux-gnu -DSUNSAFEPOINT_RUSTFLAGS="-C target-feature=+fma" \
        -DSUNSAFEPOINT_CORE=$core -DSUNSAFEPOINT_CARGO_TARGET_DIR="$PWD/target/core-$core" > "$out/core-$core-configure.log" 2>&1 ||
        { cat "$out/core-$core-configure.log"; echo "FAIL x86-64 with SUNSAFEPOINT_CORE=$core does not configure"; exit 1; }
done
configure_cross leon3 "$builds/leon3-given" "$out/leon3-given-configure.log" -DBUILD_TESTING=OFF \
    -DSUNSAFEPOINT_RUST_TARGET=sparc-unknown-none-elf -DSUNSAFEPOINT_CARGO_TARGET_DIR="$PWD/target/cross-given"
echo "building the host reference, ${#names[@]} processors' libraries and tests, and 3 more libraries ($(/usr/bin/rustc --version))"
# lane BUILD[:TARGET]...: builds each (all its targets, or TARGET), in turn, into
# $out/BUILD-build.log; fails at the first that fails.
lane() {
    local entry name target
    for entry in "$@"; do
        name=${entry%%:*}
        target=${entry#"$name"}
        if ! cmake --build "$builds/$name" -j2 ${target:+--target ${target#:}} > "$out/$name-build.log" 2>&1; then
            echo "FAIL $name: the build failed ($out/$name-build.log):"
            grep -E "undefined reference|error|sunsafepoint: the library's objects|^  .*: Tag_|^  .*: e_flags" "$out/$name-build.log" | head -8 | sed 's/^/    /'
            if grep -q sunsafepoint_panic_is_reachable "$out/$name-build.log"; then
                echo "    a panic is reachable from an exported function (undefined sunsafepoint_panic_is_reachable)"
            fi
            return 1
        fi
    done
}
lane host:cross_check "${lane_a[@]}" core-auto:sunsafepoint_cargo_build core-source:sunsafepoint_cargo_build &
lane_a_pid=$!
built=1
lane "${lane_b[@]}" leon3-given || built=0
wait "$lane_a_pid" || built=0
build_done=$SECONDS
[ "$built" -eq 1 ] || exit 1
"$builds/host/c_tests/cross/cross_check" > "$out/host.txt"

# link_only NAME: a processor no emulator here fits: the library's exports linked into a
# freestanding image by the toolchain's compiler and flags, whose code must hold only
# instructions of the compiler's instruction set (no 16-bit ones where it has no C
# extension), beside the objects' check of the build.
link_only() {
    local name=$1 cc cflags library image exports sixteen thirty_two objdump
    cross_processor "$name"
    cc=$(sed -n 's/^set(CMAKE_C_COMPILER "\(.*\)")$/\1/p' "$builds/$name"/CMakeFiles/*/CMakeCCompiler.cmake)
    cflags=$(sed -n 's/^CMAKE_C_FLAGS:[A-Z]*=//p' "$builds/$name/CMakeCache.txt")
    library=$(cross_library "$name")
    image="$out/$name.elf"
    rm -f "$image"
    objdump="$(sed -n 's/^CMAKE_OBJDUMP:FILEPATH=//p' "$builds/$name/CMakeCache.txt")"
    mapfile -t exports < <(nm -g --defined-only "$library" 2> /dev/null | awk '$3 ~ /^SunSafePoint_/ { print "-Wl,-u," $3 }')
    # shellcheck disable=SC2086 # the toolchain's flags, word by word
    if [ ${#exports[@]} -gt 0 ] && [ -n "$objects" ] &&
        "$cc" $cflags -nostdlib -Wl,--gc-sections -Wl,-e,SunSafePoint_update "${exports[@]}" "$library" -o "$image" \
            > "$out/$name-link.log" 2>&1; then
        sixteen=$("$objdump" -d "$image" | grep -cE '^ +[0-9a-f]+:\s[0-9a-f]{4}\s' || true)
        thirty_two=$("$objdump" -d "$image" | grep -cE '^ +[0-9a-f]+:\s[0-9a-f]{8}\s' || true)
        if [ "$sixteen" -eq 0 ] && [ "$thirty_two" -gt 0 ] && ! readelf -h "$image" | grep -q RVC; then
            printf 'PASS %-8s %s: %d exports linked, %d instructions, none of 16 bits [%d s]\n' "$name" "$toolchain" \
                ${#exports[@]} "$thirty_two" $((SECONDS - t))
        else
            failed=1
            printf 'FAIL %-8s %s: %s 16-bit instructions, e_flags %s\n' "$name" "$toolchain" "$sixteen" \
                "$(readelf -h "$image" | sed -n 's/^ *Flags: *//p')"
        fi
    else
        failed=1
        printf 'FAIL %-8s %s: the library does not link (%s)\n' "$name" "$toolchain" "$out/$name-link.log"
    fi
    echo "    Rust target $derived (expected $triple), flags $flags"
    echo "    ${objects:-FAIL: the build did not check the library's objects against the C compiler's}"
    [ "$derived" = "$triple" ] || { failed=1; echo "FAIL $name: derived $derived, expected $triple"; }
    [ ! -e "$image" ] || stack_bound "$name" "$objdump" "$image"
}

# stack_bound NAME OBJDUMP IMAGE [CTEST_LOG]: the worst-case stack of each export, bounded
# from the code of IMAGE, linked with the processor's archive (tests/cross/stack_bound.py),
# a row of the table that docs/targets.md must show; and the stack the worst paths painted
# there (c_tests/cross/stack.c, in CTEST_LOG), which must be within it.
stack_rows=()
painted_rows=()
coverage_rows=()
stack_bound() {
    local name=$1 bounds export bound painted worst painted_cells=""
    if python3 tests/cross/stack_bound.py "$2" "$3" "$(cross_library "$name")" > "$out/$name-stack.txt" 2>&1; then
        bounds=$(sed -n 's/^SunSafePoint_\([A-Za-z]*\): \([0-9]*\) bytes.*/\1 \2/p' "$out/$name-stack.txt")
        echo "    worst-case stack (bytes): $(paste -sd, <<< "$bounds" | sed 's/,/, /g'), no recursion, no call through a register"
        stack_rows+=("| $name | $(awk '{ print $2 }' <<< "$bounds" | paste -sd'|' | sed 's/|/ | /g') |")
        [ -n "${4:-}" ] || return 0
        while read -r export bound; do
            painted="" worst=""
            read -r painted worst < <(sed -n "s/^stack SunSafePoint_$export \([0-9]*\) \(.*\)/\1 \2/p" "$4" | head -n 1) || true
            if [ -z "$painted" ] || [ "$painted" -gt "$bound" ]; then
                failed=1
                echo "FAIL $name: SunSafePoint_$export painted ${painted:-nothing} bytes on its worst paths, bound $bound"
            elif [ "$export" = update ] || [ "$export" = reset ]; then
                echo "    painted on the worst paths: $export $painted of $bound bytes (margin $((bound - painted)), $worst)"
            fi
            if [ "$export" = update ] || [ "$export" = reset ]; then
                painted_cells+=" ${painted:-nothing} of $bound ($worst) |"
            fi
        done <<< "$bounds"
        painted_rows+=("| $name |$painted_cells")
    else
        failed=1
        echo "FAIL $name: the worst-case stack is not bounded ($out/$name-stack.txt):"
        grep '^FAIL' "$out/$name-stack.txt" | head -5 | sed 's/^/    /'
    fi
}

# ---- CTest on each target, and what the images use ----------------------------------------
for name in "${names[@]}"; do
    cross_processor "$name"
    t=$SECONDS
    derived=$(sed -n 's/^-- sunsafepoint: Rust target \([^,]*\),.*/\1/p' "$out/$name-configure.log")
    flags=$(sed -n 's/^-- sunsafepoint: Rust flags \(.*\)/\1/p' "$out/$name-configure.log")
    objects=$(sed 's| of [^ ]*/| of |' "$builds/$name/sunsafepoint_objects_checked.txt" 2> /dev/null || true)
    if [ "$board" = link ]; then
        link_only "$name"
        continue
    fi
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
    setup="$toolchain"
    [ "$board" = - ] || setup+=", SUNSAFEPOINT_TEST_BOARD=$board"
    printf '%s %-8s %s: %s [%d s]\n' "$result" "$name" "$setup" \
        "$(grep -E '^[0-9]+% tests passed' "$out/$name-ctest.log" || echo "ctest did not finish")" $((SECONDS - t))
    echo "    Rust target $derived (expected $triple), flags $flags"
    echo "    ${objects:-FAIL: the build did not check the library's objects against the C compiler's}"
    [ -n "$objects" ] || failed=1
    echo "    cross.bit_identity: $(grep -h -m1 -E 'cases bit-identical|differs from the host' \
        "$builds/$name/Testing/Temporary/LastTest.log" || echo "no result")"
    if [[ "$flight" == *" $name "* ]]; then
        summary=$(grep -h -m1 -E '^[0-9]+ functions of the library' "$builds/$name/Testing/Temporary/LastTest.log" || true)
        echo "    cross.object_coverage: ${summary:-no result}"
        # A row of docs/verification.md's table of the object code's coverage.
        coverage_rows+=("| $name | $(sed -E 's/^([0-9]+) functions.*, ([0-9]+) of ([0-9]+) instructions executed; .* both ways ([0-9]+) of ([0-9]+), .* skipped ([0-9]+) of ([0-9]+); .*: impossible ([0-9]+), open ([0-9]+)\)$/\1 | \2 of \3 | \4 of \5 | \6 of \7 | \8 \/ \9/' <<< "$summary") |")
    fi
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
    stack_bound "$name" "$objdump" "$image" "$builds/$name/Testing/Temporary/LastTest.log"
done

# ---- The worst-case stack table of docs/targets.md is this run's ---------------------------
{
    echo "| processor | $(nm -g --defined-only "$(cross_library m4f)" 2> /dev/null |
        sed -n 's/.* T \(SunSafePoint_[A-Za-z]*\)$/\1/p' | LC_ALL=C sort -u | sed 's/.*/`&`/' | paste -sd'|' | sed 's/|/ | /g') |"
    echo "|---|---|---|---|---|---|"
    printf '%s\n' "${stack_rows[@]}"
    echo "| processor | \`SunSafePoint_reset\`, painted of the bound (worst case) | \`SunSafePoint_update\`, painted of the bound (worst case) |"
    echo "|---|---|---|"
    printf '%s\n' "${painted_rows[@]}"
} > "$out/stack_bounds.md"
if diff -u <(sed -n '/^## Worst-case stack/,/^## /p' docs/targets.md | grep '^|') "$out/stack_bounds.md" > "$out/stack_bounds.diff"; then
    echo "PASS docs/targets.md: the worst-case stack table is this run's (${#stack_rows[@]} processors)"
else
    failed=1
    echo "FAIL docs/targets.md: the worst-case stack table is not this run's ($out/stack_bounds.diff); this run's:"
    sed 's/^/    /' "$out/stack_bounds.md"
fi

# ---- The object code's coverage table of docs/verification.md is this run's ---------------
printf '%s\n' "${coverage_rows[@]}" > "$out/object_coverage.md"
if diff -u <(sed -n '/^### Object code on the flight processors/,/^## /p' docs/verification.md | grep '^| [a-z0-9]* | [0-9]') \
    "$out/object_coverage.md" > "$out/object_coverage.diff"; then
    echo "PASS docs/verification.md: the object code's coverage table is this run's (${#coverage_rows[@]} processors)"
else
    failed=1
    echo "FAIL docs/verification.md: the object code's coverage table is not this run's ($out/object_coverage.diff); this run's:"
    sed 's/^/    /' "$out/object_coverage.md"
fi

# The README's stack column: the bound of SunSafePoint_update on each flight processor.
readme_stack_ok=1
for entry in "m4f|Cortex-M4F" "m7|Cortex-M7" "ppc|PowerPC 32" "leon3|SPARC LEON3" "riscv64|RISC-V RV64GC"; do
    IFS='|' read -r name label <<< "$entry"
    want=$(sed -n 's/^SunSafePoint_update: \([0-9]*\) bytes.*/\1/p' "$out/$name-stack.txt" 2> /dev/null)
    got=$(awk -F' *[|] *' -v label="$label" 'index($2, label) == 1 { print $5 }' README.md)
    if [ -z "$want" ] || [ "$got" != "$want" ]; then
        readme_stack_ok=0
        echo "FAIL README.md: the stack of $label is '$got', this run's bound '${want:-none}'"
    fi
done
if [ "$readme_stack_ok" -eq 1 ]; then
    echo "PASS README.md: the stack column is this run's bound for the 5 flight processors"
else
    failed=1
fi

# ---- The test board under toolchain files with link settings of their own (boards.sh) ------
t=$SECONDS
if SUNSAFEPOINT_CARGO_TARGET_DIR="$PWD/target/cross-a" bash tests/cross/boards.sh > "$out/boards.txt" 2>&1; then
    printf 'PASS m4f      tests/cross/boards.sh: %d cases [%d s]\n' "$(grep -c '^PASS' "$out/boards.txt")" $((SECONDS - t))
else
    failed=1
    printf 'FAIL m4f      tests/cross/boards.sh [%d s]:\n' $((SECONDS - t))
    grep -v '^PASS' "$out/boards.txt" | head -10 | sed 's/^/    /'
fi

# ---- One object whichever way core is obtained --------------------------------------------
# x86-64 with the FMA extension, whose code variant reaches the instruction through the
# unstable core::f64::math: the library built with the target's installed core (Debian's
# rustc has it for x86-64) and with core built from source (SUNSAFEPOINT_CORE=source), the
# same settings otherwise: the library's object (code and read-only data) is the same byte for
# byte, and configure announced the variant build.rs chose (it fails otherwise; shown here too).
t=$SECONDS
for core in auto source; do
    library="$PWD/target/core-$core/x86_64-unknown-linux-gnu/release/libsunsafepoint.a"
    rm -rf "$out/core-$core"
    mkdir -p "$out/core-$core"
    (cd "$out/core-$core" && ar x "$library")
    # The library's own object (LTO has merged into it what it uses of core), its code and
    # read-only data section by section, without the file name.
    object=$(ls "$out/core-$core"/sunsafepoint*.o)
    for section in $(objdump -h "$object" | awk '$2 ~ /^\.(text|rodata)/ { print $2 }'); do
        objdump -s -j "$section" "$object" | tail -n +4
    done > "$out/core-$core.dump"
done
bytes=$(size -A "$out"/core-auto/sunsafepoint*.o 2> /dev/null | awk '$1 ~ /^\.(text|rodata)/ { n += $2 } END { print n + 0 }')
variant=$(sed -n 's/^-- sunsafepoint: code variant \([^ ]*\) .*/\1/p' "$out/core-auto-configure.log")
if grep -q "core for x86_64-unknown-linux-gnu: installed" "$out/core-auto-configure.log" &&
    grep -q "SUNSAFEPOINT_CORE=source; built from" "$out/core-source-configure.log" && [ -s "$out/core-auto.dump" ] &&
    cmp -s "$out/core-auto.dump" "$out/core-source.dump" && [ "$variant" = "sqrt=libm,product=fma,finite=product" ]; then
    printf 'PASS x86-64   one object with core installed and built from source: %d bytes of code and data, variant %s\n' \
        "$bytes" "$variant"
else
    failed=1
    echo "FAIL x86-64   the library's object differs with core installed and built from source, or the variant '$variant' is not sqrt=libm,product=fma,finite=product"
    diff "$out/core-auto.dump" "$out/core-source.dump" 2> /dev/null | head -5 | sed 's/^/    /'
fi
if SUNSAFEPOINT_MATH_VARIANT=sqrt=libm,product=dekker,finite=class cargo build --locked -p sunsafepoint \
    --target-dir "$PWD/target/core-announced" > "$out/core-announced.log" 2>&1; then
    failed=1
    echo "FAIL build.rs accepted a code variant other than its own"
elif grep -q "configure announced the code variant 'sqrt=libm,product=dekker,finite=class', build.rs chose" "$out/core-announced.log"; then
    printf 'PASS build.rs refuses a variant configure did not announce [%d s]\n' $((SECONDS - t))
else
    failed=1
    echo "FAIL build.rs failed for another reason ($out/core-announced.log)"
fi

# ---- The objects' check refuses what a core cannot run -------------------------------------
# Each processor's library checked as its build checks it (cmake/SunsafepointCheckObjects.cmake),
# against the object of a C compiler whose flags allow less: the check must fail, naming the
# attribute. (The PowerPC objects rustc makes carry no Tag_GNU_Power_ABI_FP: their float ABI
# is checked at configure only.)
object_cases=(
    "m7|arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard|Tag_FP_arch 'FPv5/FP-D16 for ARMv8'"
    "m4f|arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb|Tag_ABI_VFP_args 'VFP registers'"
    "armv7|arm-linux-gnueabihf-gcc -mfpu=vfpv2|Tag_FP_arch 'VFPv3-D16'"
    "r5f|arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard|Tag_CPU_arch_profile 'Realtime'"
    "riscv64|riscv64-linux-gnu-gcc -march=rv64imafd|e_flags RVC"
    "ppc|i686-linux-gnu-gcc|ELF MACHINE 'PowerPC'"
)
t=$SECONDS
refused=0
for entry in "${object_cases[@]}"; do
    IFS='|' read -r name compiler want <<< "$entry"
    read -r -a words <<< "$compiler"
    echo 'double probe(double x, double y) { return x * y + x; }' > "$out/probe.c"
    cp "$(cross_library "$name")" "$out/objects-$name.a"
    if "${words[@]}" -c "$out/probe.c" -o "$out/probe-$name.o" &&
        ! cmake -DREADELF=readelf -DLIBRARY="$out/objects-$name.a" -DPROBE="$out/probe-$name.o" -DSTAMP="$out/objects-$name.txt" \
            -P cmake/SunsafepointCheckObjects.cmake > "$out/objects-$name.log" 2>&1 &&
        tr -s ' \n' ' ' < "$out/objects-$name.log" | grep -qF -- "$want" && [ ! -e "$out/objects-$name.a" ]; then
        refused=$((refused + 1))
    else
        failed=1
        echo "FAIL the $name library against $compiler: not refused naming $want, or left in place ($out/objects-$name.log)"
    fi
done
[ "$refused" -ne ${#object_cases[@]} ] || printf 'PASS objects: %d of %d libraries refused against a C compiler allowing less, naming the attribute [%d s]\n' \
    "$refused" ${#object_cases[@]} $((SECONDS - t))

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
        bash examples/integrator/run.sh "$name" "$toolchain" "cmake/toolchains/$other.cmake" \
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

# ---- One install prefix for several processors ---------------------------------------------
# A mission's SDK: the installs of several toolchain files in one prefix, among them one built
# with a given Rust target and no flags (LEON3: the derived build passes -C target-cpu=leon3).
# Under each toolchain file find_package takes the install built under it; under another it
# refuses, naming each install and how it differs.
t=$SECONDS
sdk="$PWD/$out/sdk"
rm -rf "$sdk"
sdk_names=(m4f m7 ppc leon3 leon3-given)
for build in "${sdk_names[@]}"; do
    cmake --install "$builds/$build" --prefix "$sdk" > "$out/sdk-install.log" 2>&1 || { failed=1; echo "FAIL: cmake --install $builds/$build"; }
done
# Each in its own directory: a library straight in lib/ would be every install's.
if ls "$sdk"/lib/libsunsafepoint* > /dev/null 2>&1; then
    failed=1
    echo "FAIL: a cross install put its library in $sdk/lib/, where every other install puts its own"
fi
# consumer NAME LOG: configures examples/integrator under NAME's toolchain file against the SDK.
consumer() {
    cross_processor "$1"
    rm -rf "$builds/sdk-$1"
    cmake -S tests/cross/sdk_consumer -B "$builds/sdk-$1" -DCMAKE_TOOLCHAIN_FILE="$PWD/$toolchain" \
        -DCMAKE_PREFIX_PATH="$sdk" > "$2" 2>&1
}
for name in m4f m7 ppc leon3; do
    id=$(basename "$(ls "$builds/$name"/sunsafepoint-*.cmake)" .cmake)
    id=${id#sunsafepoint-}
    if consumer "$name" "$out/sdk-$name.log" && grep -q "sunsafepoint: found $id " "$out/sdk-$name.log" &&
        grep -q "sunsafepoint::static is $sdk/lib/sunsafepoint/$id/libsunsafepoint.a" "$out/sdk-$name.log"; then
        printf 'PASS %-8s find_package in the shared prefix: %s\n' "$name" \
            "$(grep -o 'sunsafepoint: found [^ ]* ([^)]*)' "$out/sdk-$name.log")"
    else
        failed=1
        printf 'FAIL %-8s find_package in the shared prefix did not take %s:\n' "$name" "$id"
        grep -E "sunsafepoint|Error" "$out/sdk-$name.log" | head -5 | sed 's/^/    /'
    fi
done
if consumer riscv64 "$out/sdk-riscv64.log"; then
    failed=1
    echo "FAIL riscv64  find_package in the shared prefix: accepted an install of another processor"
elif [ "$(tr -s ' \n' ' ' < "$out/sdk-riscv64.log" | grep -o "was built for the Rust target" | wc -l)" -eq 4 ]; then
    printf 'PASS %-8s find_package in the shared prefix refused, naming its 4 installs [%d s]\n' riscv64 $((SECONDS - t))
    tr -s ' \n' ' ' < "$out/sdk-riscv64.log" | grep -o "sparc-unknown-none-elf-[0-9a-f]* was built[^;]*" | cut -c1-300 | sed 's/^/    /'
else
    failed=1
    echo "FAIL riscv64  find_package in the shared prefix: refused without naming the 4 installs:"
    sed 's/^/    /' "$out/sdk-riscv64.log" | tail -20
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
