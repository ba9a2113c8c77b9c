"""Object-code coverage of the library's own functions in a Cortex-M image, from QEMU traces.

Usage: python3 .ci/object_coverage.py [--tools PREFIX] [--same-code-as ELF [--archive-of-other A]] ELF ARCHIVE -- EMULATOR...

Runs EMULATOR... (the QEMU command line that runs ELF, as the cross stage runs it: its
semihosting output is the emulator's business) with `-d in_asm,exec,nochain -D FIFO`
appended, and reads the log as it is written: each translation block once as QEMU
translates it (`IN:` and its instructions), then one `Trace` line per execution of a block.
A block ends at a branch, so its executions are executions of each of its instructions; a
block that ends in a conditional branch took it when the next block executed does not start
right after the branch, and fell through when it does.

The library's own functions are the symbols ELF takes from the members of ARCHIVE (the
`libsunsafepoint.a` linked) other than compiler_builtins', whose soft-float and memory
routines (told apart by name) are reported apart as compiler builtins. Padding `nop`s
between functions are listed as such. Reported: every instruction of the
library's functions executed or not, every conditional branch taken both ways or not, and
each direction never taken with its source line (`addr2line`: ELF needs line tables, as a
build with CARGO_PROFILE_RELEASE_DEBUG=line-tables-only gives; --same-code-as checks that
such an image has the same code, byte for byte, as the one without debug information).
Instructions made conditional by an IT block execute or not without a branch, so the trace
cannot tell their two outcomes apart: they are counted as instructions only.

Exit status 0 when every instruction of the library was executed and every conditional
branch taken both ways, 1 otherwise (the listing says where and why it may be unreachable).
"""

import argparse
import collections
import os
import re
import subprocess
import sys
import tempfile
import threading

CONDITIONAL = re.compile(r"^(b(eq|ne|cs|hs|cc|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le)(\.w|\.n)?|cbn?z)$")


def run(*command) -> str:
    return subprocess.run(command, check=True, capture_output=True, text=True).stdout


def library_symbols(tools: str, elf: str, archive: str):
    """({address: (name, size)} of the library's functions, the same of the builtins): the
    functions ELF holds that ARCHIVE defines, and apart the compiler's builtins, told by name
    (`__aeabi_dmul`, `__adddf3`, ..., or a path in `compiler_builtins`: binutils' nm cannot
    always read the archive's compiler_builtins member, the linker can)."""
    defined = set()
    for line in run(tools + "nm", "-A", archive).splitlines():
        fields = line.split()
        if len(fields) >= 3 and fields[-2] in "tTwW":
            defined.add(fields[-1])
    own, builtins = {}, {}
    for line in run(tools + "nm", "-S", "--defined-only", elf).splitlines():
        fields = line.split()
        if len(fields) != 4 or fields[2] not in "tTwW":
            continue
        address, size, name = int(fields[0], 16) & ~1, int(fields[1], 16), fields[3]
        if name.startswith("__") or "compiler_builtins" in name:
            builtins[address] = (name, size)
        elif name in defined:
            own[address] = (name, size)
    return own, builtins


