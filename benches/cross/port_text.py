#!/usr/bin/env python3
"""Prints the bytes the memo transcription puts into a linked benchmark image, from its map.

Usage: port_text.py LINK_MAP [--bare-metal]

The port's code is its function (memo_update_messages, compiled with -ffunction-sections)
and what it pulls from the target's C runtime: every input section of the C maths library
(libm.a) and of libgcc.a (soft-float routines on the Cortex-M4F), and on bare metal the
members of newlib's libc.a that libm needs (errno, ...), not memcpy and memset, which the
benchmark's harness uses. On Linux, libc.a is glibc's start-up and stdio, not counted.
Prints one line: .text and .rodata in bytes, with the share of each part.
"""

import collections
import os
import re
import sys

INPUT = re.compile(r"^ (\S+)?\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$")
OUTPUT = re.compile(r"^(\.\S+)")


def part_of(section, source, bare_metal):
    if section and section.endswith(".memo_update_messages"):
        return "transcription"
    if "(" not in source:
        return None
    archive, member = os.path.basename(source.split("(")[0]), source.split("(")[1]
    if archive == "libm.a":
        return "libm"
    if archive == "libgcc.a":
        return "libgcc"
    if bare_metal and archive.startswith("libc") and "memcpy" not in member and "memset" not in member:
        return "libc"
    return None


def main(link_map, bare_metal):
    sizes = collections.Counter()
    in_layout, output = False, None
    pending = None
    with open(link_map, encoding="utf-8", errors="replace") as lines:
        for line in lines:
            line = line.rstrip("\n")
            if line.startswith("Linker script and memory map"):
                in_layout = True
                continue
            if not in_layout:
                continue
            heading = OUTPUT.match(line)
            if heading:
                output = heading.group(1)
                continue
            # A long section name is printed alone, its address, size and source on the next line.
            if pending is None and re.match(r"^ \.\S+$", line):
                pending = line.strip()
                continue
            match = INPUT.match(line if pending is None else f" {pending} {line.strip()}")
            section = pending if pending is not None else (match.group(1) if match else None)
            pending = None
            if not match or output not in (".text", ".rodata"):
                continue
            part = part_of(section, match.group(4), bare_metal)
            if part:
                kind = ".rodata" if section and section.startswith(".rodata") else output
                sizes[kind, part] += int(match.group(3), 16)
    parts = ("transcription", "libm", "libgcc", "libc")
    text = sum(sizes[".text", p] for p in parts)
    if sizes[".text", "transcription"] == 0:
        sys.exit(f"no memo_update_messages in {link_map}")
    shares = ", ".join(f"{sizes['.text', p]} {p}" for p in parts if sizes[".text", p] or p != "libc")
    print(f"port .text {text} bytes ({shares}), .rodata {sum(sizes['.rodata', p] for p in parts)} bytes")


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3) or (len(sys.argv) == 3 and sys.argv[2] != "--bare-metal"):
        sys.exit(__doc__)
    main(sys.argv[1], len(sys.argv) == 3)
