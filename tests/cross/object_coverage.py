"""Object-code coverage of the library's code in a linked image, from QEMU traces.

Usage: python3 tests/cross/object_coverage.py --processor NAME --tools PREFIX
           --map LINK_MAP --exceptions FILE IMAGE ARCHIVE -- EMULATOR... PROGRAM [ARG...]

IMAGE is a test program linked with ARCHIVE (the libsunsafepoint.a the build delivers), and
LINK_MAP its link map. Checked first: every .text and .rodata input section the link took
from ARCHIVE (the library's own object and the compiler builtins) is, in IMAGE, the
member's section byte for byte, save the bytes its relocations patch. The code analysed is
the library's own functions among them (the exports and what they inline, `libm`'s square
root where the processor has none); the compiler builtins are not.

The emulator command runs the program under QEMU (qemu-user: QEMU_LOG, QEMU_DFILTER, ...;
the test boards' qemu.sh: SUNSAFEPOINT_QEMU_OPTIONS), its log restricted to the analysed
functions (-dfilter) and read as it is written:
1. `-d in_asm,exec,nochain`: each translation block once, then one line per execution. A
   block ends at a branch (on SPARC after its delay slot); a conditional branch was taken
   when the next block logged does not start where falling through leads (the branches are
   the functions' own, so no unlogged code runs in between).
2. Thumb only, `-singlestep -d exec,cpu,nochain` on the instructions an IT block makes
   conditional: the flags before each, so each is shown executed and skipped. First on the
   program's first 2,000 cases (`PROGRAM -1 2000`, c_tests/cross/platform.h), then on the
   whole run for the instructions still lacking an outcome, which it must reach as many
   times as the block trace did. On the other processors the analysis fails on
   an instruction that executes conditionally without a branch (PowerPC `isel`, RISC-V
   `czero`, SPARC V9's conditional moves): none is in the code today.

Every direction never taken (a conditional branch taken or falling through, an
IT-conditional instruction executed or skipped) must be a row of FILE for NAME: one that
says why it cannot be taken, or one marked OPEN, a direction that can be taken and that the
program does not take (counted apart); and every such row must name a direction never taken: that function and offset, instruction and
source line (addr2line: the release profile keeps line tables; the innermost line of this
project's source among the inlined frames). Exit status 0 when both hold and the program
passed under both traces, 1 otherwise.
"""

import argparse
import collections
import os
import re
import struct
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from link_map import input_sections  # noqa: E402  (tests/link_map.py)

ROOT = Path(__file__).resolve().parents[2]

# Per instruction set: conditional branches (objdump's mnemonics), the offset from one to
# where falling through leads (None: the branch's size), whether it has a delay slot, and
# the instructions that execute conditionally without being branches.
ISAS = {
    "thumb": dict(
        conditional=re.compile(r"^(b(eq|ne|cs|hs|cc|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le)(\.w|\.n)?|cbn?z)$"),
        fall_through=None, delay_slot=False, predicated=None),
    "ppc": dict(
        conditional=re.compile(r"^(b(dnz|dz)?(eq|ne|lt|le|gt|ge|ns|so|un|nu|nl|ng)(lr|ctr)?l?[+-]?|bdn?z[+-]?|bc(l|lr|ctr)?[+-]?)$"),
        fall_through=4, delay_slot=False, predicated=re.compile(r"^isel")),
    "sparc": dict(
        conditional=re.compile(r"^f?b(ne|e|g|le|ge|l|gu|leu|cc|cs|pos|neg|vc|vs|nz|z|geu|lu|u|ug|ul|lg|ue|uge|ule|o)(,a)?(,pn|,pt)?$"),
        fall_through=8, delay_slot=True, predicated=re.compile(r"^f?mov(r?[a-z]+)$")),
    "riscv": dict(
        conditional=re.compile(r"^(c\.)?(beq|bne|blt|bge|bltu|bgeu|beqz|bnez|blez|bgez|bltz|bgtz|bgt|ble|bgtu|bleu)$"),
        fall_through=None, delay_slot=False, predicated=re.compile(r"^czero")),
}
def conditional(isa: dict, mnemonic: str, operands: str) -> bool:
    """A conditional branch (PowerPC's `bcl 20,31`, branch always, is the PC-reading idiom)."""
    return bool(isa["conditional"].match(mnemonic)) and not (mnemonic == "bcl" and operands.startswith("20,"))


