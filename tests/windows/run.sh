#!/usr/bin/env bash
# The Windows x86-64 C library and the FMUs' Windows binaries, under Wine, checked against the
# Linux x86-64 host.
#
# Usage: bash tests/windows/run.sh
#   SUNSAFEPOINT_FMU_BUILD_DIR  CMake build holding sunsafepoint.fmu and sunsafepoint-fmi3.fmu
#                               (default build/test; if the variable is set, the FMUs must be
#                               there, else their part is skipped when there are none)
#
# 1. tests/windows/build.sh builds the Windows library with CMake under
#    cmake/toolchains/x86_64-w64-mingw32.cmake (target/windows/dist/: sunsafepoint.dll, its
#    import libraries libsunsafepoint.dll.a and sunsafepoint.dll.lib, libsunsafepoint.a); in
#    the test command cargo finds it current, built by the FMUs' Windows half.
# 2. The cross test program (c_tests/cross/check.c and stack.c with c_tests/cross/hosted.c: the
#    policy checks and 50,000 hashed cases) is linked with x86_64-w64-mingw32-gcc twice, against
#    the static library and through the DLL's import library, run by wine64, and its output (CR
#    LF line ends stripped) compared line for line with the same program on the host, against
#    the host's `cargo build --release` library: every bit must be the same. The memo's checks
#    (c_tests/memo/check1..7, both wirings) run under wine64 against the static library.
# 3. The DLL must export exactly the functions the header declares (as c_tests/abi/exports.cmake
#    checks for the Linux shared library) and import nothing but KERNEL32.dll and msvcrt.dll;
#    the import library sunsafepoint.dll.lib must give a program the same imports as libsunsafepoint.dll.a.
# 4. c_tests/windows/fmu_master.c, built for Windows (LoadLibrary) and for Linux (dlopen), runs
#    each FMU's Windows and Linux binaries (built by the CMake targets sunsafepoint_fmu and
#    sunsafepoint_fmu3: binaries/win64 and linux64, x86_64-windows and x86_64-linux) through the
#    memo's checks: the same bits on both platforms, and in both standards. Each DLL must export
#    its standard's functions only and import nothing but KERNEL32.dll and msvcrt.dll; where a
#    Python has fmpy (.venv first), fmpy.validation must pass both FMUs for both platforms.
# Wine runs in a prefix of its own, target/windows/wineprefix (WINEDEBUG=-all). Installs
# missing Debian packages (apt-get, --no-install-recommends). Outputs go to target/; the
# source tree and Cargo.lock must be left as they were.
set -euo pipefail
cd "$(dirname "$0")/../.."
start=$SECONDS
out=target/windows/test
dist=target/windows/dist
lock_before=$(git hash-object Cargo.lock 2> /dev/null || true)
status_before=$(git status --porcelain 2> /dev/null || true)
failed=0
fail() {
    failed=1
    echo "FAIL $*"
}

# ---- Packages (the build's own in build.sh) ------------------------------------------------
source tests/cross/debian_rust.sh
install_missing wine64
wine=$(command -v wine64 || echo /usr/lib/wine/wine64)
wineserver=$(command -v wineserver || echo /usr/lib/wine/wineserver)

# ---- Builds -------------------------------------------------------------------------------
fmu_dir=${SUNSAFEPOINT_FMU_BUILD_DIR:-build/test}
fmus=""
if [ -f "$fmu_dir/sunsafepoint.fmu" ] && [ -f "$fmu_dir/sunsafepoint-fmi3.fmu" ]; then
    fmus="$fmu_dir/sunsafepoint.fmu $fmu_dir/sunsafepoint-fmi3.fmu"
elif [ -n "${SUNSAFEPOINT_FMU_BUILD_DIR:-}" ]; then
    fail "no sunsafepoint.fmu and sunsafepoint-fmi3.fmu in $fmu_dir (build the CMake targets sunsafepoint_fmu and sunsafepoint_fmu3 there)"
else
    echo "SKIP the FMUs' Windows binaries: no $fmu_dir/sunsafepoint.fmu (build the CMake targets sunsafepoint_fmu and sunsafepoint_fmu3)"
fi
bash tests/windows/build.sh

echo "building the host library (cargo build --release -p sunsafepoint-capi)"
cargo build --release --locked --quiet -p sunsafepoint-capi
build_done=$SECONDS

