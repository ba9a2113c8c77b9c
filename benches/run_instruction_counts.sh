#!/usr/bin/env bash
# Instructions per update, counted by valgrind's callgrind (deterministic: the same counts on
# every run, whatever else the machine does): sunsafepoint through SunSafePoint_updateNav and
# SunSafePoint_update, Basilisk 2.12.1's compiled module and the plain C transcription of the
# memo, per branch on the inputs of benches/run_c_bench.sh; then sunsafepoint's worst case
# over every branch, path and refusal, and the stack bytes of each exported function.
# Installs valgrind if it is missing (.ci/debian_packages.sh); uses the Python environment of
# .ci/test-all.sh (.venv), creating it if missing (bench_setup.sh).
set -euo pipefail
source "$(dirname "$0")/../.ci/debian_packages.sh"
install_missing valgrind
source "$(dirname "$0")/bench_setup.sh" bench_instructions
binary=build/bench/benches/c/bench_instructions
out=build/bench/callgrind.out
rm -f "$out"
# LD_BIND_NOW: every library call is bound at load time, not on its first call.
LD_BIND_NOW=1 valgrind --tool=callgrind --quiet --combine-dumps=yes --dump-instr=no --callgrind-out-file="$out" \
  --toggle-collect=SunSafePoint_updateNav --toggle-collect=SunSafePoint_update \
  --toggle-collect=Update_sunSafePoint --toggle-collect=memo_update_messages \
  "$binary" "$libpython" "$module"
echo "valgrind $(valgrind --version | sed 's/valgrind-//'), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
python3 benches/instruction_counts.py "$out"
echo
python3 benches/stack_usage.py build/bench/cargo/release/libsunsafepoint.so
