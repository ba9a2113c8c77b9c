#!/usr/bin/env bash
# run.sh NAME TOOLCHAIN_FILE OTHER_TOOLCHAIN_FILE RUNNER...: the integrator example under a
# toolchain file, checked against the host's build bit for bit.
#   1. the host's programs (the reference bit patterns);
#   2. the mission under TOOLCHAIN_FILE taking the library by add_subdirectory from both apps;
#   3. the library configured alone under TOOLCHAIN_FILE, `cmake --install`ed, and the mission
#      taking it by find_package;
#   4. a consumer of that install under OTHER_TOOLCHAIN_FILE (another processor or ABI, such
#      as another 32-bit one), which find_package must refuse.
# Each program runs as RUNNER... PROGRAM (for example `qemu-ppc -L /usr/powerpc-linux-gnu`, or
# `qemu-system-arm -M mps2-an386 -nographic -monitor none -serial null
# -semihosting-config enable=on,target=native -kernel`). Work in target/integrator/NAME;
# the cross cargo builds go to SUNSAFEPOINT_CARGO_TARGET_DIR (default: there too), the host's
# to CARGO_TARGET_DIR (default: target). Cargo comes from SUNSAFEPOINT_CARGO as in any build.
set -euo pipefail
cd "$(dirname "$0")/../.."
name=$1 toolchain=$(realpath "$2") other_toolchain=$(realpath "$3")
shift 3
runner=("$@")
work="$PWD/target/integrator/$name"
cross_cargo_dir="${SUNSAFEPOINT_CARGO_TARGET_DIR:-$work/cargo}"
host_cargo_dir="${CARGO_TARGET_DIR:-$PWD/target}"
mkdir -p "$work"

# Ninja where it is installed, else CMake's default generator.
generator=()
if command -v ninja > /dev/null; then generator=(-G Ninja); fi

bits_of() { grep '^sigma_BR bits = ' "$1" | tr -d '\r'; }
configure() { cmake -S examples/integrator "${generator[@]}" "$@" > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; return 1; }; }

SUNSAFEPOINT_CARGO= configure -B "$work/host" -DSUNSAFEPOINT_CARGO_TARGET_DIR="$host_cargo_dir"
cmake --build "$work/host" -j2 > "$work/host-build.log" 2>&1 || { cat "$work/host-build.log"; exit 1; }
"$work/host/app_a/app_a" > "$work/host.txt"
want=$(bits_of "$work/host.txt")
echo "host:                 $want"

failed=0
check_apps() { # BUILD_DIR LABEL
    local app program got
    for app in app_a app_b; do
        program="$1/$app/$app"
        [ -e "$program" ] || program="$program.exe"
        timeout 120 "${runner[@]}" "$program" > "$1/$app.txt" 2>&1 || true
        got=$(bits_of "$1/$app.txt" || true)
        if [ "$got" = "$want" ]; then
            printf 'PASS %-20s %s %s\n' "$2" "$app" "$got"
        else
            printf 'FAIL %-20s %s, output:\n' "$2" "$app"
            sed 's/^/    /' "$1/$app.txt"
            failed=1
        fi
    done
}

configure -B "$work/add_subdirectory" -DCMAKE_TOOLCHAIN_FILE="$toolchain" \
    -DINTEGRATOR_SUNSAFEPOINT=add_subdirectory -DSUNSAFEPOINT_CARGO_TARGET_DIR="$cross_cargo_dir"
grep 'sunsafepoint: Rust target' "$work/configure.log" | sed 's/^-- /    /'
cmake --build "$work/add_subdirectory" -j2 > "$work/add_subdirectory.log" 2>&1 || { cat "$work/add_subdirectory.log"; exit 1; }
check_apps "$work/add_subdirectory" add_subdirectory

cmake -S . -B "$work/library" "${generator[@]}" -DCMAKE_TOOLCHAIN_FILE="$toolchain" -DBUILD_TESTING=OFF \
    -DSUNSAFEPOINT_CARGO_TARGET_DIR="$cross_cargo_dir" > "$work/library.log" 2>&1 || { cat "$work/library.log"; exit 1; }
cmake --build "$work/library" -j2 >> "$work/library.log" 2>&1 || { cat "$work/library.log"; exit 1; }
rm -rf "$work/prefix"
cmake --install "$work/library" --prefix "$work/prefix" >> "$work/library.log"
configure -B "$work/find_package" -DCMAKE_TOOLCHAIN_FILE="$toolchain" \
    -DINTEGRATOR_SUNSAFEPOINT=find_package -DCMAKE_PREFIX_PATH="$work/prefix"
cmake --build "$work/find_package" -j2 > "$work/find_package.log" 2>&1 || { cat "$work/find_package.log"; exit 1; }
check_apps "$work/find_package" find_package

# A consumer for another processor must not find the install.
rm -rf "$work/refused"
if cmake -S examples/integrator -B "$work/refused" -DCMAKE_TOOLCHAIN_FILE="$other_toolchain" \
    -DINTEGRATOR_SUNSAFEPOINT=find_package -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/refused.log" 2>&1; then
    echo "FAIL find_package of the $name install under $other_toolchain: accepted"
    failed=1
elif tr -s ' \n' ' ' < "$work/refused.log" | grep -q "was built for the Rust target"; then
    printf 'PASS %-20s under %s\n' "find_package refused" "$(basename "$other_toolchain")"
    tr -s ' \n' ' ' < "$work/refused.log" | grep -o "was built for the Rust target.*toolchain file" | sed 's/^/    /'
else
    echo "FAIL find_package of the $name install under $other_toolchain: refused for another reason:"
    sed 's/^/    /' "$work/refused.log"
    failed=1
fi
exit $failed