cflags=(-std=c99 -O2 -Wall -Wextra -Werror -ffp-contract=off -Iinclude)
src=(c_tests/cross/check.c c_tests/cross/stack.c c_tests/cross/hosted.c)
rm -rf "$out"
mkdir -p "$out/host" "$out/static" "$out/dll" "$out/lib" "$out/fmu"
gcc "${cflags[@]}" "${src[@]}" target/release/libsunsafepoint.a -o "$out/host/cross_check"
# The painted stack lines (c_tests/cross/stack.c) are each processor's own: left out.
"$out/host/cross_check" > "$out/host/raw.txt" || fail "the host program failed"
grep -v '^stack ' "$out/host/raw.txt" > "$out/host/out.txt"
host_cases=$(grep -c '^[0-9]' "$out/host/out.txt" || true)

mingw() { x86_64-w64-mingw32-gcc "${cflags[@]}" -static-libgcc "$@"; }
mingw "${src[@]}" "$dist/libsunsafepoint.a" -Wl,--gc-sections -o "$out/static/cross_check.exe"
mingw "${src[@]}" "$dist/libsunsafepoint.dll.a" -o "$out/dll/cross_check.exe"
mingw "${src[@]}" "$dist/sunsafepoint.dll.lib" -o "$out/lib/cross_check.exe"
cp "$dist/sunsafepoint.dll" "$out/dll/"

# dll_exports FILE, dll_imports FILE: the export table's names, the imported DLLs, one a line.
dll_exports() {
    x86_64-w64-mingw32-objdump -p "$1" | awk '/^\[Ordinal\/Name Pointer\] Table/ { on = 1; next }
        on && NF == 0 { on = 0 } on { print $NF }'
}
dll_imports() { x86_64-w64-mingw32-objdump -p "$1" | sed -n 's/^\tDLL Name: //p'; }
# imported_functions FILE DLL: the functions FILE imports from DLL, on one line.
imported_functions() {
    x86_64-w64-mingw32-objdump -p "$1" | awk -v dll="$2" '/^\tDLL Name: / { on = ($3 == dll); next }
        on && NF == 0 { on = 0 } on && $1 ~ /^[0-9a-f]+$/ && NF >= 3 { print $NF }' | sort | tr '\n' ' '
}

# ---- Exports and imports ------------------------------------------------------------------
declared=$(grep -E '^([A-Za-z_][A-Za-z0-9_]* )+\*?SunSafePoint_[A-Za-z0-9_]*\(' include/sunsafepoint.h |
    grep -oE 'SunSafePoint_[A-Za-z0-9_]*\(' | tr -d '(' | sort)
exported=$(dll_exports "$dist/sunsafepoint.dll" | sort)
if [ -n "$declared" ] && [ "$exported" = "$declared" ]; then
    echo "PASS sunsafepoint.dll exports exactly the header's functions: $(echo $exported)"
else
    fail "sunsafepoint.dll exports $(echo $exported); the header declares $(echo $declared)"
fi
# system_only FILE [ALSO]: FILE imports only the system's DLLs (and ALSO).
system_only() {
    local file=$1 also=${2:-} dll ok=1
    for dll in $(dll_imports "$file"); do
        case "$dll" in KERNEL32.dll | msvcrt.dll | "$also") ;; *) ok=0 ;; esac
    done
    if [ $ok -eq 1 ]; then
        echo "PASS $file imports $(dll_imports "$file" | tr '\n' ' ')"
    else
        fail "$file imports $(dll_imports "$file" | tr '\n' ' ')(only KERNEL32.dll, msvcrt.dll ${also:+and $also} allowed)"
    fi
}
system_only "$dist/sunsafepoint.dll"
echo "    from KERNEL32.dll: $(imported_functions "$dist/sunsafepoint.dll" KERNEL32.dll)"
echo "    from msvcrt.dll: $(imported_functions "$dist/sunsafepoint.dll" msvcrt.dll)"
system_only "$out/static/cross_check.exe"
system_only "$out/dll/cross_check.exe" sunsafepoint.dll
if [ "$(imported_functions "$out/lib/cross_check.exe" sunsafepoint.dll)" = \
    "$(imported_functions "$out/dll/cross_check.exe" sunsafepoint.dll)" ] &&
    grep -qx sunsafepoint.dll <<< "$(dll_imports "$out/lib/cross_check.exe")"; then
    echo "PASS sunsafepoint.dll.lib links like libsunsafepoint.dll.a: $(imported_functions "$out/lib/cross_check.exe" sunsafepoint.dll)"
else
    fail "a program linked with sunsafepoint.dll.lib imports other functions than one linked with libsunsafepoint.dll.a"
