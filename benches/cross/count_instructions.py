#!/usr/bin/env python3
"""Counts the instructions of each update from a QEMU exec log.

Usage: count_instructions.py ELF NM LOG [PROFILE]

QEMU runs the benchmark with -singlestep -d exec,nochain -D LOG: one translation block per
instruction, each executed block logged as one line "Trace N: HOST [CS_BASE/PC/FLAGS/CFLAGS]".
The count of one update is the number of lines from the return of bench_marker_begin (the
first line after its last instruction) to the entry of bench_marker_end, that line excluded:
the argument set-up, the call, the update with its callees and the return, and nothing of
the markers. NM is the target's nm; LOG may be a FIFO (read as it is written). Prints one
count per line, in the order of the updates. With PROFILE, also writes there the counted
instructions of each branch by function (QEMU names the symbol of each PC), as lines
"UPDATE_INDEX FUNCTION COUNT" per update, Rust names demangled.
"""

import collections
import re
import subprocess
import sys


def demangle(name):
    """Rust v0 paths as a::b::c (enough for QEMU's symbol names); others unchanged."""
    match = re.match(r"^_RN[vtNC]*s[0-9a-zA-Z]*_(.*)$", name)
    if not match:
        return name
    rest, parts = match.group(1), []
    while rest:
        digits = re.match(r"^(\d+)", rest)
        if not digits:
            break
        size, skip = int(digits.group(1)), len(digits.group(1))
        if rest[skip:skip + 1] == "_":  # the separator before an identifier that starts with _ or a digit
            skip += 1
        parts.append(rest[skip:skip + size])
        rest = rest[skip + size:]
    return "::".join(parts) if parts else name

def symbols(nm, elf):
    found = {}
    for line in subprocess.run([nm, "-S", elf], check=True, capture_output=True, text=True).stdout.splitlines():
        fields = line.split()
        if len(fields) == 4 and fields[3] in ("bench_marker_begin", "bench_marker_end"):
            found[fields[3]] = (int(fields[0], 16) & ~1, int(fields[1], 16))  # Thumb: bit 0 set
    if len(found) != 2:
        sys.exit(f"markers not found in {elf}")
    return found


def main(elf, nm, log, profile=None):
    marks = symbols(nm, elf)
    begin_lo, begin_size = marks["bench_marker_begin"]
    end_entry = marks["bench_marker_end"][0]
    begin, end, width = set(), None, None
    state, count, updates = "out", 0, 0
    functions = collections.Counter()
    with open(log, "rb") as lines:
        for line in lines:
            # The PC field, compared as text (as fast as Python reads the log).
            left = line.find(b"/", 20)
            if left < 0 or not line.startswith(b"Trace "):
                continue
            right = line.find(b"/", left + 1)
            pc = line[left + 1:right]
            if width is None:
                width = len(pc)
                begin = {b"%0*x" % (width, a) for a in range(begin_lo, begin_lo + begin_size)}
                end = b"%0*x" % (width, end_entry)
            if pc in begin:
                state = "marker"
            elif state == "marker":
                state, count = "counting", 1
            elif state == "counting":
                if pc == end:
                    print(count)
                    state = "out"
                    updates += 1
                else:
                    count += 1
            if state == "counting" and profile:
                functions[updates, line.rsplit(b"] ", 1)[-1].strip().decode(errors="replace")] += 1
    if profile:
        with open(profile, "w") as out:
            for (update, function), n in sorted(functions.items()):
                out.write(f"{update} {demangle(function) or '?'} {n}\n")


if __name__ == "__main__":
    if len(sys.argv) not in (4, 5):
        sys.exit(__doc__)
    main(*sys.argv[1:])
