"""The coverage gates fail on seeded defects: .ci/structural_coverage.py on an unexecuted
region, branch outcome or line and on a stale exception; .ci/mcdc_decisions.py on a decision
added, a named test gone and a stale row. Each runs on a scratch source with coverage data
written here, so the expected verdict is known exactly.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

SOURCE = """\
pub fn sign(x: i32) -> i32 {
    if x > 0 { 1 } else { 2 }
}

pub fn spare() -> i32 {
    3
}
"""

EXCEPTIONS = """\
### Rust: regions, lines, branches, conditions

| source | regions | lines | branch outcomes | condition outcomes | excepted |
|---|---|---|---|---|---|
{figures}

### Justified exceptions

| source | function | reason |
|---|---|---|
{rows}
"""
# The figures of the run where everything ran.
FIGURES = "| `lib.rs` | 4/4 | 6/6 | 2/2 | 0/0 | - |\n| **total** | 4/4 | 6/6 | 2/2 | 0/0 | - |"


def run_gate(script: str, cwd: Path, *arguments: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, str(ROOT / ".ci" / script), *arguments], cwd=cwd, capture_output=True, text=True
    )


def structural(tmp_path: Path, region_counts, branch_counts=(3, 2), line_counts=None, exceptions=(), figures=FIGURES):
    """Runs the gate on lib.rs (SOURCE) with the given counts: regions as in
    `regions` below, the `if`'s branch region (true, false), lines {number: hits}."""
    (tmp_path / "lib.rs").write_text(SOURCE)
    source = str((tmp_path / "lib.rs").resolve())
    lines = line_counts or {1: 5, 2: 5, 3: 5, 5: 1, 6: 1, 7: 1}
    (tmp_path / "lcov.info").write_text(
        f"SF:{source}\n" + "".join(f"DA:{n},{hits}\n" for n, hits in lines.items()) + "end_of_record\n"
    )
    regions = [
        # sign: the body, the true arm, the false arm (the last two on one line)
        ([1, 28, 3, 2], "sign"),
        ([2, 14, 2, 19], "sign"),
        ([2, 27, 2, 32], "sign"),
        ([5, 22, 7, 2], "spare"),
    ]
    functions = {}
    for (span, name), count in zip(regions, region_counts):
        function = functions.setdefault(name, {"name": name, "filenames": [source], "regions": [], "branches": []})
        function["regions"].append([*span, count, 0, 0, 0])
    functions["sign"]["branches"].append([2, 8, 2, 13, *branch_counts, 0, 0, 4])
    export = {"data": [{"functions": list(functions.values())}]}
    (tmp_path / "coverage.json").write_text(json.dumps(export))
    (tmp_path / "verification.md").write_text(EXCEPTIONS.format(rows="\n".join(exceptions), figures=figures))
    return run_gate("structural_coverage.py", tmp_path, "lcov.info", "coverage.json", "verification.md", "lib.rs")


# Verifies: SSP-BLD-10
def test_structural_gate_passes_when_everything_ran(tmp_path):
    result = structural(tmp_path, (5, 3, 2, 1))
    assert result.returncode == 0, result.stdout + result.stderr
    assert "regions 100.00 %" in result.stdout


# Verifies: SSP-BLD-10
def test_structural_gate_fails_on_an_unexecuted_region_of_an_executed_line(tmp_path):
    # Line 2 ran (its lcov count is 5) but its false arm never did: only regions see it.
    result = structural(tmp_path, (5, 5, 0, 1), branch_counts=(5, 0))
    assert result.returncode == 1
    assert "region 2:27" in result.stdout and "branch 2:8 never false" in result.stdout


# Verifies: SSP-BLD-10
def test_structural_gate_fails_on_an_unexecuted_line(tmp_path):
    result = structural(tmp_path, (5, 3, 2, 0), line_counts={1: 5, 2: 5, 3: 5, 5: 0, 6: 0, 7: 0})
    assert result.returncode == 1
    assert "line 6" in result.stdout and "region 5:22" in result.stdout


# Verifies: SSP-BLD-10
def test_structural_gate_fails_when_the_committed_figures_are_not_the_run_s(tmp_path):
    result = structural(tmp_path, (5, 3, 2, 1), figures=FIGURES.replace("6/6 | 2/2", "6/6 | 3/3", 1))
    assert result.returncode == 1
    assert "is not this run's" in result.stdout and "| `lib.rs` | 4/4 | 6/6 | 2/2 | 0/0 | - |" in result.stdout


# Verifies: SSP-BLD-10
def test_structural_gate_excepts_a_listed_function_and_fails_when_the_exception_is_stale(tmp_path):
    row = "| `lib.rs` | `spare` | not reachable from the API |"
    excepted = "| `lib.rs` | 3/3 | 3/3 | 2/2 | 0/0 | 4 |\n| **total** | 3/3 | 3/3 | 2/2 | 0/0 | 4 |"
    unreached = structural(
        tmp_path, (5, 3, 2, 0), line_counts={1: 5, 2: 5, 3: 5, 5: 0, 6: 0, 7: 0}, exceptions=[row], figures=excepted
    )
    assert unreached.returncode == 0, unreached.stdout + unreached.stderr
    stale = structural(tmp_path, (5, 3, 2, 1), exceptions=[row])
    assert stale.returncode == 1
    assert "exception `spare` in lib.rs excepts nothing" in stale.stdout


DECISIONS = """\
### Decisions shown by named tests

| source | decision | tests | independence pairs |
|---|---|---|---|
{rows}
"""