fi
echo "    sunsafepoint.dll: $(stat -c %s "$dist/sunsafepoint.dll") bytes"

# ---- Wine ---------------------------------------------------------------------------------
export WINEPREFIX="$PWD/target/windows/wineprefix" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
unset DISPLAY WAYLAND_DISPLAY
t=$SECONDS
if [ ! -f "$WINEPREFIX/system.reg" ]; then
    mkdir -p "$WINEPREFIX"
    "$wine" wineboot --init > "$out/wineboot.txt" 2>&1 || true
    "$wineserver" -w
    echo "    Wine prefix created (first start) in $((SECONDS - t)) s: $WINEPREFIX"
fi

# run_case NAME WHAT: runs NAME/cross_check.exe under Wine and compares with the host.
run_case() {
    local name=$1 what=$2 t=$SECONDS line
    (cd "$out/$name" && timeout 300 "$wine" cross_check.exe > raw.txt 2> run.txt) || true
    tr -d '\r' < "$out/$name/raw.txt" | grep -v '^stack ' > "$out/$name/out.txt"
    if [ "$host_cases" -gt 0 ] && cmp -s "$out/$name/out.txt" "$out/host/out.txt"; then
        printf 'PASS x86_64-pc-windows-gnu %-38s %s cases bit-identical to x86-64 Linux [%d s]\n' \
            "$what" "$host_cases" $((SECONDS - t))
    else
        fail "$(printf 'x86_64-pc-windows-gnu %-38s output differs from x86-64 Linux [%d s]' "$what" $((SECONDS - t)))"
        line=$(diff "$out/$name/out.txt" "$out/host/out.txt" | head -3 | sed 's/^/    /' || true)
        echo "$line"
        tail -n 3 "$out/$name/run.txt" | sed 's/^/    wine: /'
    fi
}
run_case static "static (libsunsafepoint.a), wine64"
run_case dll "DLL (libsunsafepoint.dll.a), wine64"

# The memo's checks, the programs CTest runs on every other target, each through both wirings.
t=$SECONDS
passed=0
mkdir -p "$out/memo"
for source in c_tests/memo/check[1-7]_*.c; do
    check=$(basename "$source" .c)
    mingw -Wpedantic "$source" "$dist/libsunsafepoint.a" -o "$out/memo/$check.exe"
    for wiring in imu nav; do
        if (cd "$out/memo" && timeout 60 "$wine" "$check.exe" "$wiring" > "$check.$wiring.txt" 2>&1); then
            passed=$((passed + 1))
        else
            fail "x86_64-pc-windows-gnu memo check $check ($wiring) failed under wine64 ($out/memo/$check.$wiring.txt)"
        fi
    done
done
[ "$passed" -ne 14 ] || printf 'PASS x86_64-pc-windows-gnu %-38s memo checks 14/14 passed (c_tests/memo) [%d s]\n' \
    "static (libsunsafepoint.a), wine64" $((SECONDS - t))

