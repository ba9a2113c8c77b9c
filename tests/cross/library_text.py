#!/usr/bin/env python3
"""Prints the bytes that libsunsafepoint.a puts into a linked test program, from its link map.

Usage: library_text.py LINK_MAP ARCHIVE

One line: the archive's share of .text (code) and of .rodata (constants), split into the
library's own object and the compiler builtins (soft-float and integer routines, memcpy:
on bare metal these serve the C test program too), as tests/freestanding/library_size.py
counts them: input sections from the archive's members, after --gc-sections.
"""

import collections
import os
import re
import sys

INPUT = re.compile(r"^ (\S+)?\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$")
OUTPUT = re.compile(r"^(\.\S+)")


def main(link_map, archive):
    name = os.path.basename(archive)
    sizes = collections.Counter()
    in_layout, output = False, None
    with open(link_map, encoding="utf-8", errors="replace") as lines:
        for line in lines:
            line = line.rstrip("\n")
            if line.startswith("Linker script and memory map"):
                in_layout = True
                continue
            heading = OUTPUT.match(line)
            if not in_layout:
                continue
            if heading:
                output = heading.group(1)
                continue
            match = INPUT.match(line)
            if match and output in (".text", ".rodata"):
                source = match.group(4)
                if "(" in source and os.path.basename(source.split("(")[0]) == name:
                    member = "builtins" if "compiler_builtins" in source else "library"
                    section = ".rodata" if match.group(1) and match.group(1).startswith(".rodata") else output
                    sizes[section, member] += int(match.group(3), 16)
    text = sizes[".text", "library"] + sizes[".text", "builtins"]
    if text == 0:
        sys.exit(f"no code of {archive} in {link_map}")
    print(f"library .text {text} bytes ({sizes['.text', 'library']} sunsafepoint, "
          f"{sizes['.text', 'builtins']} compiler builtins), .rodata "
          f"{sizes['.rodata', 'library'] + sizes['.rodata', 'builtins']} bytes")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
