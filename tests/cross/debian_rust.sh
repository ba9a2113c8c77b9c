# Sourced by tests/cross/run.sh, benches/cross/run.sh and tests/windows/build.sh: Debian's
# packages and Debian's Rust toolchain (rustc-web, with the standard library's source for
# -Zbuild-std=core), which builds the C library for targets rustup's toolchain here lacks.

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

# debian_cargo ARG...: `cargo build --release` of the C library with Debian's cargo and rustc
# (rustup's come first on PATH). Per-target flags go through CARGO_TARGET_<TRIPLE>_RUSTFLAGS
# in the caller's environment (RUSTFLAGS would override them); the caller names the target
# and the target directory.
debian_cargo() {
    env -u RUSTFLAGS -u CARGO_ENCODED_RUSTFLAGS PATH="/usr/bin:$PATH" RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1 \
        CARGO_TARGET_POWERPC_UNKNOWN_LINUX_GNU_LINKER=powerpc-linux-gnu-gcc \
        CARGO_TARGET_RISCV64GC_UNKNOWN_LINUX_GNU_LINKER=riscv64-linux-gnu-gcc \
        CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc \
        /usr/bin/cargo build --release --locked --quiet -p sunsafepoint-capi -Zbuild-std=core "$@"
}

# The packages the five processors of tests/cross need. The static PowerPC and RISC-V
# programs need the cross C libraries (libc6-dev-*-cross, only recommended by the compilers).
CROSS_PACKAGES=(rustc-web cargo-web rust-web-src gcc-arm-none-eabi gcc-powerpc-linux-gnu libc6-dev-powerpc-cross
    gcc-riscv64-linux-gnu libc6-dev-riscv64-cross gcc-sparc64-linux-gnu qemu-user qemu-system-arm qemu-system-sparc)

# build_cross_libraries OUT: the library for the Cortex-M4F, PowerPC, LEON3 and RISC-V, in
# target/cross, each archive copied to OUT/{m4f,ppc,leon3,riscv64}/ (the Cortex-M7 build
# shares the M4F's triple and output path, so callers build it after this and copy it at
# once). The build log is OUT/cargo.log; a failure prints it and returns non-zero.
build_cross_libraries() {
    local out=$1 pair
    mkdir -p "$out"
    echo "building the cross libraries ($(/usr/bin/rustc --version))"
    # Bare-metal targets have no dynamic linking: rustc drops the cdylib there, with a warning.
    if ! CARGO_TARGET_SPARC_UNKNOWN_NONE_ELF_RUSTFLAGS="-C target-cpu=leon3" debian_cargo --target-dir target/cross \
        --target thumbv7em-none-eabihf --target powerpc-unknown-linux-gnu \
        --target sparc-unknown-none-elf --target riscv64gc-unknown-linux-gnu > "$out/cargo.log" 2>&1; then
        cat "$out/cargo.log"
        echo "FAIL: the cross builds failed"
        return 1
    fi
    for pair in m4f:thumbv7em-none-eabihf ppc:powerpc-unknown-linux-gnu leon3:sparc-unknown-none-elf \
        riscv64:riscv64gc-unknown-linux-gnu; do
        mkdir -p "$out/${pair%%:*}"
        cp "target/cross/${pair#*:}/release/libsunsafepoint.a" "$out/${pair%%:*}/"
    done
}

# build_m7_library OUT [LOG]: the Cortex-M7 library (double-precision FPU), copied to OUT/m7/.
# (rustc warns that fp64 is not a known feature of the target, and passes it to LLVM.)
build_m7_library() {
    local out=$1 log=${2:-$1/cargo-m7.log}
    if ! CARGO_TARGET_THUMBV7EM_NONE_EABIHF_RUSTFLAGS="-C target-cpu=cortex-m7 -C target-feature=+fp64" \
        debian_cargo --target-dir target/cross --target thumbv7em-none-eabihf > "$log" 2>&1; then
        cat "$log"
        echo "FAIL: the Cortex-M7 build failed"
        return 1
    fi
    mkdir -p "$out/m7"
    cp target/cross/thumbv7em-none-eabihf/release/libsunsafepoint.a "$out/m7/"
}
