#!/usr/bin/env bash
# Runs every test of sunsafepoint on a fresh machine: it sets up its own Python
# environment (pinned in tests/requirements.txt: cmake, pytest, mpmath, Basilisk 2.12.1 as
# the reference implementation, and bsk-sdk, swig, scikit-build-core and ninja for the
# Basilisk extension), then runs the Rust tests (including the header drift check and the
# C ABI test), clippy and rustdoc with warnings as errors, cppcheck with its MISRA C:2012
# addon, line coverage of src/ (cargo-tarpaulin), the CMake build with its CTest suite, the
# C tests again under ASan and UBSan, a short fuzz run, builds and installs the Basilisk
# extension (basilisk/), and runs the cross-language tests against Basilisk (the
# extension's among them), the FMU's tests with FMPy, and the requirements trace (pytest).
# Every cargo build is --locked, and the run ends by checking that it left the working tree
# clean (no lockfile or generated file changed, nothing untracked that .gitignore does not name).
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n==> %s  [%d s]\n' "$*" "$SECONDS"; }

step "Python environment (.venv)"
python3 -m venv .venv
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r tests/requirements.txt
export PATH="$PWD/.venv/bin:$PATH"

step "cargo test"
cargo test --locked
# The main job's own package (not a default member; only its own dependencies).
cargo test --locked -p safe-mode

step "Rust static analysis (clippy and rustdoc, warnings are errors)"
cargo clippy --locked --all-targets -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --locked --no-deps

step "System tools (pkg-config for the consumer tests, cppcheck for the MISRA check)"
missing=()
command -v pkg-config > /dev/null || missing+=(pkg-config)
command -v cppcheck > /dev/null || missing+=(cppcheck)
if [ ${#missing[@]} -gt 0 ]; then
    sudo_if_needed=""
    if [ "$(id -u)" -ne 0 ]; then sudo_if_needed="sudo"; fi
    $sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    $sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" > /dev/null
fi
pkg-config --version

step "cppcheck with the MISRA C:2012 addon (deviations: docs/verification.md)"
bash tests/static_analysis/cppcheck.sh

step "Line coverage of src/ by the Rust tests (cargo-tarpaulin, LLVM engine; 100 % required)"
if ! cargo tarpaulin --version 2> /dev/null | grep -q '0\.37\.5'; then
    cargo install --locked cargo-tarpaulin --version 0.37.5
fi
# capi/ffi/tests/c_abi.rs runs C programs in processes of their own, which add no coverage here.
cargo tarpaulin --locked --engine llvm --skip-clean --target-dir target/tarpaulin \
    --include-files 'src/*' --out Stdout --out Json --output-dir target/tarpaulin --fail-under 100 \
    -- --skip memo_checks_pass_when_called_from_c

step "CMake build and CTest (with the install, consumer and ABI tests, and sunsafepoint.fmu)"
cmake -S . -B build/test -DCMAKE_BUILD_TYPE=Release > /dev/null
# `all` holds the FMU here: its FMI 2.0 headers come from the fmpy in .venv.
cmake --build build/test -j2 --target all sunsafepoint_fmu
ctest --test-dir build/test --output-on-failure

step "Other processors under QEMU (tests/cross/run.sh)"
bash tests/cross/run.sh

step "C tests under AddressSanitizer and UndefinedBehaviorSanitizer"
cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=Debug -DSUNSAFEPOINT_SANITIZE=ON > /dev/null
cmake --build build/sanitize -j2 --target sunsafepoint_c_tests
ctest --test-dir build/sanitize --output-on-failure -L c_tests

step "fuzz (short run)"
bash fuzz/run.sh 20

step "Basilisk extension (basilisk/): build and install sunsafepoint-bsk"
.venv/bin/python -m pip install --quiet --disable-pip-version-check --no-build-isolation ./basilisk

step "Cross-language tests against Basilisk 2.12.1 and exact arithmetic, the extension, and the requirements trace (pytest)"
# tests/python/test_fmu.py takes sunsafepoint.fmu from the build above.
SUNSAFEPOINT_FMU_BUILD_DIR="$PWD/build/test" pytest -q tests/python

step "Working tree clean (lockfiles current, nothing generated into the sources)"
dirty="$(git status --porcelain)"
if [ -n "$dirty" ]; then
    printf 'the test command changed the working tree:\n%s\n' "$dirty" >&2
    exit 1
fi

step "done"
