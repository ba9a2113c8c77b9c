#!/usr/bin/env bash
# The Windows x86-64 C library, built on Linux with mingw-w64.
#
# Usage: bash tests/windows/build.sh
#
# Builds the C library for x86_64-pc-windows-gnu with Debian's Rust toolchain (rustc-web,
# with the standard library's source for -Zbuild-std=core) and x86_64-w64-mingw32-gcc as
# linker, and gathers what a Windows user links in target/windows/dist/:
#   sunsafepoint.dll       the shared library (exports the header's SunSafePoint_* functions)
#   libsunsafepoint.dll.a  its import library, as the linker wrote it (MinGW: -lsunsafepoint)
#   sunsafepoint.dll.lib   an import library for MSVC's link.exe (x86_64-w64-mingw32-dlltool,
#                          from sunsafepoint.def; named as Rust's MSVC target names its own,
#                          whose sunsafepoint.lib is the static library)
#   sunsafepoint.def       the DLL's exports (for `lib /def:sunsafepoint.def /machine:x64`)
#   libsunsafepoint.a      the static library (MinGW; no DLL needed at run time)
#   sunsafepoint.h         the header
# The FMUs' Windows binaries come from the CMake build (fmu/CMakeLists.txt), which runs the
# same cargo command in <cargo target directory>/windows: target/windows too in the test
# command, so the two share one build.
# Installs missing Debian packages (apt-get, --no-install-recommends). Outputs go to target/.
set -euo pipefail
cd "$(dirname "$0")/../.."
triple=x86_64-pc-windows-gnu
release=target/windows/$triple/release
dist=target/windows/dist

# ---- Packages -----------------------------------------------------------------------------
source tests/cross/debian_rust.sh
install_missing rustc-web cargo-web rust-web-src gcc-mingw-w64-x86-64

# ---- The library --------------------------------------------------------------------------
# Debian's cargo and rustc (rustup's come first on PATH). The same command by hand:
#   RUSTC_BOOTSTRAP=1 CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc \
#     /usr/bin/cargo build --release -p sunsafepoint-capi --target x86_64-pc-windows-gnu -Zbuild-std=core
echo "building the Windows library ($(/usr/bin/rustc --version), $triple)"
mkdir -p target/windows
if ! debian_cargo --target "$triple" --target-dir target/windows > target/windows/cargo.log 2>&1; then
    cat target/windows/cargo.log
    echo "FAIL: the Windows build failed"
    exit 1
fi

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
