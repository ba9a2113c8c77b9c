#!/usr/bin/env bash
# Every test of sunsafepoint, in stages, on a fresh machine: it installs what it needs
# (Debian packages with apt-get, Python packages pinned in tests/requirements.txt into
# .venv) and runs, cheapest first:
#
#   lint      cargo fmt --check, clippy and rustdoc (warnings are errors), cppcheck + MISRA C:2012
#   rust      cargo test: the core, the C ABI from Rust, the header drift check, the main job;
#             the Rust crate as packaged: its files, its own tests unpacked, its rust-version
#   c         the CMake build (libraries, FMUs) and CTest, then the C tests under ASan + UBSan
#   cross     the Rust target derived for 56 toolchain files of the Debian cross compilers
#             (tests/rust_target/run.sh), then eleven other processors under QEMU
#             (tests/cross/run.sh): per processor, CMake with its toolchain file and test
#             board, the library's objects checked against the C compiler's, then CTest on the
#             target (memo and policy checks, 50,000 cases bit-identical to x86-64; on the
#             five flight processors the same run traced: every branch direction of the
#             library's object code taken both ways, or justified), each
#             export's worst-case stack bounded from the object code; the
#             boards under toolchains' own link settings, one install prefix for several
#             processors, one object whichever way core is obtained, the bare-metal example
#   windows   Windows x86-64 under Wine (tests/windows/run.sh)
#   fuzz      a short libFuzzer run of reset and update
#   python    the Basilisk extension built and installed, then pytest: Basilisk 2.12.1 and
#             exact arithmetic as oracles, the extension, the FMUs, the requirements trace
#   coverage  regions, lines, branches and conditions of src/ and capi/*/src/ by the Rust
#             tests, built by the cross builds' compiler (Debian's rustc): -C
#             instrument-coverage -Zcoverage-options=condition, Debian's
#             llvm-profdata-22 and llvm-cov-22 (100 %, exceptions justified in
#             docs/verification.md; the per-file table by .ci/structural_coverage.py), after
#             the check that every decision is shown to MC/DC, from the sources and rustc's
#             MIR of them (.ci/mcdc_decisions.py); then
#             MC/DC and branches of the FMUs' C with clang-22 (.ci/fmu_mcdc.sh, 100 %,
#             exceptions justified in docs/verification.md)
#
# `bash .ci/test-all.sh` runs them all and then checks that the working tree is as clean as
# it was (no lockfile or generated file changed, nothing untracked that .gitignore does not
# name). `bash .ci/test-all.sh rust cross` runs the named stages only, after `setup`, which
# always runs (`windows` and `python` take the FMU that `c` builds); `--list` names them.
# Every cargo build is --locked.
set -euo pipefail
cd "$(dirname "$0")/.."

all_stages=(lint rust c cross windows fuzz python coverage)
if [ "${1:-}" = "--list" ]; then
    printf '%s\n' "${all_stages[@]}"
    exit 0
fi
stages=("$@")
[ ${#stages[@]} -gt 0 ] || stages=("${all_stages[@]}")
for stage in "${stages[@]}"; do
    [[ " ${all_stages[*]} " == *" $stage "* ]] || { echo "unknown stage '$stage' (stages: ${all_stages[*]})" >&2; exit 2; }
done

step() { printf '\n==> %s  [%d s]\n' "$*" "$SECONDS"; }
tree_state() { git status --porcelain; git diff | sha256sum; }
tree_before="$(tree_state)"

source .ci/debian_packages.sh

# The Debian packages of the stages after `lint` and `rust` install in the background while
# those two run (they need none of them); each later stage waits for them first.
packages_pid=""
packages_ready() {
    [ -n "$packages_pid" ] || return 0
    if ! wait "$packages_pid"; then
        cat build/packages.log >&2
        echo "the Debian packages did not install (build/packages.log)" >&2
        exit 1
    fi
    packages_pid=""
}

setup() {
    step "setup: system tools and the Python environment (.venv)"
    # The Debian packages of every stage to run, in one apt-get call (each call is a round
    # of triggers). The stages' scripts still install what they miss themselves: these lists
    # only spare them the calls.
    local wanted=() stage
    # Debian's Rust with its standard library's source, and the MinGW-w64 linker.
    local fmu_windows_packages=(rustc-web cargo-web rust-web-src gcc-mingw-w64-x86-64)
    # CROSS_PACKAGES: the cross stage's (tests/cross/run.sh).
    source tests/cross/debian_rust.sh
    for stage in "${stages[@]}"; do
        case $stage in
            cross) wanted+=("${CROSS_PACKAGES[@]}") ;;
            # tests/windows/build.sh and tests/windows/run.sh
            windows) wanted+=("${fmu_windows_packages[@]}" wine64) ;;
            # The FMUs' Windows binaries, which the CMake build of either stage packs
            # (fmu/CMakeLists.txt: without MinGW-w64 the FMUs would hold Linux binaries only).
            c | python) wanted+=("${fmu_windows_packages[@]}") ;;
            # .ci/fmu_mcdc.sh builds the FMUs too: clang-22 with its profile runtime
            coverage) wanted+=(llvm-22 clang-22 libclang-rt-22-dev "${fmu_windows_packages[@]}") ;;
        esac
    done
    # Debian's python3 needs python3-venv for `python3 -m venv`.
    local now=(pkg-config cppcheck)
    python3 -c 'import ensurepip' 2> /dev/null || now+=(python3-venv)
    install_missing "${now[@]}"
    mkdir -p build
    install_missing "${wanted[@]}" > build/packages.log 2>&1 &
    packages_pid=$!
    python3 -m venv .venv
    .venv/bin/python -m pip install --quiet --disable-pip-version-check -r tests/requirements.txt
    export PATH="$PWD/.venv/bin:$PATH"
    # One cargo target directory for cargo and both CMake builds, so that the release
    # library is built once.
    export CARGO_TARGET_DIR="$PWD/target"
}

