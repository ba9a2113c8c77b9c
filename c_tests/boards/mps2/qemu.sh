#!/usr/bin/env bash
# CTest's emulator on the MPS2 boards: runs PROGRAM with its arguments on QEMU's MACHINE
# (mps2-an386, mps2-an500 or mps2-an505). The command line reaches the program through ARM
# semihosting (c_tests/boards/mps2/semihosting.c), its output comes back on standard output,
# and QEMU exits with the program's status (0, or 1 for a failure or a processor fault).
# SUNSAFEPOINT_QEMU_OPTIONS, if set, adds options (the object-code coverage's trace), as
# qemu-user's QEMU_LOG and the like do there.
# Usage: qemu.sh MACHINE PROGRAM [ARG...]
set -euo pipefail
machine=$1 program=$2
shift 2
# QEMU's option syntax: a comma inside a value is written twice.
config="enable=on,target=native,chardev=console,arg=$(basename "$program")"
for arg in "$@"; do config+=",arg=${arg//,/,,}"; done
# shellcheck disable=SC2086 # options, word by word
exec qemu-system-arm ${SUNSAFEPOINT_QEMU_OPTIONS:-} -M "$machine" -display none -monitor none -serial null -chardev stdio,id=console \
    -semihosting-config "$config" -kernel "$program"