# ---- The FMUs -----------------------------------------------------------------------------
if [ -n "$fmus" ]; then
    t=$SECONDS
    headers=${SUNSAFEPOINT_FMI2_INCLUDE_DIR:-}
    if [ -z "$headers" ]; then
        for python in .venv/bin/python3 python3; do
            headers=$("$python" -c "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))" \
                2> /dev/null) && break
        done
    fi
    master_flags=(-std=c99 -O2 -Wall -Wextra -Wpedantic -Werror -isystem "$headers" c_tests/windows/fmu_master.c)
    gcc "${master_flags[@]}" -ldl -o "$out/fmu/fmu_master"
    x86_64-w64-mingw32-gcc "${master_flags[@]}" -static-libgcc -o "$out/fmu/fmu_master.exe"
    for fmu in $fmus; do
        # This FMU's FMI version, its two platform folders and its GUID; its binaries go to
        # $out/fmu/<version>-sunsafepoint.{so,dll}.
        read -r version linux windows token < <(python3 - "$fmu" "$out/fmu" <<'EOF'
import re, sys, zipfile
fmu = zipfile.ZipFile(sys.argv[1])
names = fmu.namelist()
text = fmu.read("modelDescription.xml").decode()
version = re.search(r'fmiVersion="([23])', text).group(1)
linux, windows = {"2": ("linux64", "win64"), "3": ("x86_64-linux", "x86_64-windows")}[version]
for folder, suffix in ((linux, "so"), (windows, "dll")):
    name = "binaries/%s/sunsafepoint.%s" % (folder, suffix)
    if name in names:
        with open("%s/%s-sunsafepoint.%s" % (sys.argv[2], version, suffix), "wb") as f:
            f.write(fmu.read(name))
token = re.search(r'\b(?:guid|instantiationToken)="([^"]+)"', text).group(1)
print(version, linux, windows, token)
EOF
        )
        name=$(basename "$fmu")
        dll=$out/fmu/$version-sunsafepoint.dll
        if [ ! -f "$dll" ] || [ ! -f "$out/fmu/$version-sunsafepoint.so" ]; then
            fail "$name holds no binaries/$windows/sunsafepoint.dll beside binaries/$linux (was x86_64-w64-mingw32-gcc found at configure?)"
            continue
        fi
        "$out/fmu/fmu_master" "$version" "$out/fmu/$version-sunsafepoint.so" "$token" > "$out/fmu/$version-linux.txt" \
            2> "$out/fmu/$version-linux.log" || true
        (cd "$out/fmu" && timeout 120 "$wine" fmu_master.exe "$version" "$version-sunsafepoint.dll" "$token" \
            > "$version-windows.raw" 2> "$version-windows.log") || true
        tr -d '\r' < "$out/fmu/$version-windows.raw" > "$out/fmu/$version-windows.txt"
        points=$(grep -c '^memo check' "$out/fmu/$version-linux.txt" || true)
        if grep -q 'every call returned as documented' "$out/fmu/$version-linux.txt" &&
            cmp -s "$out/fmu/$version-windows.txt" "$out/fmu/$version-linux.txt"; then
            echo "PASS $name binaries/$windows (wine64) and binaries/$linux: $points points of the memo checks, outputs read before and after each step, bit-identical"
        else
            fail "$name binaries/$windows and binaries/$linux differ, or a call failed:"
            diff "$out/fmu/$version-windows.txt" "$out/fmu/$version-linux.txt" | head -4 | sed 's/^/    /' || true
            tail -n 3 "$out/fmu/$version-windows.log" "$out/fmu/$version-linux.log" | sed 's/^/    /'
        fi
        fmu_exports=$(dll_exports "$dll")
        if [ -n "$fmu_exports" ] && ! grep -qv "^fmi$version" <<< "$fmu_exports"; then
            echo "PASS binaries/$windows/sunsafepoint.dll exports $(echo "$fmu_exports" | wc -l) fmi$version* functions and nothing else ($(stat -c %s "$dll") bytes)"
        else
            fail "binaries/$windows/sunsafepoint.dll exports other symbols than fmi$version*: $(echo "$fmu_exports" | grep -v "^fmi$version" | tr '\n' ' ')"
        fi
        system_only "$dll"
    done
    if [ -f "$out/fmu/2-linux.txt" ] && [ -f "$out/fmu/3-linux.txt" ] &&
        cmp -s <(cut -d' ' -f2- "$out/fmu/2-linux.txt") <(cut -d' ' -f2- "$out/fmu/3-linux.txt"); then
        echo "PASS the FMI 2.0 and FMI 3.0 binaries give the same statuses and bits [$((SECONDS - t)) s]"
    else
        fail "the FMI 2.0 and FMI 3.0 binaries differ"
    fi
    for python in .venv/bin/python3 python3; do
        if "$python" -c "import fmpy" 2> /dev/null; then
            for fmu in $fmus; do
                if report=$("$python" -c 'import sys, fmpy
from fmpy.validation import validate_fmu
problems, platforms = validate_fmu(sys.argv[1]), fmpy.supported_platforms(sys.argv[1])
print("problems %s, platforms %s" % (problems, " ".join(platforms)))
sys.exit(0 if not problems and {"linux64", "win64"} <= set(platforms) else 1)' "$fmu"); then
                    echo "PASS fmpy.validation.validate_fmu($fmu): $report"
                else
                    fail "fmpy.validation.validate_fmu($fmu): $report"
                fi
            done
            break
        fi
    done
fi
"$wineserver" -k 2> /dev/null || true

# ---- The tree -----------------------------------------------------------------------------
if [ -n "$lock_before" ] && [ "$(git hash-object Cargo.lock)" != "$lock_before" ]; then
    fail "the builds changed Cargo.lock"
fi
if [ "$(git status --porcelain 2> /dev/null || true)" != "$status_before" ]; then
    fail "the builds changed the source tree (git status)"
fi
echo "Windows test: builds $((build_done - start)) s, total $((SECONDS - start)) s"
exit $failed
