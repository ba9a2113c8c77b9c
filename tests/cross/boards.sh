#!/usr/bin/env bash
# The test board under toolchain files that make link choices of their own
# (c_tests/boards/board.cmake): the Cortex-M4F with SUNSAFEPOINT_TEST_BOARD=mps2-an386 under
# these toolchain files (tests/cross/toolchains/, cmake/toolchains/), one PASS or FAIL line
# per case:
#   flags    tests/cross/toolchain_links.cmake (cmake -P): how the board reads a driver's
#            command line: --specs, -T (also through -Wl, and -Xlinker), -Ttext=, -nostdlib
#   nano     cortex-m4f-nano.cmake    --specs=nano.specs in CMAKE_C_FLAGS_INIT: the board adds
#                                     --specs=rdimon.specs beside it
#   release  cortex-m4f.cmake         --specs=rdimon.specs in -DCMAKE_EXE_LINKER_FLAGS_RELEASE:
#                                     the board does not give it a second time
#   script   cortex-m4f-script.cmake  -T in CMAKE_EXE_LINKER_FLAGS_RELEASE_INIT: left out of the
#                                     test programs' links, the toolchain's other linker flags kept
#   nosys    cortex-m4f-nosys.cmake   --specs=nosys.specs: refused at configure, naming the flag
#   rdimon   cortex-m4f-rdimon.cmake  --specs=rdimon.specs in CMAKE_EXE_LINKER_FLAGS_INIT: not
#                                     given again; built, and memo.check1 run on QEMU
# Only the last builds (one cargo build of the M4F library, into SUNSAFEPOINT_CARGO_TARGET_DIR,
# default target/cross-a: tests/cross/run.sh's for the M4F); the others are judged by the link
# lines CMake generates (Unix Makefiles' link.txt) or by the configure error. The exit status
# is non-zero if any case is not as expected. Needs cmake on PATH; installs missing Debian
# packages as tests/cross/run.sh does.
set -euo pipefail
cd "$(dirname "$0")/../.."
command -v cmake > /dev/null || { echo "tests/cross/boards.sh needs cmake on PATH (pip install cmake)" >&2; exit 1; }
source tests/cross/debian_rust.sh
install_missing rustc-web cargo-web rust-web-src gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm
builds=build/boards
cargo_dir=${SUNSAFEPOINT_CARGO_TARGET_DIR:-$PWD/target/cross-a}
failed=0

# configure CASE TOOLCHAIN [CMAKE_ARG...]: a fresh configure of build/boards/CASE under
# tests/cross/toolchains/TOOLCHAIN.cmake (or cmake/toolchains/), into build/boards/CASE.log.
configure() {
    local name=$1 toolchain=tests/cross/toolchains/$2.cmake
    shift 2
    [ -f "$toolchain" ] || toolchain=cmake/toolchains/$(basename "$toolchain")
    rm -rf "${builds:?}/$name"
    mkdir -p "$builds"
    cmake -S . -B "$builds/$name" -G "Unix Makefiles" -DCMAKE_TOOLCHAIN_FILE="$toolchain" \
        -DSUNSAFEPOINT_TEST_BOARD=mps2-an386 -DCMAKE_BUILD_TYPE=Release -DSUNSAFEPOINT_CARGO=/usr/bin/cargo \
        -DSUNSAFEPOINT_CARGO_TARGET_DIR="$cargo_dir" "$@" > "$builds/$name.log" 2>&1
}

# link_line CASE TARGET: the command CMake links TARGET of c_tests/ with (nothing if none).
link_line() {
    local file
    file=$(find "$builds/$1/c_tests" -path "*/CMakeFiles/$2.dir/link.txt" 2> /dev/null | head -n 1)
    [ -z "$file" ] || cat "$file"
}

# count TEXT WORD: how often WORD is in TEXT.
count() { grep -o -- "$2" <<< "$1" | wc -l; }

# result CASE ok|fail DETAIL...: the case's line; a failure shows the end of its log.
result() {
    if [ "$2" = ok ]; then
        printf 'PASS %-8s %s\n' "$1" "${*:3}"
    else
        failed=1
        printf 'FAIL %-8s %s\n' "$1" "${*:3}"
        tail -n 8 "$builds/$1.log" 2> /dev/null | sed 's/^/    /' || true
    fi
}

# ---- flags: how the board reads the toolchain's flags ----------------------------------------
mkdir -p "$builds"
if cmake -P tests/cross/toolchain_links.cmake > "$builds/flags.log" 2>&1; then
    result flags ok "tests/cross/toolchain_links.cmake: --specs, -T, -Wl, -Xlinker, -Ttext=, -nostdlib read as expected"
else
    result flags fail "tests/cross/toolchain_links.cmake:"
fi

