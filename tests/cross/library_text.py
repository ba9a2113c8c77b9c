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
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir))
from link_map import input_sections  # noqa: E402  (tests/link_map.py)


def main(link_map, archive):
    name = os.path.basename(archive)
    sizes = collections.Counter()
    for section in input_sections(link_map):
        if section.output in (".text", ".rodata") and section.archive == name:
            member = "builtins" if "compiler_builtins" in section.member else "library"
            kind = ".rodata" if section.name and section.name.startswith(".rodata") else section.output
            sizes[kind, member] += section.size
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
