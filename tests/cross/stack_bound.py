"""Worst-case stack of each exported function, bounded from the object code of a linked image.

Usage: python3 tests/cross/stack_bound.py OBJDUMP IMAGE ARCHIVE

IMAGE is a program the cross test linked with ARCHIVE (the delivered libsunsafepoint.a), so
that every call of the library's code is resolved, to its own functions, the compiler
builtins the archive holds and the C library's memcpy/memset. From OBJDUMP's disassembly,
each function's own frame is the sum of every stack-pointer decrement in it (as if all were
taken on one path: an upper bound), read per processor:
- Arm and Thumb: `push`, `stmdb sp!`, `vpush` (4 bytes a core register, 8 a d register),
  `sub sp, #N`, `str rX, [sp, #-N]!`;
- AArch64: `stp`/`str` with `[sp, #-N]!`, `sub sp, sp, #N`;
- PowerPC: `stwu r1,-N(r1)`; SPARC: `save %sp, -N, %sp`, `add %sp, -N, %sp`;
- RISC-V: `addi sp,sp,-N`; x86: 4 bytes a `push` and a call's return address, `sub $N,%esp`.
A function's bound is its frame plus the largest bound of the functions it calls or jumps to
(a tail jump counted as a call: an upper bound). On x86 (i386's C ABI) an export's bound also
holds what its C caller pushes for it: the arguments of its prototype in
include/sunsafepoint.h (4 bytes a pointer or 32-bit integer, 8 a 64-bit one) and up to 12
bytes that keep the caller's stack 16-byte aligned, so that it is the stack the call costs
the caller, as on every other processor, whose arguments travel in registers. The walk starts at the archive's exported
functions (`SunSafePoint_*`) and fails on a call it cannot follow (through a register), on
recursion (a function reached again from itself), and on a stack-pointer change it cannot
bound (by a register).

Prints one line per export: its bound in bytes, the deepest call chain, and the number of
functions its call graph holds; exits 1 on any failure.
"""

import re
import subprocess
import sys
from pathlib import Path

HEADER_FILE = Path(__file__).resolve().parents[2] / "include" / "sunsafepoint.h"

