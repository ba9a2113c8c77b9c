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
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, os.pardir, "tests"))
from link_map import input_sections  # noqa: E402  (tests/link_map.py)


def part_of(section, bare_metal):
    if section.name and section.name.endswith(".memo_update_messages"):
        return "transcription"
    if section.archive == "libm.a":
        return "libm"
    if section.archive == "libgcc.a":
        return "libgcc"
    if (bare_metal and section.archive and section.archive.startswith("libc")
            and "memcpy" not in section.member and "memset" not in section.member):
        return "libc"
    return None


def main(link_map, bare_metal):
    sizes = collections.Counter()
    for section in input_sections(link_map):
        if section.output not in (".text", ".rodata"):
            continue
        part = part_of(section, bare_metal)
        if part:
            kind = ".rodata" if section.name and section.name.startswith(".rodata") else section.output
            sizes[kind, part] += section.size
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
