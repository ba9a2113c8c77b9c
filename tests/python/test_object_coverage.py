"""The object-code coverage gate (tests/cross/object_coverage.py) fails on the defects it is
there to catch: a direction never taken that no row justifies, a row gone stale, a test
emptied, a byte of the analysed code that is not the archive's."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "cross"))
sys.path.insert(0, str(ROOT / "tests"))
import object_coverage as oc  # noqa: E402
from link_map import input_sections  # noqa: E402


def code_of(isa: str, listing):
    """A Code of one function at 0x100 from (address, size, mnemonic) rows."""
    code = object.__new__(oc.Code)
    code.isa = oc.ISAS[isa]
    code.functions = {0x100: ("f", sum(size for _, size, _ in listing))}
    code.instructions = {at: (size, mnemonic, "", 0x100) for at, size, mnemonic in listing}
    return code


THUMB = [(0x100, 2, "cmp"), (0x102, 2, "beq.n"), (0x104, 2, "adds"), (0x106, 2, "bx")]


def events(*executions):
    """A block trace: the two blocks of THUMB, then the given block starts."""
    yield "block", 0x100, [0x100, 0x102]
    yield "block", 0x104, [0x104, 0x106]
    for pc in executions:
        yield "exec", pc, 0


def untaken(code, seen):
    return [dict(where=code.where(a), instruction=code.instructions[a][1], never=never, source="f.rs:1")
            for a in code.branches() for never in ("taken", "fall through") if never not in seen[a]]


# Verifies: SSP-BLD-11
def test_a_branch_taken_both_ways_needs_no_row():
    code = code_of("thumb", THUMB)
    # 0x100 then 0x104: fell through; 0x100 then 0x100: taken (not where falling through leads).
    executed, seen, _ = oc.directions(code, events(0x100, 0x104, 0x100, 0x100))
    assert seen[0x102] == {"taken", "fall through"}
    assert executed[0x102] == 3
    assert oc.check_exceptions(untaken(code, seen), [], "x") == []


# Verifies: SSP-BLD-11
def test_a_direction_never_taken_without_a_row_fails():
    code = code_of("thumb", THUMB)
    _, seen, _ = oc.directions(code, events(0x100, 0x104))
    failures = oc.check_exceptions(untaken(code, seen), [], "exceptions.txt")
    assert failures and "never taken: f+0x2 beq.n" in failures[0]


# Verifies: SSP-BLD-11
def test_an_emptied_test_leaves_both_directions_untaken():
    code = code_of("thumb", THUMB)
    _, seen, _ = oc.directions(code, events())
    assert [d["never"] for d in untaken(code, seen)] == ["taken", "fall through"]


# Verifies: SSP-BLD-11
def test_a_row_that_justifies_what_is_taken_is_stale():
    code = code_of("thumb", THUMB)
    _, seen, _ = oc.directions(code, events(0x100, 0x104, 0x100, 0x100))
    row = dict(line=7, where="f+0x2", instruction="beq.n", never="taken", source="f.rs:1")
    failures = oc.check_exceptions(untaken(code, seen), [row], "exceptions.txt")
    assert failures == ["exceptions.txt:7: stale: f+0x2 beq.n is not an untaken direction (taken) at f.rs:1"]


# Verifies: SSP-BLD-11
def test_a_row_justifies_its_direction_only_at_its_source_line():
    code = code_of("thumb", THUMB)
    _, seen, _ = oc.directions(code, events(0x100, 0x104))
    row = dict(line=3, where="f+0x2", instruction="beq.n", never="taken", source="f.rs:2")
    assert len(oc.check_exceptions(untaken(code, seen), [row], "x")) == 2  # new and stale
    row["source"] = "f.rs:1"
    assert oc.check_exceptions(untaken(code, seen), [row], "x") == []


# Verifies: SSP-BLD-11
def test_sparc_falls_through_past_the_delay_slot():
    code = code_of("sparc", [(0x100, 4, "cmp"), (0x104, 4, "bne"), (0x108, 4, "nop"), (0x10c, 4, "retl"),
                             (0x110, 4, "nop")])

    def trace(*executions):
        yield "block", 0x100, [0x100, 0x104, 0x108]
        yield "block", 0x10c, [0x10c, 0x110]
        for pc in executions:
            yield "exec", pc, pc + 4

    _, seen, _ = oc.directions(code, trace(0x100, 0x10c))
    assert seen[0x104] == {"fall through"}
    _, seen, _ = oc.directions(code, trace(0x100, 0x100))
    assert seen[0x104] == {"taken"}


# Verifies: SSP-BLD-11
def test_it_conditions_and_their_outcomes():
    code = code_of("thumb", [(0x100, 2, "cmp"), (0x102, 2, "ite"), (0x104, 2, "movlt"), (0x106, 2, "movge")])
    code.instructions[0x102] = (2, "ite", "lt", 0x100)
    conditions = code.it_conditions()
    assert conditions == {0x104: "lt", 0x106: "ge"}
    negative = (True, False, False, False)  # N set, V clear: lt holds
    states = [(0x104, negative), (0x106, negative)]
    outcomes, failures = oc.predicated_outcomes(conditions, states, {0x104: 1, 0x106: 1})
    assert outcomes == {0x104: {"executed"}, 0x106: {"skipped"}} and failures == []
    # The single-step run reached an instruction other times than the block trace did.
    _, failures = oc.predicated_outcomes(conditions, states, {0x104: 2, 0x106: 1})
    assert failures == ["0x104 reached 1 times single-stepped, 2 in the block trace"]


# Verifies: SSP-BLD-11
def test_the_exceptions_file_is_read_for_its_processor(tmp_path):
    path = tmp_path / "exceptions.txt"
    path.write_text("# comment\n\nm4f | f+0x2 | beq.n | taken | f.rs:1 | why |x| < 1\nppc | g+0x4 | beq | taken | g.rs:2 | OPEN\n")
    assert oc.read_exceptions(str(path), "m4f") == [
        dict(line=3, where="f+0x2", instruction="beq.n", never="taken", source="f.rs:1", open=False)]
    path.write_text("m4f | f+0x2 | beq.n | taken | f.rs:1\n")
    with pytest.raises(ValueError):
        oc.read_exceptions(str(path), "m4f")


# Verifies: SSP-BLD-11
@pytest.mark.skipif(shutil.which("gcc") is None or shutil.which("ar") is None, reason="needs gcc and ar")
def test_a_changed_byte_of_the_archive_code_in_the_image_fails(tmp_path):
    """A real archive and link (the host's gcc): the image matches, relocated bytes aside;
    one byte changed that no relocation patches is a mismatch."""
    (tmp_path / "lib.c").write_text("extern int g; int f(int x) { return x * 3 + g; }\n"
                                    "const double k[2] = {1.5, 2.5};\n")
    (tmp_path / "main.c").write_text("int g = 1; int f(int); extern const double k[2];\n"
                                     "void _start(void) { for (;;) { g = f(g) + (int)k[1]; } }\n")
    run = lambda *c: subprocess.run(c, cwd=tmp_path, check=True, capture_output=True)
    run("gcc", "-O2", "-fno-pie", "-ffunction-sections", "-fdata-sections", "-c", "lib.c")
    run("ar", "rc", "liblib.a", "lib.o")
    run("gcc", "-O2", "-fno-pie", "-no-pie", "-nostdlib", "-static", "-Wl,-Map=image.map", "main.c", "liblib.a",
        "-o", "image")
    sections = [s for s in input_sections(str(tmp_path / "image.map"))
                if s.archive == "liblib.a" and s.output in (".text", ".rodata")]
    assert {s.name for s in sections} >= {".text.f", ".rodata.k"}
    members = oc.archive_members(str(tmp_path / "liblib.a"))
    data = bytearray((tmp_path / "image").read_bytes())
    text, rodata, mismatches = oc.compare_with_archive(oc.Elf(bytes(data)), members, sections)
    assert mismatches == [] and text > 0 and rodata == 16

    image = oc.Elf(bytes(data))
    function = next(s for s in sections if s.name == ".text.f")
    member = oc.Elf(members["lib.o"])
    index = member.names.index(".text.f")
    patched = {b for start, end in member.patched(index) for b in range(start, end)}
    offset = next(b for b in range(function.size) if b not in patched)
    file_offset = next(s[4] + function.address - s[3] for s in image.sections
                       if s[1] == 1 and s[3] <= function.address < s[3] + s[5])
    data[file_offset + offset] ^= 0xFF
    _, _, mismatches = oc.compare_with_archive(oc.Elf(bytes(data)), members, sections)
    assert len(mismatches) == 1 and ".text.f" in mismatches[0]
