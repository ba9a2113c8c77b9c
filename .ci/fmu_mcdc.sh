#!/usr/bin/env bash
# MC/DC of the C the FMUs are made of (every .c and .h under fmu/), by the tests that already
# drive the FMUs: tests/python/test_fmu.py through FMPy (FMI 2.0 and 3.0) and
# c_tests/windows/fmu_master.c (the master of the Windows stage, here against each FMU's
# Linux binary).
#
# Usage: bash .ci/fmu_mcdc.sh        (after `bash .ci/test-all.sh` set up .venv: FMPy, cmake)
#
# The FMU targets are built by the project's CMake (whatever sources fmu/CMakeLists.txt
# compiles into them) with Debian's clang-22 and -fprofile-instr-generate -fcoverage-mapping
# -fcoverage-mcdc, in build/fmu-mcdc; the tests run on those FMUs with LLVM_PROFILE_FILE set,
# and llvm-cov-22 reports per file (`report --show-mcdc-summary --show-branch-summary`,
# build/fmu-mcdc/report.txt) and lists every condition's independence pair and every branch's
# counts (`show --show-mcdc --show-branches=count`, build/fmu-mcdc/mcdc.txt). The run fails
# unless every MC/DC condition and every branch outcome is covered or a justified exception
# of docs/verification.md (.ci/fmu_mcdc.py), when a .c under fmu/ is compiled into no
# FMU, and when a test fails on the instrumented FMUs (coverage counts from passing tests). Installs clang-22, its profile runtime (libclang-rt-22-dev) and llvm-22 if missing.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$PWD/build/fmu-mcdc
profiles=$build/profraw

source .ci/debian_packages.sh
install_missing clang-22 libclang-rt-22-dev llvm-22
[ -x .venv/bin/python ] || { echo "no .venv: run bash .ci/test-all.sh (its setup) first" >&2; exit 1; }
export PATH="$PWD/.venv/bin:$PATH"
headers=$(python -c "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))")

mkdir -p "$build"
instrument="-fprofile-instr-generate -fcoverage-mapping -fcoverage-mcdc"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF -DCMAKE_C_COMPILER=clang-22 \
    -DCMAKE_C_FLAGS="$instrument" -DCMAKE_MODULE_LINKER_FLAGS="-fprofile-instr-generate" \
    -DSUNSAFEPOINT_FMI2_INCLUDE_DIR="$headers" ${CARGO_TARGET_DIR:+-DSUNSAFEPOINT_CARGO_TARGET_DIR="$CARGO_TARGET_DIR"} \
    > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j2 --target sunsafepoint_fmu sunsafepoint_fmu3 > "$build/build.log" 2>&1 ||
    { cat "$build/build.log"; exit 1; }
binaries=()
mapfile -t binaries < <(find "$build/fmu" -path '*/binaries/*' -name '*.so' | sort)
[ ${#binaries[@]} -gt 0 ] || { echo "no FMU binary under $build/fmu" >&2; exit 1; }

rm -rf "$profiles"
mkdir -p "$profiles"
export LLVM_PROFILE_FILE="$profiles/%m-%p.profraw"
# Coverage counts only from tests that pass: a test that fails on the instrumented FMUs
# fails the gate.
tests_failed=0
if ! SUNSAFEPOINT_FMU_BUILD_DIR="$build" python -m pytest -q -p no:cacheprovider tests/python/test_fmu.py \
    > "$build/pytest.log" 2>&1; then
    tests_failed=1
    echo "FAIL: tests/python/test_fmu.py failed on the instrumented FMUs ($build/pytest.log):"
    grep -E "^(FAILED|ERROR)" "$build/pytest.log" | head -5 | sed 's/^/    /'
fi
gcc -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror -isystem "$headers" c_tests/windows/fmu_master.c -ldl \
    -o "$build/fmu_master"
for standard in 2 3; do
    # Each FMU's folder holds its modelDescription.xml (guid or instantiationToken) and binaries/.
    if [ "$standard" = 2 ]; then fmu=$build/fmu/sunsafepoint_fmu; else fmu=$build/fmu/sunsafepoint_fmu3; fi
    binary=$(find "$fmu/binaries" -name '*.so' | head -1)
    token=$(sed -n 's/.*\(guid\|instantiationToken\)="\([^"]*\)".*/\2/p' "$fmu/modelDescription.xml" | head -1)
    if ! "$build/fmu_master" "$standard" "$binary" "$token" > "$build/fmu_master$standard.txt" 2>&1; then
        tests_failed=1
        echo "FAIL: fmu_master $standard failed on the instrumented FMU ($build/fmu_master$standard.txt)"
    fi
done
unset LLVM_PROFILE_FILE

llvm-profdata-22 merge --sparse "$profiles"/*.profraw -o "$build/fmu.profdata"
sources=()
mapfile -t sources < <(find fmu -name '*.c' -o -name '*.h' | sort)
objects=("${binaries[0]}")
for binary in "${binaries[@]:1}"; do objects+=("-object=$binary"); done
llvm-cov-22 report --show-mcdc-summary --show-branch-summary --instr-profile="$build/fmu.profdata" "${objects[@]}" \
    "${sources[@]}" | tee "$build/report.txt"
llvm-cov-22 show --show-mcdc --show-branches=count --instr-profile="$build/fmu.profdata" "${objects[@]}" \
    "${sources[@]}" > "$build/mcdc.txt"
failed=0
for source in "${sources[@]}"; do
    # llvm-cov names the files by the shortest distinct path: the base name here.
    if [[ $source == *.c ]] && ! grep -qE "^(\S*/)?$(basename "$source") " "$build/report.txt"; then
        echo "FAIL: $source is compiled into no FMU (not in the report)"
        failed=1
    fi
done
python3 .ci/fmu_mcdc.py "$build/mcdc.txt" "$build/report.txt" docs/verification.md "${sources[@]}" || failed=1
[ "$tests_failed" -eq 0 ] || failed=1
exit $failed
