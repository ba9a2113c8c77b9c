#!/usr/bin/env bash
# Cost and size of one update on five processors, sunsafepoint against the plain C
# transcription of the memo (tests/support/c/memo_transcription.h), measured under QEMU.
# A benchmark, not a test: bash benches/cross/run.sh [INPUTS]   (INPUTS per branch, 16)
#
#   m4f      thumbv7em-none-eabihf                 Cortex-M4F   qemu-system-arm -M mps2-an386
#   m7       thumbv7em-none-eabihf, cortex-m7+fp64 Cortex-M7    qemu-system-arm -M mps2-an500
#   ppc      powerpc-unknown-linux-gnu             PowerPC 32   qemu-ppc (static)
#   leon3    sparc-unknown-none-elf, leon3         LEON3        qemu-system-sparc -M leon3_generic
#   riscv64  riscv64gc-unknown-linux-gnu           RV64GC       qemu-riscv64 (static)
#
# The libraries are built as tests/cross/run.sh builds them: CMake with each processor's
# toolchain file (cmake/toolchains/), the same build and cargo target directories, so one
# build serves both. benches/cross/bench.c is linked twice per target with the cross test's
# platform layer and start code (c_tests/cross; on the Cortex-M the bare-metal example's,
# on the LEON3 the test board's, c_tests/boards/leon3): with the library (-DBENCH_OURS, -nostdlib on bare metal) and with
# the transcription (-DBENCH_PORT, the target's libm: newlib nano on ARM, glibc static on
# PowerPC and RISC-V), both compiled with the same flags (-O2 -ffp-contract=off). Each image
# runs once under QEMU with -singlestep -d exec,nochain -D LOG (one log line per executed
# instruction); count_instructions.py counts each update between the two marker functions.
# The same run prints the stack bytes each update wrote (painting). The libraries' .text
# comes from the link map (tests/cross/library_text.py), the port's from port_text.py.
# Results in target/cross/bench/; the tables on standard output.
set -euo pipefail
cd "$(dirname "$0")/../.."
start=$SECONDS
inputs=${1:-16}
out=target/cross/bench

# ---- Libraries (as tests/cross/run.sh builds them; the port needs newlib's libm) ----------
source tests/cross/debian_rust.sh
install_missing "${CROSS_PACKAGES[@]}"
for name in m4f m7 ppc leon3 riscv64; do
    mkdir -p "$out/$name"
    configure_cross "$name" "build/cross/$name" "$out/$name/configure.log"
    if ! cmake --build "build/cross/$name" -j2 --target sunsafepoint_cargo_build > "$out/$name/build.log" 2>&1; then
        cat "$out/$name/build.log"
        echo "FAIL $name: the library does not build"
        exit 1
    fi
    cp "$(cross_library "$name")" "$out/$name/"
done
build_done=$SECONDS

# ---- Inputs: the first INPUTS of each branch of the x86-64 benchmarks, drawn on the host ----
gcc -std=c99 -O2 -Ibenches/c -Iinclude benches/cross/make_inputs.c -lm -o "$out/make_inputs"
"$out/make_inputs" "$inputs" > "$out/inputs.h"

# ---- Images --------------------------------------------------------------------------------
cflags=(-std=c99 -O2 -Wall -Wextra -Werror -ffp-contract=off -Iinclude -Ibenches/c -Ic_tests/cross -I"$out"
    -ffunction-sections -fdata-sections)
bare=(-fno-unwind-tables -fno-asynchronous-unwind-tables -Wl,--gc-sections -Wl,--no-warn-execstack
    -Wl,--build-id=none)
cortex_m=(-mthumb -mfloat-abi=hard c_tests/cross/cortex_m.c examples/bare-metal/startup.c -T examples/bare-metal/link.ld
    "${bare[@]}")
m4f=(-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 "${cortex_m[@]}")
m7=(-mcpu=cortex-m7 -mfpu=fpv5-d16 "${cortex_m[@]}")
leon3=(-m32 -mcpu=leon3 -fno-pie -no-pie -static -Ic_tests/boards/leon3 -T c_tests/boards/leon3/leon3.ld c_tests/cross/leon3.c
    c_tests/boards/leon3/start.c "${bare[@]}")
hosted=(-static -Wl,--gc-sections c_tests/cross/hosted.c)
# newlib nano's libm (and the libc members it needs) for the port on the Cortex-M; no start files.
newlib=(--specs=nano.specs -nostartfiles)

# image NAME IMPL COMPILER FLAGS... : links $out/NAME/IMPL.elf (IMPL ours or port) with its map.
image() {
    local name=$1 impl=$2 compiler=$3
    shift 3
    local extra=()
    if [ "$impl" = ours ]; then extra=("$out/$name/libsunsafepoint.a"); else extra=(-lm); fi
    "$compiler" "${cflags[@]}" "-DBENCH_${impl^^}" benches/cross/bench.c "$@" "-Wl,-Map=$out/$name/$impl.map" \
        -o "$out/$name/$impl.elf" "${extra[@]}" > "$out/$name/$impl.link.txt" 2>&1
}

