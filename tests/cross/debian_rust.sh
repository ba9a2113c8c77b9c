# Sourced by tests/cross/run.sh, benches/cross/run.sh, tests/windows/build.sh and run.sh, and
# .ci/test-all.sh: Debian's packages, among them Debian's Rust toolchain (rustc-web, with the
# standard library's source for -Zbuild-std=core), which the CMake cross builds use for
# targets rustup's toolchain here lacks, and the five processors of the cross test,
# configured through CMake.

# install_missing PACKAGE...: .ci/debian_packages.sh.
source "$(dirname "${BASH_SOURCE[0]}")/../../.ci/debian_packages.sh"

# The packages the processors of tests/cross need (the memo checks on the Cortex-M
# boards link newlib's semihosting C library, libnewlib-arm-none-eabi; the Linux programs
# the cross C libraries, only recommended by the compilers), and the compilers whose macros
# and objects the derivation test (tests/rust_target/run.sh) configures with.
CROSS_PACKAGES=(rustc-web cargo-web rust-web-src gcc-arm-none-eabi libnewlib-arm-none-eabi gcc-powerpc-linux-gnu
    libc6-dev-powerpc-cross gcc-riscv64-linux-gnu libc6-dev-riscv64-cross gcc-sparc64-linux-gnu qemu-user qemu-system-arm
    qemu-system-sparc gcc-aarch64-linux-gnu libc6-dev-arm64-cross gcc-arm-linux-gnueabihf libc6-dev-armhf-cross
    gcc-i686-linux-gnu libc6-dev-i386-cross gcc-powerpc64-linux-gnu gcc-riscv64-unknown-elf gcc-mingw-w64-x86-64
    gcc-mips-linux-gnu gcc-mips64el-linux-gnuabi64 gcc-s390x-linux-gnu)

# The processors, one line each: name, toolchain file, test board (c_tests/boards/; - where
# the toolchain file names the emulator; "link" where none fits: the library is built, its
# objects checked against the C compiler's and linked, nothing run), cargo target directory
# under target/, the Rust target CMake is to derive, and the objdump mnemonics (extended
# regexes) of the square root and the fused multiply-add the update is to use (- where the
# processor has none, or build.rs is not to use it). Two cargo target directories, so that
# two builds can run at once (cargo builds one at a time in each); the M4F and M7 share a
# triple but not codegen flags, so they take one each. The project's own toolchain files are
# in cmake/toolchains/; tests/cross/toolchains/ holds others, written as flight teams write
# theirs.
CROSS_PROCESSORS=(
    "m4f cmake/toolchains/cortex-m4f.cmake mps2-an386 cross-a thumbv7em-none-eabihf - -"
    "m7 cmake/toolchains/cortex-m7.cmake mps2-an500 cross-b thumbv7em-none-eabihf vsqrt\.f64 vfn?m[as]\.f64"
    "ppc cmake/toolchains/powerpc-linux-gnu.cmake - cross-a powerpc-unknown-linux-gnu - \bfn?m(add|sub)\b"
    "leon3 cmake/toolchains/leon3.cmake leon3 cross-b sparc-unknown-none-elf \bfsqrtd\b -"
    "riscv64 cmake/toolchains/riscv64-linux-gnu.cmake - cross-b riscv64gc-unknown-linux-gnu fsqrt\.d fn?m(add|sub)\.d"
    "a64 tests/cross/toolchains/aarch64-linux-gnu.cmake - cross-a aarch64-unknown-linux-gnu - -"
    "armv7 tests/cross/toolchains/armv7-linux-gnueabihf.cmake - cross-b armv7-unknown-linux-gnueabihf vsqrt\.f64 -"
    "r5f tests/cross/toolchains/cortex-r5f.cmake - cross-a armv7r-none-eabihf vsqrt\.f64 -"
    "m33 tests/cross/toolchains/cortex-m33.cmake mps2-an505 cross-b thumbv8m.main-none-eabihf - -"
    "i686 tests/cross/toolchains/i686-linux-gnu.cmake - cross-a i686-unknown-linux-gnu - -"
    "rv32imaf tests/cross/toolchains/rv32imaf.cmake link cross-b riscv32imafc-unknown-none-elf - -"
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
    [ "$board" = - ] || [ "$board" = link ] || board_arg=(-DSUNSAFEPOINT_TEST_BOARD="$board")
    if ! cmake -S . -B "$dir" -DCMAKE_TOOLCHAIN_FILE="$PWD/$toolchain" "${board_arg[@]}" \
        -DCMAKE_BUILD_TYPE=Release -DSUNSAFEPOINT_CARGO=/usr/bin/cargo -DSUNSAFEPOINT_CARGO_TARGET_DIR="$PWD/target/$cargo_dir" \
        "$@" > "$log" 2>&1; then
        cat "$log"
        echo "FAIL $name: cmake -DCMAKE_TOOLCHAIN_FILE=$toolchain does not configure"
        return 1
    fi
}

# cross_library NAME: the path of processor NAME's libsunsafepoint.a, once built.
cross_library() {
    cross_processor "$1"
    echo "target/$cargo_dir/$triple/release/libsunsafepoint.a"
}