MACHINES = {40: "thumb", 20: "ppc", 2: "sparc", 18: "sparc", 243: "riscv"}
SPARC_MOVES = {"mov", "fmovs", "fmovd", "fmovq"}  # unconditional despite the pattern above

CONDITIONS = {
    "eq": lambda n, z, c, v: z, "ne": lambda n, z, c, v: not z,
    "cs": lambda n, z, c, v: c, "hs": lambda n, z, c, v: c,
    "cc": lambda n, z, c, v: not c, "lo": lambda n, z, c, v: not c,
    "mi": lambda n, z, c, v: n, "pl": lambda n, z, c, v: not n,
    "vs": lambda n, z, c, v: v, "vc": lambda n, z, c, v: not v,
    "hi": lambda n, z, c, v: c and not z, "ls": lambda n, z, c, v: not c or z,
    "ge": lambda n, z, c, v: n == v, "lt": lambda n, z, c, v: n != v,
    "gt": lambda n, z, c, v: not z and n == v, "le": lambda n, z, c, v: z or n != v,
}
INVERSE = {"eq": "ne", "ne": "eq", "cs": "cc", "hs": "lo", "cc": "cs", "lo": "hs", "mi": "pl", "pl": "mi",
           "vs": "vc", "vc": "vs", "hi": "ls", "ls": "hi", "ge": "lt", "lt": "ge", "gt": "le", "le": "gt"}


def run(*command) -> str:
    return subprocess.run(command, check=True, capture_output=True, text=True).stdout


# ---- ELF and ar, as far as the comparison needs them ---------------------------------------

class Elf:
    """The section headers of an ELF file held in memory, and its relocations' offsets."""

    def __init__(self, data: bytes):
        if data[:4] != b"\x7fELF":
            raise ValueError("not an ELF file")
        self.data = data
        wide, self.endian = data[4] == 2, "<" if data[5] == 1 else ">"
        e = self.endian
        self.machine = struct.unpack_from(e + "H", data, 18)[0]
        if wide:
            shoff, = struct.unpack_from(e + "Q", data, 40)
            shentsize, shnum, shstrndx = struct.unpack_from(e + "HHH", data, 58)
            layout = e + "IIQQQQIIQQ"
        else:
            shoff, = struct.unpack_from(e + "I", data, 32)
            shentsize, shnum, shstrndx = struct.unpack_from(e + "HHH", data, 46)
            layout = e + "IIIIIIIIII"
        self.wide = wide
        self.sections = [struct.unpack_from(layout, data, shoff + i * shentsize) for i in range(shnum)]
        names = self.sections[shstrndx]
        self.names = [self._string(names[4], s[0]) for s in self.sections]

    def _string(self, table_offset: int, index: int) -> str:
        end = self.data.index(b"\0", table_offset + index)
        return self.data[table_offset + index:end].decode()

    def contents(self, index: int) -> bytes:
        _, kind, _, _, offset, size = self.sections[index][:6]
        return b"\0" * size if kind == 8 else self.data[offset:offset + size]

    def patched(self, index: int):
        """The byte ranges of section `index` that its relocations patch, as (start, end)."""
        ranges = []
        for s in self.sections:
            kind, info = s[1], s[7]
            if kind not in (4, 9) or info != index:  # SHT_RELA, SHT_REL
                continue
            entry = (24 if kind == 4 else 16) if self.wide else (12 if kind == 4 else 8)
            body = self.data[s[4]:s[4] + s[5]]
            for at in range(0, len(body), entry):
                if self.wide:
                    offset, info_word = struct.unpack_from(self.endian + "QQ", body, at)
                    kind_of = info_word & 0xFFFFFFFF
                else:
                    offset, info_word = struct.unpack_from(self.endian + "II", body, at)
                    kind_of = info_word & 0xFF
                # RISC-V's R_RISCV_CALL(_PLT) patches an auipc and the jalr after it.
                width = 8 if self.machine == 243 and kind_of in (18, 19) else 4
                ranges.append((offset, offset + width))
        return ranges

    def section_at(self, address: int) -> tuple:
        """(start address, bytes) of the allocated section holding `address`."""
        for s in self.sections:
            if s[1] == 1 and s[2] & 2 and s[3] <= address < s[3] + s[5]:
                return s[3], self.data[s[4]:s[4] + s[5]]
        return 0, b""

    def bytes_at(self, address: int, size: int):
        for s in self.sections:
            kind, flags, addr, offset, length = s[1], s[2], s[3], s[4], s[5]
            if kind == 1 and flags & 2 and addr <= address and address + size <= addr + length:
                return self.data[offset + address - addr:offset + address - addr + size]
        return None