# run NAME IMPL NM EMULATOR... : runs the image under EMULATOR with the exec log (the program's
# output, on semihosting QEMU's standard error, and QEMU's messages go to IMPL.out), counts.
run() {
    local name=$1 impl=$2 nm=$3
    shift 3
    local log="$out/$name/$impl.log" t=$SECONDS
    rm -f "$log"
    timeout 900 "$@" -singlestep -d exec,nochain -D "$log" ${kernel:+-kernel} "$out/$name/$impl.elf" \
        > "$out/$name/$impl.out" 2>&1 || true
    python3 benches/cross/count_instructions.py "$out/$name/$impl.elf" "$nm" "$log" "$out/$name/$impl.profile" \
        > "$out/$name/$impl.counts"
    rm -f "$log"
    if ! grep -q "^checksum .* ok$" "$out/$name/$impl.out" ||
        [ "$(wc -l < "$out/$name/$impl.counts")" -ne $((5 * inputs)) ]; then
        echo "FAIL $name $impl: the run did not complete ($(tail -n 1 "$out/$name/$impl.out"))"
        return 1
    fi
    echo "  $name $impl: $(($(wc -l < "$out/$name/$impl.counts"))) updates counted [$((SECONDS - t)) s]"
}

system_arm=(-nographic -monitor none -serial null -semihosting-config enable=on,target=native)
failed=0
echo "running the images under QEMU, $inputs inputs per branch"

# Cortex-M4F and Cortex-M7
for cpu in m4f m7; do
    if [ $cpu = m4f ]; then flags=("${m4f[@]}"); machine=mps2-an386; else flags=("${m7[@]}"); machine=mps2-an500; fi
    image $cpu ours arm-none-eabi-gcc "${flags[@]}" -nostdlib || { echo "FAIL $cpu ours: link"; failed=1; }
    image $cpu port arm-none-eabi-gcc "${flags[@]}" "${newlib[@]}" || { echo "FAIL $cpu port: link"; failed=1; }
    for impl in ours port; do
        kernel=1 run $cpu $impl arm-none-eabi-nm qemu-system-arm -M $machine "${system_arm[@]}" || failed=1
    done
done

# PowerPC: glibc's libm executes ISA 3.0's mffsl/mffscrn(i), which processors before ISA 3.0
# execute as mffs and qemu-ppc 7.2 rejects (SIGILL): ppc_mffs.py rewrites them as mffs.
image ppc ours powerpc-linux-gnu-gcc "${hosted[@]}" || { echo "FAIL ppc ours: link"; failed=1; }
if image ppc port powerpc-linux-gnu-gcc "${hosted[@]}"; then
    echo "  ppc port: $(python3 benches/cross/ppc_mffs.py "$out/ppc/port.elf") ISA 3.0 mffs forms rewritten as mffs"
else
    echo "FAIL ppc port: link"
    failed=1
fi
for impl in ours port; do kernel="" run ppc $impl powerpc-linux-gnu-nm qemu-ppc || failed=1; done

# LEON3: no C library for 32-bit SPARC here, so no libm: the port is not measurable.
image leon3 ours sparc64-linux-gnu-gcc "${leon3[@]}" -nostdlib -ffreestanding || { echo "FAIL leon3 ours: link"; failed=1; }
kernel=1 run leon3 ours sparc64-linux-gnu-nm qemu-system-sparc -M leon3_generic -nographic -monitor none || failed=1

# RISC-V
image riscv64 ours riscv64-linux-gnu-gcc "${hosted[@]}" || { echo "FAIL riscv64 ours: link"; failed=1; }
image riscv64 port riscv64-linux-gnu-gcc "${hosted[@]}" || { echo "FAIL riscv64 port: link"; failed=1; }
for impl in ours port; do kernel="" run riscv64 $impl riscv64-linux-gnu-nm qemu-riscv64 || failed=1; done

# ---- Tables ----------------------------------------------------------------------------------
for name in m4f m7 ppc leon3 riscv64; do
    python3 tests/cross/library_text.py "$out/$name/ours.map" "$out/$name/libsunsafepoint.a" > "$out/$name/ours.text" 2>&1 || true
    if [ -f "$out/$name/port.map" ]; then
        case $name in m4f | m7) bm=--bare-metal ;; *) bm="" ;; esac
        python3 benches/cross/port_text.py "$out/$name/port.map" $bm > "$out/$name/port.text" 2>&1 || true
    fi
done
python3 benches/cross/report.py "$out" "$inputs"
echo "cross benchmark: builds $((build_done - start)) s, total $((SECONDS - start)) s"
exit $failed