# ---- nano: the board's rdimon.specs beside the toolchain's nano.specs -------------------------
if configure nano cortex-m4f-nano; then
    line=$(link_line nano check1_nominal)
    if [ "$(count "$line" 'specs=nano\.specs')" -ge 1 ] && [ "$(count "$line" 'specs=rdimon\.specs')" -eq 1 ]; then
        result nano ok "cortex-m4f-nano.cmake: the test programs link with nano.specs and the board's rdimon.specs"
    else
        result nano fail "cortex-m4f-nano.cmake: link line of check1_nominal: $line"
    fi
else
    result nano fail "cortex-m4f-nano.cmake does not configure"
fi

# ---- release: rdimon.specs from a configuration's flags, given on the command line -------------
if configure release cortex-m4f -DCMAKE_EXE_LINKER_FLAGS_RELEASE=--specs=rdimon.specs; then
    line=$(link_line release check1_nominal)
    if [ "$(count "$line" 'specs=rdimon\.specs')" -eq 1 ]; then
        result release ok "cortex-m4f.cmake, -DCMAKE_EXE_LINKER_FLAGS_RELEASE=--specs=rdimon.specs: rdimon.specs once"
    else
        result release fail "-DCMAKE_EXE_LINKER_FLAGS_RELEASE=--specs=rdimon.specs: link line of check1_nominal: $line"
    fi
else
    result release fail "cortex-m4f.cmake with -DCMAKE_EXE_LINKER_FLAGS_RELEASE=--specs=rdimon.specs does not configure"
fi

# ---- script: the toolchain's link script out of the test programs' links, its other flags in ---
if configure script cortex-m4f-script; then
    check1=$(link_line script check1_nominal)
    cross=$(link_line script cross_check)
    if [ "$(count "$check1$cross" 'flight-computer\.ld')" -eq 0 ] &&
        [ "$(count "$check1" 'examples/bare-metal/link\.ld')" -eq 1 ] &&
        [ "$(count "$check1$cross" 'print-memory-usage')" -eq 2 ] &&
        grep -q "flight-computer.ld.*is left out" "$builds/script.log"; then
        result script ok "cortex-m4f-script.cmake: its -T left out of the test programs' links (the board's link.ld in)," \
            "its --print-memory-usage kept"
    else
        result script fail "cortex-m4f-script.cmake: link lines: $check1 / $cross"
    fi
else
    result script fail "cortex-m4f-script.cmake does not configure"
fi

# ---- nosys: refused at configure, naming the flag ----------------------------------------------
if configure nosys cortex-m4f-nosys; then
    result nosys fail "cortex-m4f-nosys.cmake configures: no refusal of --specs=nosys.specs"
else
    # CMake wraps the message: its lines joined again.
    error=$(sed -n '/^CMake Error/,/^Call Stack/p' "$builds/nosys.log" | tr -s ' \n' '  ')
    if grep -q -- "the toolchain links with --specs=nosys.specs (CMAKE_EXE_LINKER_FLAGS)" <<< "$error" &&
        grep -q "Configure the tests with a toolchain file without --specs=nosys.specs" <<< "$error"; then
        refusal=$(sed 's/.*(message): //; s/, newlib.*//' <<< "$error")
        result nosys ok "cortex-m4f-nosys.cmake: refused at configure: $refusal"
    else
        result nosys fail "cortex-m4f-nosys.cmake: the configure failed otherwise"
    fi
fi

# ---- rdimon: the toolchain's rdimon.specs alone; built and run -----------------------------------
t=$SECONDS
if ! configure rdimon cortex-m4f-rdimon; then
    result rdimon fail "cortex-m4f-rdimon.cmake does not configure"
elif [ "$(count "$(link_line rdimon check1_nominal)" 'specs=rdimon\.specs')" -ne 1 ]; then
    result rdimon fail "cortex-m4f-rdimon.cmake: link line of check1_nominal: $(link_line rdimon check1_nominal)"
elif ! cmake --build "$builds/rdimon" -j2 --target check1_nominal >> "$builds/rdimon.log" 2>&1; then
    result rdimon fail "cortex-m4f-rdimon.cmake: check1_nominal does not build ($builds/rdimon.log)"
elif ! ctest --test-dir "$builds/rdimon" -R 'memo\.check1_' --output-on-failure --timeout 300 \
    >> "$builds/rdimon.log" 2>&1 ||
    ! summary=$(grep -E '^100% tests passed.* out of [1-9]' "$builds/rdimon.log"); then
    result rdimon fail "cortex-m4f-rdimon.cmake: memo.check1 fails on mps2-an386 ($builds/rdimon.log)"
else
    result rdimon ok "cortex-m4f-rdimon.cmake: rdimon.specs once; memo.check1 on mps2-an386:" \
        "$summary [$((SECONDS - t)) s]"
fi
exit $failed
