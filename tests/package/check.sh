#!/usr/bin/env bash
# The Rust crate as a dependency: what `cargo package -p sunsafepoint` ships, that the
# unpacked crate builds and passes its own tests outside the repository, and its declared
# rust-version against its dependencies'.
#
#   1. `cargo package --list` against tests/package/files.txt (cargo's .cargo_vcs_info.json,
#      written only from a clean checkout, aside): a file added to or dropped from the crate
#      fails here until the list says so.
#   2. The .crate unpacked into a temporary folder outside the workspace, then `cargo test
#      --locked` there (the lockfile inside the crate).
#   3. tests/package/rust_version.py.
set -euo pipefail
cd "$(dirname "$0")/../.."
target_dir=${CARGO_TARGET_DIR:-$PWD/target}

listed=$(cargo package -p sunsafepoint --locked --allow-dirty --list 2> /dev/null | grep -vx '.cargo_vcs_info.json')
if ! diff -u tests/package/files.txt - <<< "$listed"; then
    echo "FAIL: cargo package -p sunsafepoint ships other files than tests/package/files.txt (diff above: + shipped, - listed)"
    exit 1
fi
echo "cargo package -p sunsafepoint: the $(wc -l <<< "$listed") files of tests/package/files.txt"

cargo package -p sunsafepoint --locked --allow-dirty --no-verify --quiet
version=$(cargo metadata --format-version 1 --locked --no-deps |
    python3 -c 'import json, sys; print(next(p["version"] for p in json.load(sys.stdin)["packages"] if p["name"] == "sunsafepoint"))')
crate="$target_dir/package/sunsafepoint-$version.crate"
# Outside the workspace (cargo would take the crate for a member of it), at a path fixed for
# this target directory: cargo hashes a path package relative to its workspace root and
# compares file times, so a test binary built at another path would pass for fresh, with
# that other path compiled into its env!("CARGO_MANIFEST_DIR").
unpacked="${TMPDIR:-/tmp}/sunsafepoint-package-$(printf '%s' "$target_dir" | sha256sum | cut -c1-16)"
rm -rf "$unpacked"
mkdir -p "$unpacked"
trap 'rm -rf "$unpacked"' EXIT
tar -xzf "$crate" -C "$unpacked"
echo "the unpacked crate's tests ($(basename "$crate"), $(du -k "$crate" | cut -f1) KiB):"
(cd "$unpacked/sunsafepoint-$version" && cargo test --locked --quiet --target-dir "$target_dir/package-test")

python3 tests/package/rust_version.py