BOOLEANS = """\
fn ready() -> bool { true }
fn armed() -> bool { false }
pub fn go() -> i32 {
    if ready() {
        1
    } else {
        2
    }
}
"""

TESTS = """\
#[test]
fn ready_and_armed_each_flip_go() {}
"""


def decisions(tmp_path: Path, source: str, rows=()):
    (tmp_path / "lib.rs").write_text(source)
    (tmp_path / "pairs.rs").write_text(TESTS)
    (tmp_path / "verification.md").write_text(DECISIONS.format(rows="\n".join(rows)))
    return run_gate("mcdc_decisions.py", tmp_path, "verification.md", "lib.rs")


ROW = "| `lib.rs` | `ready() & armed()` | `{test}` | each alone false → false |"


# Verifies: SSP-BLD-10
def test_decision_gate_passes_decisions_of_one_condition(tmp_path):
    result = decisions(tmp_path, BOOLEANS)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "1: 1" in result.stdout


# Verifies: SSP-BLD-10
@pytest.mark.parametrize("operator", ["&", "|"])
def test_decision_gate_fails_on_an_added_decision_without_short_circuit(tmp_path, operator):
    result = decisions(tmp_path, BOOLEANS.replace("if ready() {", f"if ready() {operator} armed() {{"))
    assert result.returncode == 1
    assert "NOT SPLIT AND NOT SHOWN" in result.stdout


# Verifies: SSP-BLD-10
def test_decision_gate_takes_a_row_whose_tests_exist_and_fails_when_one_is_gone(tmp_path):
    source = BOOLEANS.replace("if ready() {", "if ready() & armed() {")
    shown = decisions(tmp_path, source, [ROW.format(test="pairs.rs::ready_and_armed_each_flip_go")])
    assert shown.returncode == 0, shown.stdout + shown.stderr
    gone = decisions(tmp_path, source, [ROW.format(test="pairs.rs::a_test_that_was_removed")])
    assert gone.returncode == 1
    assert "no such test: pairs.rs::a_test_that_was_removed" in gone.stdout


# Verifies: SSP-BLD-10
def test_decision_gate_fails_on_a_row_whose_decision_is_gone(tmp_path):
    result = decisions(tmp_path, BOOLEANS, [ROW.format(test="pairs.rs::ready_and_armed_each_flip_go")])
    assert result.returncode == 1
    assert "matches no decision that needs it" in result.stdout


def mir_decisions(tmp_path: Path, source: str, rows=()):
    """The decision gate on lib.rs with its MIR, as rustc writes it for the coverage stage."""
    (tmp_path / "lib.rs").write_text(source)
    (tmp_path / "pairs.rs").write_text(TESTS)
    (tmp_path / "verification.md").write_text(DECISIONS.format(rows="\n".join(rows)))
    subprocess.run(
        ["rustc", "--edition=2021", "--crate-type=lib", "--emit=mir=lib.mir", "-Zmir-include-spans=on", "lib.rs"],
        cwd=tmp_path, check=True, env={**os.environ, "RUSTC_BOOTSTRAP": "1"},
    )
    return run_gate("mcdc_decisions.py", tmp_path, "verification.md", "lib.rs", "--mir", "lib.mir")


# Each decision below hides several conditions where neither short circuit nor a branch
# region shows them: the compiler's MIR does, by type.
HIDDEN = {
    "& between two boolean locals": "let (fa, fb) = (x > 0, x < 9);\n    if fa & fb { 1 } else { 2 }",
    "| into a local": "let (fa, fb) = (x > 0, x < 9);\n    let either = fa | fb;\n    if either { 1 } else { 2 }",
    "^ between booleans": "if (x > 0) ^ (x < 9) { 1 } else { 2 }",
    "& in a closure": "let both = |a: bool, b: bool| a & b;\n    if both(x > 0, x < 9) { 1 } else { 2 }",
    "a range's contains": "if (1..9).contains(&x) { 1 } else { 2 }",
    "all over an iterator": "if [x, x + 1].iter().all(|v| *v > 0) { 1 } else { 2 }",
    "a bitwise or of two values": "let y = x * 3;\n    if (x | y) < 16 { 1 } else { 2 }",
    "an unsigned range test": "if (x as u32).wrapping_sub(3) < 5 { 1 } else { 2 }",
}


# Verifies: SSP-BLD-10
@pytest.mark.parametrize("name", sorted(HIDDEN))
def test_decision_gate_finds_in_the_mir_what_the_source_reader_cannot(tmp_path, name):
    plain = mir_decisions(tmp_path, "pub fn f(x: i32) -> i32 {\n    if x > 0 { 1 } else { 2 }\n}\n")
    assert plain.returncode == 0, plain.stdout + plain.stderr
    result = mir_decisions(tmp_path, f"pub fn f(x: i32) -> i32 {{\n    {HIDDEN[name]}\n}}\n")
    assert result.returncode == 1, result.stdout
    assert "MIR: " in result.stdout or "only the MIR finds" in result.stdout


# Verifies: SSP-BLD-10
def test_decision_gate_fails_on_a_source_decision_no_variant_compiles(tmp_path):
    source = "pub fn f(x: i32) -> i32 {\n    if x > 0 { 1 } else { 2 }\n}\n#[cfg(any())]\npub fn g(x: i32) -> i32 {\n    if x > 3 { 1 } else { 2 }\n}\n"
    result = mir_decisions(tmp_path, source)
    assert result.returncode == 1
    assert "lib.rs:6: an `if` or `while` of the source with no branch in the MIR" in result.stdout
