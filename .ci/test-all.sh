#!/usr/bin/env bash
# Every test of sunsafepoint, in stages, on a fresh machine: it installs what it needs
# (Debian packages with apt-get, Python packages pinned in tests/requirements.txt into
# .venv, cargo-tarpaulin from crates.io) and runs, cheapest first:
#
#   lint      cargo fmt --check, clippy and rustdoc (warnings are errors), cppcheck + MISRA C:2012
#   rust      cargo test: the core, the C ABI from Rust, the header drift check, the main job
#   c         the CMake build (libraries, FMUs) and CTest, then the C tests under ASan + UBSan
#   cross     five other processors under QEMU, bit-identical to x86-64 (tests/cross/run.sh)
#   windows   Windows x86-64 under Wine (tests/windows/run.sh)
#   fuzz      a short libFuzzer run of reset and update
#   python    the Basilisk extension built and installed, then pytest: Basilisk 2.12.1 and
#             exact arithmetic as oracles, the extension, the FMUs, the requirements trace
#   coverage  line coverage of src/ and capi/ffi/src/ by the Rust tests (cargo-tarpaulin; 100 %)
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

apt_install() {
    local sudo_if_needed=""
    if [ "$(id -u)" -ne 0 ]; then sudo_if_needed="sudo"; fi
    $sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    $sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@" > /dev/null
}

setup() {
    step "setup: system tools and the Python environment (.venv)"
    local missing=()
    command -v pkg-config > /dev/null || missing+=(pkg-config)
    command -v cppcheck > /dev/null || missing+=(cppcheck)
    # Debian's python3 needs python3-venv for `python3 -m venv`.
    python3 -c 'import ensurepip' 2> /dev/null || missing+=(python3-venv)
    if [ ${#missing[@]} -gt 0 ]; then apt_install "${missing[@]}"; fi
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
}

stage_c() {
    step "c: CMake build and CTest (install, consumer and ABI tests, sunsafepoint.fmu)"
    cmake -S . -B build/test -DCMAKE_BUILD_TYPE=Release -DSUNSAFEPOINT_CARGO_TARGET_DIR="$CARGO_TARGET_DIR" > /dev/null
    # `all` holds the FMUs here: their FMI headers come from the fmpy in .venv.
    cmake --build build/test -j2 --target all sunsafepoint_fmu
    ctest --test-dir build/test --output-on-failure
    step "c: the C tests under AddressSanitizer and UndefinedBehaviorSanitizer"
    cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=Debug -DSUNSAFEPOINT_SANITIZE=ON \
        -DSUNSAFEPOINT_CARGO_TARGET_DIR="$CARGO_TARGET_DIR" > /dev/null
    cmake --build build/sanitize -j2 --target sunsafepoint_c_tests
    ctest --test-dir build/sanitize --output-on-failure -L c_tests
}

stage_cross() {
    step "cross: other processors under QEMU (tests/cross/run.sh)"
    bash tests/cross/run.sh
}

stage_windows() {
    step "windows: the DLL, the static library and the FMU's win64 binary under Wine (tests/windows/run.sh)"
    # Adds binaries/win64 to the `c` stage's sunsafepoint.fmu, into target/windows/sunsafepoint.fmu.
    SUNSAFEPOINT_FMU_BUILD_DIR="$PWD/build/test" bash tests/windows/run.sh
}

stage_fuzz() {
    step "fuzz: a short run"
    bash fuzz/run.sh 20
}

stage_python() {
    step "python: the Basilisk extension (basilisk/) built and installed"
    # Its CMake build takes the library from the shared cargo target directory too.
    SKBUILD_CMAKE_DEFINE="SUNSAFEPOINT_CARGO_TARGET_DIR=$CARGO_TARGET_DIR" \
        python -m pip install --quiet --disable-pip-version-check --no-build-isolation ./basilisk
    step "python: pytest against Basilisk 2.12.1 and exact arithmetic, the extension, the FMUs, the requirements trace"
    # tests/python/test_fmu.py takes the FMUs from the `c` stage's build when it is there.
    SUNSAFEPOINT_FMU_BUILD_DIR="$PWD/build/test" pytest -q tests/python
}

stage_coverage() {
    step "coverage: line coverage of src/ and capi/ffi/src/ by the Rust tests (cargo-tarpaulin, LLVM engine; 100 % required)"
    if ! cargo tarpaulin --version 2> /dev/null | grep -q '0\.37\.5'; then
        cargo install --locked cargo-tarpaulin --version 0.37.5
    fi
    # Instrumented, so in a target directory of its own: the core (src/) and the C API
    # (capi/ffi/src/). The C ABI test runs C programs in processes of their own, which add no
    # coverage here.
    cargo tarpaulin --locked --engine llvm --skip-clean --target-dir target/tarpaulin \
        --include-files 'src/*' 'capi/ffi/src/*' --out Stdout --out Json --output-dir target/tarpaulin --fail-under 100 \
        -- --skip memo_checks_pass_when_called_from_c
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