def disassembly(tools: str, elf: str, functions: dict):
    """{address: (size, mnemonic, operands)} of every instruction of `functions`."""
    instructions = {}
    for address, (name, size) in functions.items():
        text = run(tools + "objdump", "-d", "--no-show-raw-insn", f"--start-address={address}",
                   f"--stop-address={address + size}", elf)
        listed = []
        for line in text.splitlines():
            m = re.match(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$", line)
            if m and not m.group(2).startswith("."):
                listed.append((int(m.group(1), 16), m.group(2), m.group(3)))
        for i, (at, mnemonic, operands) in enumerate(listed):
            following = listed[i + 1][0] if i + 1 < len(listed) else address + size
            instructions[at] = (following - at, mnemonic, operands)
    return instructions


def is_padding(instructions: dict, address: int) -> bool:
    """A `nop` after an unconditional branch or a return (other `nop`s between), which no
    path reaches: the alignment padding between functions."""
    if instructions[address][1] != "nop":
        return False
    before = [a for a in instructions if a < address and instructions[a][1] != "nop"]
    if not before:
        return False
    mnemonic, operands = instructions[max(before)][1:]
    return mnemonic in ("b", "b.n", "b.w", "bx") or (mnemonic.startswith(("pop", "ldm")) and "pc" in operands)


def in_it_block(instructions: dict) -> set:
    """Addresses of the instructions an IT block makes conditional."""
    conditional = set()
    for at, (size, mnemonic, _) in instructions.items():
        if mnemonic.startswith("it"):
            count, next_at = len(mnemonic) - 1, at + size
            for _ in range(count):
                conditional.add(next_at)
                next_at += instructions.get(next_at, (2,))[0]
    return conditional


def read_trace(path: str):
    """(executed blocks {start: count}, block ends {start: last instruction address},
    transitions {(last instruction of block, start of next block): count})."""
    executions = collections.Counter()
    transitions = collections.Counter()
    block_end = {}
    block, previous = None, None
    with open(path, "rb") as log:
        for line in log:
            if line.startswith(b"Trace"):
                start = int(line[line.index(b"/") + 1:line.index(b"/", line.index(b"/") + 1)], 16)
                executions[start] += 1
                if previous is not None:
                    transitions[(previous, start)] += 1
                previous = start
            elif line.startswith(b"IN:"):
                block = None
            elif line.startswith(b"0x"):
                at = int(line[:line.index(b":")], 16)
                if block is None:
                    block = at
                block_end[block] = at
    return executions, block_end, transitions


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--tools", default="arm-none-eabi-", help="binutils prefix (default arm-none-eabi-)")
    parser.add_argument("--same-code-as", help="an image that must hold the same code (the one without debug information)")
    parser.add_argument("--archive-of-other", help="the library linked into the --same-code-as image (default: ARCHIVE)")
    parser.add_argument("elf")
    parser.add_argument("archive")
    parser.add_argument("emulator", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    emulator = args.emulator[1:] if args.emulator[:1] == ["--"] else args.emulator
    if not emulator:
        parser.error("no emulator command after --")

    own, builtins = library_symbols(args.tools, args.elf, args.archive)
    if args.same_code_as:
        # The code bytes, and the library's functions at the same addresses with the same sizes
        # (a build with debug information names the crates with other hashes).
        def text(elf: str) -> bytes:
            with tempfile.NamedTemporaryFile() as out:
                run(args.tools + "objcopy", "-O", "binary", "--only-section=.text", elf, out.name)
                return out.read()

        other_own, _ = library_symbols(args.tools, args.same_code_as, args.archive_of_other or args.archive)
        layout = lambda functions: sorted((a, s) for a, (_, s) in functions.items())
        if text(args.elf) != text(args.same_code_as) or layout(own) != layout(other_own):
            print(f"FAIL: {args.elf} and {args.same_code_as} differ in their code")
            return 1
        print(f"{args.elf}: the same code as {args.same_code_as} (.text byte for byte)")
    code = disassembly(args.tools, args.elf, own)
    builtin_code = disassembly(args.tools, args.elf, builtins)
    it_conditional = in_it_block(code)

    with tempfile.TemporaryDirectory() as scratch:
        fifo = os.path.join(scratch, "trace")
        os.mkfifo(fifo)
        result = {}
        reader = threading.Thread(target=lambda: result.update(trace=read_trace(fifo)))
        reader.start()
        process = subprocess.run(emulator + ["-d", "in_asm,exec,nochain", "-D", fifo],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        reader.join()
    executions, block_end, transitions = result["trace"]

    executed = collections.Counter()
    for start, count in executions.items():
        at, end = start, block_end.get(start, start)
        while at <= end:
            executed[at] += count
            size = code.get(at, builtin_code.get(at, (2,)))[0]
            at += size
    directions = collections.defaultdict(set)
    for (start, following), count in transitions.items():
        last = block_end.get(start)
        if last in code and CONDITIONAL.match(code[last][1]):
            directions[last].add("fall through" if following == last + code[last][0] else "taken")

    def line_of(address: int) -> str:
        out = run(args.tools + "addr2line", "-e", args.elf, "-f", "-C", "-i", hex(address)).split("\n")
        return out[1] if len(out) > 1 else "?"

    missed_instructions = [a for a in sorted(code) if executed[a] == 0]
    branches = [a for a in sorted(code) if CONDITIONAL.match(code[a][1])]
    both = [a for a in branches if len(directions[a]) == 2]
    print(f"emulator exit status {process.returncode}; library functions: {len(own)}, "
          f"compiler builtins: {len(builtins)}")
    print(f"library instructions executed: {len(code) - len(missed_instructions)}/{len(code)} "
          f"({len(it_conditional)} of them conditional in IT blocks, counted as instructions)")
    print(f"library conditional branches taken both ways: {len(both)}/{len(branches)}")
    builtin_executed = sum(1 for a in builtin_code if executed[a])
    print(f"compiler builtins (apart): {builtin_executed}/{len(builtin_code)} instructions executed in "
          f"{sum(1 for a, (n, s) in builtins.items() if any(executed[x] for x in range(a, a + s, 2)))}"
          f"/{len(builtins)} functions")
    function_of = lambda a: next((n for s, (n, z) in own.items() if s <= a < s + z), "?")
    padding = [a for a in missed_instructions if is_padding(code, a)]
    if padding:
        print(f"  never executed, alignment padding (nop, after an unconditional branch or return): {len(padding)}")
    for a in missed_instructions:
        if a not in padding:
            print(f"  never executed: {a:#x} {function_of(a)} {code[a][1]} {code[a][2]}  {line_of(a)}")
    for a in branches:
        if len(directions[a]) < 2:
            seen = directions[a] or {"never executed"}
            missing = sorted({"taken", "fall through"} - directions[a])
            print(f"  branch {a:#x} {function_of(a)} {code[a][1]} {code[a][2]}: only {', '.join(sorted(seen))}; "
                  f"never {', '.join(missing)}  {line_of(a)}")
    return 0 if len(missed_instructions) == len(padding) and len(both) == len(branches) else 1


if __name__ == "__main__":
    sys.exit(main())
