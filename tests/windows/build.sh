#!/usr/bin/env bash
# The Windows x86-64 C library, built on Linux with mingw-w64.
#
# Usage: bash tests/windows/build.sh
#
# Builds the C library as an integrator's cross build does (docs/integration.md, "In your
# cross build"): the project configured under cmake/toolchains/x86_64-w64-mingw32.cmake in
# build/windows, whose C compiler makes the Rust target x86_64-pc-windows-gnu, with Debian's
# cargo (its rustc builds `core` from the standard library's source, -Zbuild-std=core), and
# gathers what a Windows user links in target/windows/dist/:
#   sunsafepoint.dll       the shared library (exports the header's SunSafePoint_* functions)
#   libsunsafepoint.dll.a  its import library, as the linker wrote it (MinGW: -lsunsafepoint)
#   sunsafepoint.dll.lib   an import library for MSVC's link.exe (x86_64-w64-mingw32-dlltool,
#                          from sunsafepoint.def; named as Rust's MSVC target names its own,
#                          whose sunsafepoint.lib is the static library)
#   sunsafepoint.def       the DLL's exports (for `lib /def:sunsafepoint.def /machine:x64`)
#   libsunsafepoint.a      the static library (MinGW; no DLL needed at run time)
#   sunsafepoint.h         the header
# The cargo target directory is target/windows, the one the FMUs' Windows half
# (fmu/CMakeLists.txt, the same sub-build) uses in the test command, so cargo builds the
# library once for both.
# Installs missing Debian packages (apt-get, --no-install-recommends). Outputs go to build/
# and target/.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=build/windows
release=target/windows/x86_64-pc-windows-gnu/release
dist=target/windows/dist

# ---- Packages -----------------------------------------------------------------------------
source tests/cross/debian_rust.sh
install_missing rustc-web cargo-web rust-web-src gcc-mingw-w64-x86-64

# ---- The library --------------------------------------------------------------------------
t=$SECONDS
mkdir -p "$build"
if ! cmake -S . -B "$build" -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/x86_64-w64-mingw32.cmake \
    -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF -DSUNSAFEPOINT_INSTALL=OFF -DSUNSAFEPOINT_CARGO=/usr/bin/cargo \
    -DSUNSAFEPOINT_CARGO_PROFILE=release -DSUNSAFEPOINT_CARGO_TARGET_DIR="$PWD/target/windows" > "$build/configure.log" 2>&1; then
    cat "$build/configure.log"
    echo "FAIL: cmake -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/x86_64-w64-mingw32.cmake does not configure"
    exit 1
fi
grep -E '^-- sunsafepoint: (rustc|Rust target|core for)' "$build/configure.log" | sed 's/^-- /    /'
if ! cmake --build "$build" --target sunsafepoint_cargo_build > "$build/build.log" 2>&1; then
    cat "$build/build.log"
    echo "FAIL: the Windows build failed"
    exit 1
fi
echo "built the Windows library in $build [$((SECONDS - t)) s]"

# dll_exports DLL: the names in the DLL's export table, one a line.
dll_exports() {
    x86_64-w64-mingw32-objdump -p "$1" | awk '/^\[Ordinal\/Name Pointer\] Table/ { on = 1; next }
        on && NF == 0 { on = 0 } on { print $NF }'
}

rm -rf "$dist"
mkdir -p "$dist"
cp "$release/sunsafepoint.dll" "$release/libsunsafepoint.dll.a" "$release/libsunsafepoint.a" include/sunsafepoint.h "$dist/"
{
    echo "LIBRARY sunsafepoint.dll"
    echo "EXPORTS"
    dll_exports "$dist/sunsafepoint.dll" | sed 's/^/    /'
} > "$dist/sunsafepoint.def"
x86_64-w64-mingw32-dlltool -m i386:x86-64 -d "$dist/sunsafepoint.def" -D sunsafepoint.dll -l "$dist/sunsafepoint.dll.lib"
echo "Windows library in $dist: $(cd "$dist" && ls | tr '\n' ' ')"
