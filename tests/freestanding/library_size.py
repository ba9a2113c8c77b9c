#!/usr/bin/env python3
"""Prints how many bytes libsunsafepoint.a puts into a linked program, and fails if its code
exceeds the budget.

Usage: library_size.py LINK_MAP ARCHIVE [TEXT_BUDGET_BYTES]

LINK_MAP is the GNU ld map (-Wl,-Map=...) of a program linked with -Wl,--gc-sections
(tests/freestanding/bare_program.c, which calls every exported function). The count is
the sum of the sizes of the input sections taken from ARCHIVE's members, per output
section, after garbage collection: exactly what the library contributes, without the
program's own code, padding between sections or the linker's headers. The budget
(default 16 KiB) applies to .text.

Verifies: SSP-FS-2
"""

import collections
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir))
from link_map import input_sections  # noqa: E402  (tests/link_map.py)

# Sections that are not loaded into the program's memory.
NOT_LOADED = re.compile(r"^\.(comment|debug|note\.GNU-stack|gnu\.warning)")


def library_bytes(link_map, archive):
    """Output section -> bytes of input sections from `archive`'s members."""
    name = os.path.basename(archive)
    sizes = collections.Counter()
    for section in input_sections(link_map):
        if section.output and not NOT_LOADED.match(section.output) and section.archive == name:
            sizes[section.output] += section.size
    return sizes


def main(link_map, archive, budget=16 * 1024):
    sizes = library_bytes(link_map, archive)
    if not sizes:
        sys.exit(f"no section of {archive} in {link_map}: is it the map of a program linking it?")
    print(f"bytes that {os.path.basename(archive)} puts into the linked program ({link_map}):")
    for section in sorted(sizes):
        print(f"  {section:14} {sizes[section]:6}")
    text = sizes.get(".text", 0)
    print(f".text: {text} bytes of the {budget} budget")
    if text > budget:
        sys.exit(f"FAIL: the library's .text ({text} bytes) exceeds {budget} bytes")


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], *(int(arg) for arg in sys.argv[3:]))
