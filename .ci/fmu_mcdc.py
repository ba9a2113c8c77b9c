"""MC/DC of the FMUs' C per file, from `llvm-cov show --show-mcdc` and `llvm-cov report`.

Usage: python3 .ci/fmu_mcdc.py MCDC_TXT REPORT_TXT VERIFICATION_MD SOURCE...

MCDC_TXT (`llvm-cov show --show-mcdc`) lists every decision of two or more conditions that
clang's -fcoverage-mcdc instruments, with each condition's independence pair covered or not.
A decision that appears more than once (a header's, once per FMU that includes it, or a file
compiled into both FMUs) has a condition shown when any of its listings shows it. REPORT_TXT
(`llvm-cov report --show-branch-summary`) gives the branch outcomes per file.

The rows of the tables under a heading with "Justified exceptions" in VERIFICATION_MD whose
source is one of the SOURCEs, `| fmu/FILE.c | `LINE:COLUMN` Cn ... | reason |` (the decision's
start as llvm-cov names it, and the condition), are counted apart, as excepted; a row naming a
condition that is shown, or that no decision has, fails (the table stays true). The table
parser is .ci/structural_coverage.py's, whose rows for the Rust sources are ignored here.

Prints one row per source (conditions shown of those instrumented, excepted, branch outcomes
covered) and a total; exits non-zero unless every condition outside the exceptions is shown.
"""

import os
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from structural_coverage import percent, read_exceptions  # noqa: E402


def read_conditions(path: Path) -> dict:
    """{source (relative): {(decision "line:col", condition number): shown}}."""
    conditions, current, decision = {}, None, None
    for line in path.read_text().splitlines():
        if re.match(r"^\S.*\.(c|h):$", line):
            current = os.path.relpath(line.rstrip(":"))
        m = re.search(r"MC/DC Decision Region \((\d+:\d+)\)", line)
        if m:
            decision = m.group(1)
        m = re.search(r"C(\d+)-Pair: (not covered|covered)", line)
        if m:
            key = (decision, int(m.group(1)))
            shown = conditions.setdefault(current, {})
            shown[key] = shown.get(key, False) or m.group(2) == "covered"
    return conditions


def read_branches(path: Path) -> dict:
    """{base name: (branch outcomes covered, total)} from the report's Branches columns."""
    branches = {}
    for line in path.read_text().splitlines():
        cells = line.split()
        if len(cells) == 16 and re.search(r"\.(c|h)$", cells[0]):
            # The file, then three columns (count, missed, cover) each for regions,
            # functions, lines, branches and MC/DC conditions: the branches are 10 and 11.
            total, missed = int(cells[10]), int(cells[11])
            branches[os.path.basename(cells[0])] = (total - missed, total)
    return branches


def exception_key(cell: str):
    m = re.match(r"`?(\d+:\d+)`?\s+C(\d+)\b", cell)
    return (m.group(1), int(m.group(2))) if m else None


def main() -> int:
    mcdc, report, doc = Path(sys.argv[1]), Path(sys.argv[2]), Path(sys.argv[3])
    sources = sys.argv[4:]
    conditions, branches = read_conditions(mcdc), read_branches(report)
    exceptions = [(file, cell) for file, cell, _ in read_exceptions(doc) if file in sources]
    failed = False
    excepted_keys = {}
    for file, cell in exceptions:
        key = exception_key(cell)
        if key is None:
            print(f"{doc}: exception `{cell}` in {file}: not of the form `LINE:COLUMN` Cn")
            failed = True
        elif conditions.get(file, {}).get(key, True):
            print(f"{doc}: exception `{cell}` in {file} excepts nothing: no such decision, or the condition is shown")
            failed = True
        else:
            excepted_keys.setdefault(file, set()).add(key)
    width = max(len(s) for s in sources)
    print(f"{'file':<{width}}  {'MC/DC conditions':>16}  excepted  {'branch outcomes':>15}  not shown")
    totals = [0, 0, 0, 0, 0]
    for source in sources:
        shown = conditions.get(source, {})
        excepted = excepted_keys.get(source, set())
        missing = sorted((k for k, v in shown.items() if not v and k not in excepted),
                         key=lambda k: ([int(x) for x in k[0].split(":")], k[1]))
        counted = len(shown) - len(excepted)
        covered = counted - len(missing)
        b = branches.get(os.path.basename(source), (0, 0))
        for i, value in enumerate((covered, counted, len(excepted), *b)):
            totals[i] += value
        print(f"{source:<{width}}  {f'{covered}/{counted}':>16}  {len(excepted) or '-':>8}  {f'{b[0]}/{b[1]}':>15}  "
              + (", ".join(f"{d} C{n}" for d, n in missing) or "-"))
        failed = failed or bool(missing)
    print(f"{'total':<{width}}  {f'{totals[0]}/{totals[1]}':>16}  {totals[2] or '-':>8}  "
          f"{f'{totals[3]}/{totals[4]}':>15}")
    print(f"MC/DC conditions {percent(totals[0], totals[1])}, branch outcomes {percent(totals[3], totals[4])}; "
          f"excepted conditions ({doc}, \"Justified exceptions\"): {totals[2]}")
    if failed:
        print("FAIL: every MC/DC condition of the FMUs' C must be shown or a justified exception", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
