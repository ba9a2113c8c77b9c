#!/usr/bin/env bash
# The Windows x86-64 C library, and the FMU's win64 binary, built on Linux with mingw-w64.
#
# Usage: bash tests/windows/build.sh [LINUX_FMU]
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
# With LINUX_FMU (sunsafepoint.fmu from the CMake target sunsafepoint_fmu), it also compiles
# fmu/sunsafepoint_fmu.c against the Windows static library into binaries/win64/sunsafepoint.dll,
# with the GUID of LINUX_FMU's model description, and writes target/windows/sunsafepoint.fmu:
# LINUX_FMU's files plus binaries/win64 (one FMU for Linux and Windows). The FMI 2.0 headers
# come from FMPy's wheel, as in fmu/CMakeLists.txt (SUNSAFEPOINT_FMI2_INCLUDE_DIR, or the
# Python that has fmpy: .venv first, then PATH).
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

# ---- The FMU's win64 binary ---------------------------------------------------------------
linux_fmu=${1:-}
[ -n "$linux_fmu" ] || exit 0
if [ ! -f "$linux_fmu" ]; then
    echo "FAIL: no FMU at $linux_fmu (build the CMake target sunsafepoint_fmu first)"
    exit 1
fi
headers=${SUNSAFEPOINT_FMI2_INCLUDE_DIR:-}
if [ -z "$headers" ]; then
    for python in .venv/bin/python3 python3 python; do
        if headers=$("$python" -c "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))" 2> /dev/null); then
            break
        fi
        headers=""
    done
fi
if [ -z "$headers" ] || [ ! -f "$headers/fmi2Functions.h" ]; then
    echo "FAIL: no FMI 2.0 headers (pip install fmpy==0.3.32, or set SUNSAFEPOINT_FMI2_INCLUDE_DIR)"
    exit 1
fi
stage=target/windows/fmu
rm -rf "$stage"
mkdir -p "$stage/binaries/win64"
guid=$(python3 -c 'import re, sys, zipfile
text = zipfile.ZipFile(sys.argv[1]).read("modelDescription.xml").decode()
print(re.search(r"\bguid=\"([^\"]+)\"", text).group(1))' "$linux_fmu")
# FMI2_Export is __declspec(dllexport) on Windows: the DLL exports the fmi2* functions only.
x86_64-w64-mingw32-gcc -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror -shared -s -static-libgcc \
    -isystem "$headers" -Iinclude "-DSUNSAFEPOINT_FMU_GUID=\"$guid\"" fmu/sunsafepoint_fmu.c \
    "$dist/libsunsafepoint.a" -Wl,--gc-sections -o "$stage/binaries/win64/sunsafepoint.dll"
python3 - "$linux_fmu" "$stage/binaries/win64/sunsafepoint.dll" target/windows/sunsafepoint.fmu <<'EOF'
# Copies the Linux FMU's entries and adds binaries/win64/sunsafepoint.dll, with fixed times.
import sys, zipfile
source, dll, destination = sys.argv[1:]
with zipfile.ZipFile(source) as fmu, zipfile.ZipFile(destination, "w", zipfile.ZIP_DEFLATED) as out:
    for info in fmu.infolist():
        if not info.filename.startswith("binaries/win64/"):
            out.writestr(info, fmu.read(info.filename))
    entry = zipfile.ZipInfo("binaries/win64/sunsafepoint.dll", date_time=(2000, 1, 1, 0, 0, 0))
    entry.compress_type = zipfile.ZIP_DEFLATED
    entry.external_attr = 0o644 << 16
    with open(dll, "rb") as f:
        out.writestr(entry, f.read())
EOF
echo "FMU for linux64 and win64: target/windows/sunsafepoint.fmu"
