# Sourced by tests/cross/run.sh, benches/cross/run.sh, tests/windows/build.sh and run.sh, and
# .ci/test-all.sh: Debian's packages, among them Debian's Rust toolchain (rustc-web, with the
# standard library's source for -Zbuild-std=core), which the CMake cross builds use for
# targets rustup's toolchain here lacks, and the five processors of the cross test,
# configured through CMake.

# install_missing PACKAGE...: installs those not installed yet (apt-get,
# --no-install-recommends: with recommends, these packages together do not resolve).
install_missing() {
    local missing=() package sudo_if_needed=""
    for package in "$@"; do
        dpkg-query -W -f='${Status}' "$package" 2> /dev/null | grep -q "install ok installed" || missing+=("$package")
    done
    [ ${#missing[@]} -gt 0 ] || return 0
    echo "installing ${missing[*]}"
    if [ "$(id -u)" -ne 0 ]; then sudo_if_needed="sudo"; fi
    $sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    $sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
}

# The packages the five processors of tests/cross need (the memo checks on the Cortex-M
# boards link newlib's semihosting C library, libnewlib-arm-none-eabi; the PowerPC and
# RISC-V programs the cross C libraries, only recommended by the compilers).
CROSS_PACKAGES=(rustc-web cargo-web rust-web-src gcc-arm-none-eabi libnewlib-arm-none-eabi gcc-powerpc-linux-gnu
    libc6-dev-powerpc-cross gcc-riscv64-linux-gnu libc6-dev-riscv64-cross gcc-sparc64-linux-gnu qemu-user qemu-system-arm
    qemu-system-sparc)

# The five processors, one line each: name, toolchain file (cmake/toolchains/NAME.cmake),
# test board (c_tests/boards/; - for a Linux target, whose toolchain file names the
# emulator), cargo target directory under target/, the Rust target CMake is to derive, and
# the objdump mnemonics (extended regexes) of the square root and the fused multiply-add the
# update is to use (- where the processor has none, or build.rs is not to use it). Two cargo
# target directories, so that two builds can run at once (cargo builds one at a time in
# each); the M4F and M7 share a triple but not codegen flags, so they take one each.
CROSS_PROCESSORS=(
    "m4f cortex-m4f mps2-an386 cross-a thumbv7em-none-eabihf - -"
    "m7 cortex-m7 mps2-an500 cross-b thumbv7em-none-eabihf vsqrt\.f64 vfn?m[as]\.f64"
    "ppc powerpc-linux-gnu - cross-a powerpc-unknown-linux-gnu - \bfn?m(add|sub)\b"
    "leon3 leon3 leon3 cross-b sparc-unknown-none-elf \bfsqrtd\b -"
    "riscv64 riscv64-linux-gnu - cross-b riscv64gc-unknown-linux-gnu fsqrt\.d fn?m(add|sub)\.d"
)

# cross_processor NAME: sets toolchain, board, cargo_dir, triple, sqrt_pattern, fma_pattern.
cross_processor() {
    local entry name
    for entry in "${CROSS_PROCESSORS[@]}"; do
        read -r name toolchain board cargo_dir triple sqrt_pattern fma_pattern <<< "$entry"
        [ "$name" != "$1" ] || return 0
    done
    echo "no processor $1" >&2
    return 1
}

# configure_cross NAME BUILD_DIR LOG [CMAKE_ARG...]: configures the project for processor
# NAME as an integrator would: its toolchain file, its test board, Debian's cargo (whose
# rustc has the standard library's source for -Zbuild-std=core), a release build.
configure_cross() {
    local name=$1 dir=$2 log=$3 board_arg=()
    shift 3
    cross_processor "$name"
    [ "$board" = - ] || board_arg=(-DSUNSAFEPOINT_TEST_BOARD="$board")
    if ! cmake -S . -B "$dir" -DCMAKE_TOOLCHAIN_FILE="cmake/toolchains/$toolchain.cmake" "${board_arg[@]}" \
        -DCMAKE_BUILD_TYPE=Release -DSUNSAFEPOINT_CARGO=/usr/bin/cargo -DSUNSAFEPOINT_CARGO_TARGET_DIR="$PWD/target/$cargo_dir" \
        "$@" > "$log" 2>&1; then
        cat "$log"
        echo "FAIL $name: cmake -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/$toolchain.cmake does not configure"
        return 1
    fi
}

# cross_library NAME: the path of processor NAME's libsunsafepoint.a, once built.
cross_library() {
    cross_processor "$1"
    echo "target/$cargo_dir/$triple/release/libsunsafepoint.a"
}