stage_lint() {
    step "lint: rustfmt, clippy and rustdoc (warnings are errors)"
    cargo fmt --all --check
    cargo clippy --locked --workspace --all-targets -- -D warnings
    RUSTDOCFLAGS="-D warnings" cargo doc --locked --workspace --no-deps
    step "lint: cppcheck with the MISRA C:2012 addon (deviations: docs/verification.md)"
    bash tests/static_analysis/cppcheck.sh
}

stage_rust() {
    step "rust: cargo test"
    cargo test --locked --workspace
    step "rust: the crate as packaged, built and tested on its own; its rust-version (tests/package/check.sh)"
    bash tests/package/check.sh
}

stage_c() {
    packages_ready
    step "c: CMake build and CTest (install, consumer and ABI tests, the FMUs for Linux and Windows)"
    cmake -S . -B build/test -DCMAKE_BUILD_TYPE=Release -DSUNSAFEPOINT_CARGO_TARGET_DIR="$CARGO_TARGET_DIR" > /dev/null
    # `all` holds the FMUs here: their FMI headers come from the fmpy in .venv; naming them
    # makes a build without the headers fail.
    cmake --build build/test -j2 --target all sunsafepoint_fmu sunsafepoint_fmu3
    # The derivation test needs the cross compilers: the cross stage runs it.
    ctest --test-dir build/test --output-on-failure -LE cross_compilers
    step "c: the C tests under AddressSanitizer and UndefinedBehaviorSanitizer"
    cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=Debug -DSUNSAFEPOINT_SANITIZE=ON \
        -DSUNSAFEPOINT_CARGO_TARGET_DIR="$CARGO_TARGET_DIR" > /dev/null
    cmake --build build/sanitize -j2 --target sunsafepoint_c_tests
    ctest --test-dir build/sanitize --output-on-failure -L c_tests
}

stage_cross() {
    packages_ready
    step "cross: the derivation test, then eleven processors under QEMU: cmake -DCMAKE_TOOLCHAIN_FILE=<processor>.cmake, ctest (tests/cross/run.sh)"
    bash tests/cross/run.sh
}

stage_windows() {
    packages_ready
    step "windows: the DLL, the static library and the FMUs' Windows binaries under Wine (tests/windows/run.sh)"
    # The FMUs are the `c` stage's, each holding its Linux and its Windows binary.
    SUNSAFEPOINT_FMU_BUILD_DIR="$PWD/build/test" bash tests/windows/run.sh
}

stage_fuzz() {
    packages_ready
    step "fuzz: a short run"
    bash fuzz/run.sh 20
}

stage_python() {
    packages_ready
    step "python: the Basilisk extension (basilisk/) built and installed"
    # Its CMake build takes the library from the shared cargo target directory too.
    SKBUILD_CMAKE_DEFINE="SUNSAFEPOINT_CARGO_TARGET_DIR=$CARGO_TARGET_DIR" \
        python -m pip install --quiet --disable-pip-version-check --no-build-isolation ./basilisk
    step "python: pytest against Basilisk 2.12.1 and exact arithmetic, the extension, the FMUs, the requirements trace"
    # tests/python/test_fmu.py takes the FMUs from the `c` stage's build when it is there.
    SUNSAFEPOINT_FMU_BUILD_DIR="$PWD/build/test" pytest -q tests/python
}

