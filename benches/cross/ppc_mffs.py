#!/usr/bin/env python3
"""Rewrites ISA 3.0's mffs variants in a 32-bit big-endian PowerPC ELF as plain mffs.

Usage: ppc_mffs.py ELF     (in place; prints how many instructions it rewrote)

glibc's PowerPC libm (tan's rounding-mode save and restore, fenv_private.h) executes
mffsl, mffscrn and mffscrni unconditionally and then tests AT_HWCAP2 for ISA 3.0. These
are encoded as mffs (primary opcode 63, extended opcode 583) with bits in fields that mffs
reserves, so that processors before ISA 3.0 (POWER8, the 32-bit e300/e500/G4 class)
execute them as mffs; glibc relies on that. qemu-ppc 7.2 decodes them strictly and raises
SIGILL for its 32-bit CPU models. Clearing those fields gives the instruction an older
processor executes: the same program, one instruction for one, so counts are unchanged.
"""

import struct
import sys

SHF_EXECINSTR = 0x4


def main(path):
    data = bytearray(open(path, "rb").read())
    if data[:4] != b"\x7fELF" or data[4] != 1 or data[5] != 2:
        sys.exit(f"{path}: not a 32-bit big-endian ELF")
    shoff, = struct.unpack_from(">I", data, 32)
    shentsize, shnum = struct.unpack_from(">HH", data, 46)
    rewritten = 0
    for i in range(shnum):
        _, kind, flags, _, offset, size = struct.unpack_from(">IIIIII", data, shoff + i * shentsize)
        if kind != 1 or not flags & SHF_EXECINSTR:  # SHT_PROGBITS code
            continue
        for at in range(offset, offset + size - 3, 4):
            word, = struct.unpack_from(">I", data, at)
            if word >> 26 == 63 and (word >> 1) & 0x3FF == 583 and word & 0x001FF800:
                struct.pack_into(">I", data, at, word & ~0x001FF800)
                rewritten += 1
    open(path, "wb").write(data)
    print(rewritten)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