HEADER = re.compile(r"^([0-9a-f]+) <([^>]+)>:$")
INSTRUCTION = re.compile(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$")
TARGET = re.compile(r"\b([0-9a-f]+) <([^>+]+)(\+0x[0-9a-f]+)?>")

ARM_REGISTERS = re.compile(r"\{([^}]*)\}")


def register_count(text: str) -> int:
    """Registers in an Arm register list `{r4, r5, r6-r9}` or `{d8-d14}`."""
    count = 0
    for item in ARM_REGISTERS.search(text).group(1).split(","):
        item = item.strip()
        if "-" in item:
            first, last = item.split("-")
            count += int(re.sub(r"\D", "", last)) - int(re.sub(r"\D", "", first)) + 1
        elif item:
            count += 1
    return count


def immediate(text: str) -> int:
    m = re.search(r"#?(-?(?:0x[0-9a-f]+|\d+))", text)
    return abs(int(m.group(1), 0))


MACHINES = [("80386", "x86"), ("AArch64", "AArch64"), ("ARM", "ARM"), ("PowerPC", "PowerPC"), ("Sparc", "SPARC"),
            ("SPARC", "SPARC"), ("RISC-V", "RISC-V")]
COMMENT = re.compile(r"(\s[@!#]\s.*|\s//.*|\s<[^>]*>)$")


def frame_and_indirect(mnemonic: str, operands: str, machine: str):
    """(stack bytes the instruction allocates, a problem it poses or None), for the ELF
    machine of `readelf -h` (x86, ARM, AArch64, PowerPC, SPARC, RISC-V)."""
    m = mnemonic if mnemonic.startswith("b.") else mnemonic.split(".")[0]
    ops = COMMENT.sub("", operands).strip()
    if machine == "PowerPC":
        if m == "stwu" and ops.startswith("r1,"):
            return abs(int(re.search(r"(-?\d+)\(r1\)", ops).group(1))), None
        if m in ("stwux", "stdux"):
            return 0, "a stack-pointer change by a register"
        if m.startswith(("bctr", "bcctr")):
            return 0, "a call or jump through a register"
        return 0, None
    if machine == "x86":
        if m.startswith("push"):
            return 4, None
        if m.startswith("sub") and ops.endswith(",%esp"):
            return (int(ops[1:].split(",")[0], 16), None) if ops.startswith("$") else (0, "a stack-pointer change by a register")
        if m.startswith(("call", "jmp")) and "*" in ops:
            return 0, "a call or jump through a register"
        return 0, None
    # Arm and Thumb
    if m == "push" or (m in ("stmdb", "stmfd") and ops.startswith("sp!")):
        return 4 * register_count(ops), None
    if m == "vpush":
        return (8 if "d" in ARM_REGISTERS.search(ops).group(1) else 4) * register_count(ops), None
    if m in ("sub", "subw") and re.match(r"sp,\s*(sp,\s*)?#", ops):
        return immediate(ops.split("#", 1)[1]), None
    if m in ("sub", "subw") and re.match(r"sp,\s*(r7|r11|fp),\s*#", ops):
        return 0, None  # the epilogue's restore from the frame pointer: no allocation
    if m in ("sub", "subw") and re.match(r"sp,\s*(sp,\s*)?[a-z]", ops):
        return 0, "a stack-pointer change by a register"
    # AArch64 (and Arm's pre-indexed store)
    if m in ("str", "stp", "strd") and re.search(r"\[sp,\s*#-[^\]]+\]!", ops):
        return immediate(re.search(r"#(-[^\]]+)\]", ops).group(1)), None
    if m in ("blx", "blr", "br") and not TARGET.search(operands):
        return 0, "a call or jump through a register"
    if m == "bx" and ops != "lr":
        return 0, "a call or jump through a register"
    # SPARC
    if m in ("save", "add") and re.match(r"%sp,\s*-\d+,\s*%sp", ops):
        return int(re.search(r"-(\d+)", ops).group(1)), None
    if m == "jmpl" or (m == "jmp" and not re.match(r"%[io]7\s*\+\s*8", ops)):
        return 0, "a call or jump through a register"
    # RISC-V
    if m in ("addi", "add") and re.match(r"sp,\s*sp,\s*-\d+", ops):
        return abs(int(ops.rsplit(",", 1)[1])), None
    # (auipc + jalr or jr is a direct call or tail jump: objdump names its target)
    if (m == "jalr" or (m == "jr" and ops != "ra")) and not TARGET.search(operands):
        return 0, "a call or jump through a register"
    return 0, None


# The C library's functions the library calls (tests/no_panic_reachable.py allows no other):
# outside the library's code, leaves in every C library here; not walked.
C_LIBRARY = re.compile(r"^(memcpy|memset|memmove|memcmp)(@plt)?$|^__(memcpy|memset|memmove)_chk$")


def branch_target(mnemonic: str, operands: str):
    """The function a branch or call goes to, or None."""
    if not (mnemonic[0] in "bj" or mnemonic.startswith(("call", "cb"))):
        return None
    target = TARGET.search(COMMENT.sub("", " " + operands) if "<" not in operands else operands)
    return target.group(2) if target else None


def functions_of(objdump: str, image: str):
    """{name: [(mnemonic, operands)]} of the image's code."""
    text = subprocess.run([objdump, "-d", "--no-show-raw-insn", image], check=True, capture_output=True, text=True).stdout
    functions, current = {}, None
    for line in text.splitlines():
        header = HEADER.match(line)
        if header:
            current = functions.setdefault(header.group(2), [])
            continue
        instruction = INSTRUCTION.match(line)
        if instruction and current is not None:
            current.append((instruction.group(2), instruction.group(3)))
    return functions


def pushed_by_caller(export: str) -> int:
    """The bytes an i386 C caller pushes for a call of EXPORT: its arguments, and up to 12
    of alignment."""
    prototype = re.search(re.escape(export) + r"\(([^)]*)\)", HEADER_FILE.read_text())
    arguments = [a.strip() for a in prototype.group(1).split(",") if a.strip() not in ("", "void")]
    return sum(8 if re.match(r"(const )?u?int64_t\b", a) and "*" not in a else 4 for a in arguments) + 12


def main() -> int:
    objdump, image, archive = sys.argv[1:4]
    header = subprocess.run(["readelf", "-h", image], check=True, capture_output=True, text=True).stdout
    machine = next(
        (name for key, name in MACHINES if key in re.search(r"Machine:\s*(.*)", header).group(1)), "unknown"
    )
    x86 = machine == "x86"
    functions = functions_of(objdump, image)
    nm = subprocess.run(["nm", "-g", "--defined-only", archive], capture_output=True, text=True).stdout
    exports = sorted({line.split()[-1] for line in nm.splitlines() if re.search(r" T SunSafePoint_", line)})
    if not exports:
        print(f"FAIL: no SunSafePoint_* export in {archive}")
        return 1
    frames, callees, problems = {}, {}, []
    for name, instructions in functions.items():
        # x86: the caller's call pushed the return address.
        frame, targets = (4 if x86 else 0), set()
        for mnemonic, operands in instructions:
            allocated, problem = frame_and_indirect(mnemonic, operands, machine)
            frame += allocated
            if problem:
                problems.append((name, f"{problem} ({mnemonic} {operands.strip()})"))
            callee = branch_target(mnemonic, operands)
            if callee == name and x86 and mnemonic.startswith("call"):
                frame += 4  # a call to its own next instruction (the PIC base): one push
            elif callee and callee != name:
                targets.add(callee)
        frames[name], callees[name] = frame, targets
    bounds, chains, external = {}, {}, set()

    def bound(name, path):
        if name in path:
            problems.append((name, "recursion: " + " -> ".join(path[path.index(name):] + [name])))
            return 0
        if C_LIBRARY.match(name):
            external.add(name.split("@")[0])
            chains[name] = [name]
            return 0
        if name in bounds:
            return bounds[name]
        if name not in functions:
            problems.append((path[-1], f"calls {name}, which the image does not hold"))
            return 0
        best, chain = 0, []
        for callee in sorted(callees[name]):
            value = bound(callee, path + [name])
            if value > best or not chain:
                best, chain = value, chains.get(callee, [callee])
        bounds[name], chains[name] = frames[name] + best, [name] + chain
        return bounds[name]

    results = []
    for export in exports:
        value = bound(export, []) + (pushed_by_caller(export) if x86 else 0)
        reached, todo = set(), [export]
        while todo:
            f = todo.pop()
            if f not in reached and not C_LIBRARY.match(f):
                reached.add(f)
                todo.extend(callees.get(f, ()))
        results.append((export, value, chains[export], reached))
    walked = set().union(*(r[3] for r in results))
    failures = sorted({problem for name, problem in problems if name in walked or problem.startswith("recursion")})
    for problem in failures:
        print(f"FAIL {problem}")
    for export, value, chain, reached in results:
        path = " -> ".join(f"{f} ({frames.get(f, 0)})" for f in chain)
        print(f"{export}: {value} bytes, {len(reached)} functions, deepest {path}")
    if external:
        print(f"not walked: the C library's {', '.join(sorted(external))} (leaf functions)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