def archive_members(path: str) -> dict:
    """{member name: bytes} of a System V / GNU ar archive."""
    data = Path(path).read_bytes()
    if not data.startswith(b"!<arch>\n"):
        raise ValueError(f"{path} is not an ar archive")
    members, long_names, at = {}, b"", 8
    while at + 60 <= len(data):
        header = data[at:at + 60]
        name, size = header[:16].decode().strip(), int(header[48:58].decode().strip())
        body = data[at + 60:at + 60 + size]
        if name == "//":
            long_names = body
        elif name not in ("/", "/SYM64/"):
            if name.startswith("/") and name[1:].isdigit():
                start = int(name[1:])
                name = long_names[start:long_names.index(b"/\n", start)].decode()
            members[name.rstrip("/")] = body
        at += 60 + size + (size & 1)
    return members


def _occurrences(data: bytes, value: bytes):
    at = data.find(value)
    while at >= 0:
        yield at
        at = data.find(value, at + 1)


def compare_with_archive(image: Elf, members: dict, sections) -> tuple:
    """(bytes of .text compared, of .rodata, [mismatch descriptions]): each input section the
    link took from the archive against the member's own bytes, relocated bytes aside."""
    text = rodata = 0
    mismatches = []
    parsed = {}
    for section in sections:
        if section.size == 0:
            continue
        if section.member not in members:
            mismatches.append(f"{section.source}: no such member in the archive")
            continue
        member = parsed.setdefault(section.member, Elf(members[section.member]))
        merged = [i for i, n in enumerate(member.names) if n == section.name and member.sections[i][2] & 0x10]
        if merged:
            # SHF_MERGE constants (.rodata.cst8, ...): the linker keeps one copy of each value
            # in the output section, so each of the member's must be there, aligned.
            entry = member.sections[merged[0]][9] or 1
            start, output = image.section_at(section.address)
            values = member.contents(merged[0])
            missing = [values[k:k + entry] for k in range(0, len(values), entry)
                       if not any((start + at) % entry == 0 for at in _occurrences(output, values[k:k + entry]))]
            if missing:
                mismatches.append(f"{section.member} {section.name}: {len(missing)} constants not in the image")
            else:
                rodata += section.size
            continue
        candidates = [i for i, n in enumerate(member.names) if n == section.name and member.sections[i][5] == section.size]
        linked = image.bytes_at(section.address, section.size)
        if not candidates or linked is None:
            mismatches.append(f"{section.member} {section.name}: not found in the archive or the image")
            continue
        matched = False
        for index in candidates:
            own = member.contents(index)
            keep = bytearray(b"\1" * section.size)
            for start, end in member.patched(index):
                keep[start:min(end, section.size)] = b"\0" * (min(end, section.size) - start)
            if all(k == 0 or a == b for k, a, b in zip(keep, own, linked)):
                matched = True
                break
        if not matched:
            first = next(i for i, (a, b) in enumerate(zip(own, linked)) if a != b)
            mismatches.append(f"{section.member} {section.name} at {section.address + first:#x}: "
                              f"the image's byte {linked[first]:#04x}, the archive's {own[first]:#04x}")
        elif section.output == ".text":
            text += section.size
        else:
            rodata += section.size
    return text, rodata, mismatches


# ---- The code: functions, instructions, call graph -----------------------------------------

