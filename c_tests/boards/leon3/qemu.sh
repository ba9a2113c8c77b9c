#!/usr/bin/env bash
# CTest's emulator on the LEON3 test board: runs PROGRAM with its arguments on QEMU's
# leon3_generic. The command line ("PROGRAM ARG...", NUL-terminated) is loaded at ADDRESS
# by QEMU's generic loader (c_tests/boards/leon3/runtime.c reads it there); the program's
# output comes from the APBUART, and its last line, "exit status N" (start.c), becomes this
# script's exit status and is not passed on. No such line (a trap, a hang cut short): 1.
# SUNSAFEPOINT_QEMU_OPTIONS, if set, adds options (the object-code coverage's trace).
# Usage: qemu.sh ADDRESS PROGRAM [ARG...]
set -euo pipefail
address=$1 program=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=("$(basename "$program")" "$@")
printf '%s\0' "${args[*]}" > "$work/command_line"
# shellcheck disable=SC2086 # options, word by word
qemu-system-sparc ${SUNSAFEPOINT_QEMU_OPTIONS:-} -M leon3_generic -display none -monitor none -serial "file:$work/out" \
    -device "loader,file=$work/command_line,addr=$address,force-raw=on" -kernel "$program" > "$work/qemu" 2>&1 || true
status=$(tail -n 1 "$work/out" | sed -n 's/^exit status \(-\{0,1\}[0-9][0-9]*\)$/\1/p')
if [ -z "$status" ]; then
    cat "$work/out" "$work/qemu"
    echo "qemu.sh: the program ended without its exit status line" >&2
    exit 1
fi
sed '$d' "$work/out"
exit $((status == 0 ? 0 : 1))
