#!/usr/bin/env bash
# Runs every test of sunsafepoint on a fresh machine: it sets up its own Python
# environment (pinned in tests/requirements.txt: cmake, pytest, mpmath, and Basilisk
# 2.12.1 as the reference implementation), then runs the Rust tests (including the header
# drift check and the C ABI test), the CMake build with its CTest suite, and the
# cross-language tests against Basilisk.
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n==> %s\n' "$*"; }

step "Python environment (.venv)"
python3 -m venv .venv
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r tests/requirements.txt
export PATH="$PWD/.venv/bin:$PATH"

step "cargo test"
cargo test --locked

step "CMake build and CTest"
cmake -S . -B build/test -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build/test -j2
ctest --test-dir build/test --output-on-failure