class Code:
    """The library's own functions in an image, {address: (name, size)}, and their
    instructions, {address: (size, mnemonic, operands, function)}."""

    def __init__(self, tools: str, image: str, isa: dict, own_text):
        ranges = [(s.address, s.address + s.size) for s in own_text]
        functions = {}
        for line in run(tools + "nm", "-S", "--defined-only", image).splitlines():
            fields = line.split()
            if len(fields) != 4 or fields[2] not in "tTwW" or int(fields[1], 16) == 0:
                continue
            address = int(fields[0], 16) & ~1  # Thumb functions' addresses are odd
            if any(start <= address < end for start, end in ranges):
                functions[address] = (fields[3], int(fields[1], 16))
        names = demangled(tools, [n for n, _ in functions.values()])
        self.isa = isa
        self.functions = {a: (name, size) for (a, (_, size)), name in zip(functions.items(), names)}
        self.instructions = {}
        for address, (_, size) in self.functions.items():
            listed = []
            text = run(tools + "objdump", "-d", "--no-show-raw-insn", f"--start-address={address}",
                       f"--stop-address={address + size}", image)
            for line in text.splitlines():
                m = re.match(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$", line)
                if m and not m.group(2).startswith("."):
                    listed.append((int(m.group(1), 16), m.group(2), m.group(3)))
            for i, (at, mnemonic, operands) in enumerate(listed):
                following = listed[i + 1][0] if i + 1 < len(listed) else address + size
                self.instructions[at] = (following - at, mnemonic, operands, address)

    def where(self, address: int) -> str:
        function = self.instructions[address][3]
        return f"{self.functions[function][0]}+{address - function:#x}"

    def branches(self) -> list:
        return [a for a in sorted(self.instructions) if conditional(self.isa, *self.instructions[a][1:3])]

    def it_conditions(self) -> dict:
        """{address: condition} of the instructions IT blocks make conditional (Thumb)."""
        conditional = {}
        for at, (size, mnemonic, operands, _) in self.instructions.items():
            if re.match(r"^it[te]{0,3}$", mnemonic):
                first = operands.split()[0]
                next_at = at + size
                for letter in mnemonic[1:]:
                    conditional[next_at] = first if letter == "t" else INVERSE[first]
                    next_at += self.instructions.get(next_at, (2,))[0]
        return conditional

    def predicated_without_it(self) -> list:
        pattern = self.isa["predicated"]
        return [a for a, (_, m, _, _) in sorted(self.instructions.items())
                if pattern and pattern.match(m) and m not in SPARC_MOVES]


def demangled(tools: str, names: list) -> list:
    """The names without their hashes, which change with any build."""
    out = subprocess.run([tools + "c++filt"], input="\n".join(names), capture_output=True, text=True,
                         check=True).stdout.splitlines()
    return [re.sub(r"::h[0-9a-f]{16}$", "", re.sub(r"\[[0-9a-f]+\]", "", n)) for n in out]


# ---- The traces --------------------------------------------------------------------------

def ranges_option(ranges) -> str:
    return ",".join(f"{start:#x}+{size:#x}" for start, size in ranges)


def traced_run(command, items: str, dfilter: str, singlestep: bool, log_lines):
    """Runs `command` with QEMU logging `items` of the code in `dfilter` into a FIFO that
    `log_lines(file)` reads; returns (exit status, what log_lines returned)."""
    with tempfile.TemporaryDirectory() as scratch:
        fifo = os.path.join(scratch, "trace")
        os.mkfifo(fifo)
        result = {}

        def read():
            with open(fifo, "rb") as log:
                result["value"] = log_lines(log)

        reader = threading.Thread(target=read)
        reader.start()
        system = (["-singlestep"] if singlestep else []) + ["-d", items, "-D", fifo, "-dfilter", dfilter]
        env = dict(os.environ, QEMU_LOG=items, QEMU_LOG_FILENAME=fifo, QEMU_DFILTER=dfilter,
                   SUNSAFEPOINT_QEMU_OPTIONS=" ".join(system))
        if singlestep:
            env["QEMU_SINGLESTEP"] = "1"
        process = subprocess.run(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:  # a reader still waiting for a writer (QEMU never started) gets an empty log
            os.close(os.open(fifo, os.O_WRONLY | os.O_NONBLOCK))
        except OSError:
            pass
        reader.join()
    return process.returncode, result.get("value")


def trace_events(log):
    """From a `-d in_asm,exec,nochain` log: ("block", start, [instruction addresses]) as QEMU
    translates a block, ("exec", pc, npc) each time one runs."""
    current = None
    for line in log:
        if line.startswith(b"Trace"):
            if current is not None:
                yield "block", current[0], current
                current = None
            fields = line[line.index(b"[") + 1:line.index(b"]")].split(b"/")
            yield "exec", int(fields[1], 16), int(fields[0], 16)
        elif line.startswith(b"IN:"):
            current = None
        elif line.startswith(b"0x"):
            at = int(line[:line.index(b":")], 16)
            current = [at] if current is None else current + [at]


def read_flags(log):
    """[(pc, (n, z, c, v))] from a `-singlestep -d exec,cpu,nochain` log of Thumb code."""
    states, pc = [], None
    for line in log:
        if line.startswith(b"Trace"):
            pc = int(line[line.index(b"[") + 1:line.index(b"]")].split(b"/")[1], 16)
        elif line.startswith((b"XPSR=", b"PSR=")) and pc is not None:
            flags = line.split()[1].decode()
            states.append((pc, tuple(ch != "-" for ch in flags[:4])))
            pc = None
    return states


def directions(code: Code, events, watched=frozenset()) -> tuple:
    """({instruction: executions}, {conditional branch: {"taken", "fall through"}}, {watched
    instruction: times reached}) of the library's code."""
    isa = code.isa
    executed = collections.Counter()
    seen = collections.defaultdict(set)
    blocks, ends = {}, {}
    previous = None
    for kind, pc, npc in events:
        if kind == "block":
            listed = [a for a in npc if a in code.instructions]
            blocks[pc] = listed
            # The block's branch: its last instruction, on SPARC the one before its delay slot
            # (or the last, where the block stops at a page's end before the delay slot).
            last = listed[-1] if listed else None
            if isa["delay_slot"] and len(listed) > 1 and not conditional(isa, *code.instructions[last][1:3]):
                last = listed[-2]
            ends[pc] = last
            continue
        if pc not in code.instructions:
            previous = None
            continue
        for at in blocks.get(pc, [pc]):
            executed[at] += 1
        branch = ends.get(previous)
        if branch is not None and conditional(isa, *code.instructions[branch][1:3]):
            # On SPARC a block can stop at the delay slot: where the branch led is its npc.
            arrived = npc if isa["delay_slot"] and pc == branch + 4 else pc
            fall = branch + (isa["fall_through"] or code.instructions[branch][0])
            seen[branch].add("fall through" if arrived == fall else "taken")
        previous = pc
    return executed, seen, collections.Counter({a: executed[a] for a in watched})


def predicated_outcomes(conditions: dict, states, reached) -> tuple:
    """({instruction: {"executed", "skipped"}} of the IT-conditional instructions, failures:
    an instruction the single-step run reached other times than the block trace did)."""
    outcomes = collections.defaultdict(set)
    times = collections.Counter()
    for pc, (n, z, c, v) in states:
        if pc in conditions:
            outcomes[pc].add("executed" if CONDITIONS[conditions[pc]](n, z, c, v) else "skipped")
            times[pc] += 1
    failures = [f"{pc:#x} reached {times[pc]} times single-stepped, {reached[pc]} in the block trace"
                for pc in conditions if times[pc] != reached[pc]]
    return outcomes, failures


# ---- Exceptions --------------------------------------------------------------------------

def read_exceptions(path: str, processor: str) -> list:
    """Rows `PROCESSOR | FUNCTION+OFFSET | INSTRUCTION | NEVER | SOURCE LINE | WHY` of FILE for
    PROCESSOR (blank lines and `#` comments aside)."""
    rows = []
    for number, line in enumerate(Path(path).read_text().splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        cells = [c.strip() for c in line.split("|", 5)]  # the why may hold "|"
        if len(cells) != 6 or not all(cells):
            raise ValueError(f"{path}:{number}: not `processor | function+offset | instruction | never | source | why`")
        if cells[0] == processor:
            rows.append(dict(line=number, where=cells[1], instruction=cells[2], never=cells[3], source=cells[4],
                             open=cells[5].startswith("OPEN")))
    return rows


def check_exceptions(untaken: list, rows: list, path: str) -> list:
    """Failures: an untaken direction no row lists, a row no untaken direction matches.
    `untaken`: dicts with where, instruction, never, source."""
    failures = []
    key = lambda d: (d["where"], d["instruction"], d["never"], d["source"])
    listed = {key(r): r for r in rows}
    for d in untaken:
        if key(d) not in listed:
            failures.append(f"never {d['never']}: {d['where']} {d['instruction']}  {d['source']} "
                            f"(no row of {path})")
    found = {key(d) for d in untaken}
    for r in rows:
        if key(r) not in found:
            failures.append(f"{path}:{r['line']}: stale: {r['where']} {r['instruction']} is not "
                            f"an untaken direction ({r['never']}) at {r['source']}")
    return failures


def source_line(tools: str, image: str, address: int) -> str:
    """The innermost line of this project's source among the frames inlined at `address`
    (the innermost of all, core's or a dependency's, where none is), as a relative path."""
    out = run(tools + "addr2line", "-i", "-e", image, hex(address)).split()
    lines = [o for o in out if ":" in o]
    own = [o for o in lines if o.startswith(str(ROOT) + "/")]
    chosen = own[0] if own else lines[0]
    path, _, line = chosen.rpartition(":")
    if own:
        path = os.path.relpath(path, ROOT)
    else:
        path = re.sub(r"^.*/registry/src/[^/]+/|^.*/(?=library/)", "", path)
    return f"{path}:{line}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--processor", required=True)
    parser.add_argument("--tools", required=True, help="binutils prefix: arm-none-eabi-, ...")
    parser.add_argument("--map", required=True, help="IMAGE's link map")
    parser.add_argument("--exceptions", required=True)
    parser.add_argument("image")
    parser.add_argument("archive")
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        parser.error("no emulator command after --")
    failures = []

    image = Elf(Path(args.image).read_bytes())
    isa = ISAS[MACHINES[image.machine]]
    name = os.path.basename(args.archive)
    taken = [s for s in input_sections(args.map) if s.archive == name and s.output in (".text", ".rodata")]
    text, rodata, mismatches = compare_with_archive(image, archive_members(args.archive), taken)
    failures += mismatches
    if not mismatches:
        print(f"the image holds the archive's code: {text} bytes of .text, {rodata} of .rodata "
              f"({len(taken)} input sections), byte for byte save the relocated bytes")

    code = Code(args.tools, args.image, isa, [s for s in taken if s.output == ".text"
                                              and "compiler_builtins" not in s.member])
    failures += [f"executes conditionally without a branch: {code.where(a)} {code.instructions[a][1]}"
                 for a in code.predicated_without_it()]
    conditions = code.it_conditions()
    status, (executed, seen, reached) = traced_run(
        command, "in_asm,exec,nochain", ranges_option((a, size) for a, (_, size) in sorted(code.functions.items())),
        False, lambda log: directions(code, trace_events(log), frozenset(conditions)))
    if status != 0:
        failures.append(f"the program failed under the block trace (exit status {status})")
    outcomes = collections.defaultdict(set)
    if conditions:
        # Single-stepping all 50,000 cases is slow, and so is the log of the often-run
        # instructions: first the first 2,000 cases with every IT-conditional instruction,
        # then all cases with those still lacking an outcome.
        status, states = traced_run(command + ["-1", "2000"], "exec,cpu,nochain", ranges_option(
            (a, code.instructions[a][0]) for a in sorted(conditions)), True, read_flags)
        if status != 0:
            failures.append(f"the program failed under the single-step trace of 2,000 cases (exit status {status})")
        first, _ = predicated_outcomes(conditions, states, reached)
        for a, seen_there in first.items():
            outcomes[a] |= seen_there
        rest = {a: c for a, c in conditions.items() if len(outcomes[a]) < 2}
        if rest:
            status, states = traced_run(command, "exec,cpu,nochain", ranges_option(
                (a, code.instructions[a][0]) for a in sorted(rest)), True, read_flags)
            if status != 0:
                failures.append(f"the program failed under the single-step trace (exit status {status})")
            second, mismatched = predicated_outcomes(rest, states, reached)
            failures += [f"the two traces differ: {m}" for m in mismatched]
            for a, seen_there in second.items():
                outcomes[a] |= seen_there

    branches = code.branches()
    untaken = [dict(address=a, never=never) for a in branches for never in ("taken", "fall through")
               if never not in seen[a]]
    untaken += [dict(address=a, never=never) for a in sorted(conditions) for never in ("executed", "skipped")
                if never not in outcomes.get(a, ())]
    for d in untaken:
        d.update(where=code.where(d["address"]), instruction=code.instructions[d["address"]][1],
                 source=source_line(args.tools, args.image, d["address"]))
    rows = read_exceptions(args.exceptions, args.processor)
    failures += check_exceptions(untaken, rows, args.exceptions)

    print(f"{len(code.functions)} functions of the library, {sum(1 for a in code.instructions if executed[a])} of "
          f"{len(code.instructions)} instructions executed; conditional branches taken both ways "
          f"{sum(1 for a in branches if len(seen[a]) == 2)} of {len(branches)}, IT-conditional instructions "
          f"executed and skipped {sum(1 for a in conditions if len(outcomes.get(a, ())) == 2)} of {len(conditions)}; "
          f"directions never taken {len(untaken)} (rows of {os.path.basename(args.exceptions)}: impossible "
          f"{sum(1 for r in rows if not r['open'])}, open {sum(1 for r in rows if r['open'])})")
    for failure in failures:
        print(f"FAIL: {failure}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
