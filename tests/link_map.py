"""The input sections of a GNU ld link map (-Wl,-Map=...), as the linker placed them.

Read by tests/cross/library_text.py, benches/cross/port_text.py and
tests/freestanding/library_size.py, which import it from this folder.
"""

import os
import re
from typing import NamedTuple, Optional

# " .text.name  0xADDRESS  0xSIZE  file" (a long name stands alone on the line before).
INPUT = re.compile(r"^ (\S+)?\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$")
OUTPUT = re.compile(r"^(\.\S+)")
NAME_ALONE = re.compile(r"^ \.\S+$")


class InputSection(NamedTuple):
    output: Optional[str]   # the output section it is placed in: ".text", ".rodata", ...
    name: Optional[str]     # the input section: ".text.foo"; None where the map omits it
    address: int
    size: int               # bytes
    source: str             # "path/libx.a(member.o)", "path/file.o", ...
    archive: Optional[str]  # for an archive's member, the archive's file name: "libx.a"
    member: Optional[str]   # and the member: "member.o"


def input_sections(link_map):
    """Yields every input section of the memory map, in the map's order.

    Sections listed before "Linker script and memory map" were discarded (--gc-sections)
    and are not yielded.
    """
    in_layout, output, pending = False, None, None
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
            if pending is None and NAME_ALONE.match(line):
                pending = line.strip()
                continue
            match = INPUT.match(line if pending is None else f" {pending} {line.strip()}")
            name = pending if pending is not None else (match.group(1) if match else None)
            pending = None
            if not match:
                continue
            source = match.group(4)
            archive = member = None
            if "(" in source:
                archive = os.path.basename(source.split("(")[0])
                member = source.split("(")[1].rstrip(")")
            yield InputSection(output, name, int(match.group(2), 16), int(match.group(3), 16),
                               source, archive, member)
