"""tests/cross/stack_bound.py on code written here: the bound it computes from frames and
calls, and its refusals (recursion, a call through a register, a stack-pointer change by a
register). The disassembly is given by a stand-in for objdump; the exports are read from a
real archive, compiled here."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

CODE = {
    "SunSafePoint_update": ["push\t{r4, r5, lr}", "sub\tsp, #16", "bl\t2000 <helper>", "pop\t{r4, r5, pc}"],
    "helper": ["push\t{r4, lr}", "vpush\t{d8-d9}", "sub.w\tsp, sp, #8", "bl\t3000 <leaf>", "pop\t{r4, pc}"],
    "leaf": ["sub\tsp, #4", "add\tsp, #4", "bx\tlr"],
}


def bound(tmp_path: Path, code: dict) -> subprocess.CompletedProcess:
    lines = []
    for address, (name, instructions) in zip(range(0x1000, 0x10000, 0x1000), code.items()):
        lines.append(f"\n{address:08x} <{name}>:")
        lines += [f"    {address + 2 * i:x}:\t{instruction}" for i, instruction in enumerate(instructions)]
    (tmp_path / "disassembly.txt").write_text("\n".join(lines) + "\n")
    objdump = tmp_path / "objdump"
    objdump.write_text(f"#!/bin/sh\ncat {tmp_path / 'disassembly.txt'}\n")
    objdump.chmod(0o755)
    (tmp_path / "exports.c").write_text("int SunSafePoint_update(void) { return 0; }\n")
    subprocess.run(["cc", "-c", "exports.c", "-o", "exports.o"], cwd=tmp_path, check=True)
    subprocess.run(["ar", "rc", "libsunsafepoint.a", "exports.o"], cwd=tmp_path, check=True)
    script = ROOT / "tests" / "cross" / "stack_bound.py"
    return subprocess.run(
        [sys.executable, str(script), str(objdump), "exports.o", "libsunsafepoint.a"],
        cwd=tmp_path, capture_output=True, text=True,
    )


# Verifies: SSP-DET-5
def test_the_bound_is_each_frame_on_the_deepest_chain(tmp_path):
    result = bound(tmp_path, CODE)
    assert result.returncode == 0, result.stdout
    # 12 + 16 for the export, 8 + 16 + 8 for helper, 4 for leaf
    assert "SunSafePoint_update: 64 bytes, 3 functions, deepest SunSafePoint_update (28) -> helper (32) -> leaf (4)" in result.stdout


# Verifies: SSP-DET-5
@pytest.mark.parametrize(
    "seeded, named",
    [
        ({"leaf": ["bl\t1000 <SunSafePoint_update>", "bx\tlr"]}, "recursion: SunSafePoint_update -> helper -> leaf -> SunSafePoint_update"),
        ({"leaf": ["blx\tr3", "bx\tlr"]}, "a call or jump through a register (blx r3)"),
        ({"leaf": ["sub\tsp, sp, r3", "bx\tlr"]}, "a stack-pointer change by a register (sub sp, sp, r3)"),
        ({"helper": ["push\t{r4, lr}", "bl\t9000 <missing>", "pop\t{r4, pc}"]}, "calls missing, which the image does not hold"),
    ],
)
def test_each_unbounded_construct_fails(tmp_path, seeded, named):
    result = bound(tmp_path, {**CODE, **seeded})
    assert result.returncode == 1
    assert f"FAIL {named}" in result.stdout