stage_coverage() {
    packages_ready
    step "coverage: decisions that condition coverage cannot show to MC/DC, from the sources and the compiler's MIR (.ci/mcdc_decisions.py)"
    # The library's Rust: what goes into libsunsafepoint (unit-test modules are skipped).
    local sources=(src/*.rs src/numerics/*.rs capi/src/*.rs capi/*/src/*.rs)
    # The MIR of each crate of the library, with its spans: the core as the host builds it,
    # and once more with the code of every other variant compiled in (the unit-test build
    # holds both finiteness tests and Newton's square root; the flag adds the fused
    # multiply-add's path of the exact product).
    # The compiler is the cross builds' (tests/cross/debian_rust.sh): Debian's rustc and cargo,
    # in target directories of their own.
    local flight_cargo=(env RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1 /usr/bin/cargo)
    local mir=target/mir
    mkdir -p "$mir"
    local emit=(--emit="mir=$PWD/$mir/CRATE.mir" -Zmir-include-spans=on)
    local mir_cargo=("${flight_cargo[@]}" rustc --locked --quiet --target-dir "$PWD/$mir/build")
    "${mir_cargo[@]}" -p sunsafepoint --lib -- "${emit[@]/CRATE/core}"
    "${mir_cargo[@]}" -p sunsafepoint --lib --profile test -- "${emit[@]/CRATE/core-variants}" \
        --cfg sunsafepoint_hardware_fma
    "${mir_cargo[@]}" -p sunsafepoint-ffi --lib -- "${emit[@]/CRATE/ffi}"
    "${mir_cargo[@]}" -p sunsafepoint-c-runtime --lib -- "${emit[@]/CRATE/runtime}"
    python3 .ci/mcdc_decisions.py docs/verification.md "${sources[@]}" --mir "$mir"/*.mir
    step "coverage: regions, lines, branches and conditions of src/ and capi/*/src/ by the Rust tests (-C instrument-coverage -Zcoverage-options=condition, llvm-cov; 100 % required)"
    # rustc's source-based coverage, read with Debian's LLVM tools of rustc's LLVM major
    # (Debian's rustc 1.96: LLVM 22; llvm-22 22.1.x reads its profiles). -Zcoverage-options=condition
    # (RUSTC_BOOTSTRAP: a -Z option on stable) makes every operand of && and || a branch
    # region of its own, beside those of if, while and match guards.
    install_missing llvm-22
    # Instrumented, so in a target directory of its own. The same tests as `rust` of the
    # default members (the core, the C crates), without the C ABI test: its C programs run in
    # processes of their own and add nothing here. No --target: with one, the crates that are
    # both proc-macro and test dependencies (syn, cc, ...) would be built twice. So build
    # scripts and proc-macros are instrumented too; their profiles go to the same folder (not
    # into the source tree) and match no function of the test executables.
    local dir="$PWD/target/coverage"
    local cargo_test=("${flight_cargo[@]}" test --locked --tests --target-dir "$dir")
    rm -rf "$dir/profraw"
    mkdir -p "$dir/profraw"
    # --cfg sunsafepoint_hardware_fma compiles in the one decision of a code variant the host
    # does not ship (the exact product's test for the fused multiply-add, which core computes
    # in software here, bit for bit as the instruction does); the split stays in use below it.
    export RUSTFLAGS="-C instrument-coverage -Zcoverage-options=condition --cfg sunsafepoint_hardware_fma" \
        LLVM_PROFILE_FILE="$dir/profraw/%m-%p.profraw"
    # The test executables, for llvm-cov's -object.
    "${cargo_test[@]}" --no-run --quiet --message-format=json-render-diagnostics > "$dir/build.json"
    local objects=()
    mapfile -t objects < <(python3 -c 'import json, sys
for line in open(sys.argv[1]):
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m.get("executable") and m["profile"]["test"]:
        print(m["executable"])' "$dir/build.json")
    [ ${#objects[@]} -gt 0 ] || { echo "coverage: cargo named no test executable" >&2; return 1; }
    "${cargo_test[@]}" --quiet -- --skip memo_checks_pass_when_called_from_c
    unset RUSTFLAGS LLVM_PROFILE_FILE
    llvm-profdata-22 merge --sparse "$dir"/profraw/*.profraw -o "$dir/tests.profdata"
    local others=("${objects[@]:1}")
    local report=(--instr-profile="$dir/tests.profdata" "${objects[0]}" "${others[@]/#/-object=}" "${sources[@]}")
    llvm-cov-22 export --format=lcov "${report[@]}" > "$dir/lcov.info"
    llvm-cov-22 export --format=text "${report[@]}" > "$dir/coverage.json"
    python3 .ci/structural_coverage.py "$dir/lcov.info" "$dir/coverage.json" docs/verification.md "${sources[@]}"
    step "coverage: MC/DC and branches of the FMUs' C (fmu/) by the tests that drive them (clang-22 -fcoverage-mcdc; 100 %, docs/verification.md)"
    bash .ci/fmu_mcdc.sh
}

setup
for stage in "${stages[@]}"; do
    "stage_$stage"
done

if [ $# -eq 0 ]; then
    step "the working tree is as clean as before (lockfiles current, nothing generated into the sources)"
    if [ "$(tree_state)" != "$tree_before" ]; then
        printf 'the test command changed the working tree:\n%s\n' "$(git status --porcelain)" >&2
        exit 1
    fi
fi
step "done: ${stages[*]}"
