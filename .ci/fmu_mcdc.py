"""MC/DC of the FMUs' C per file, from `llvm-cov show --show-mcdc --show-branches=count`.

Usage: python3 .ci/fmu_mcdc.py MCDC_TXT REPORT_TXT VERIFICATION_MD SOURCE...

clang's -fcoverage-mcdc instruments each decision of two or more conditions; MCDC_TXT lists
each of its conditions with its independence pair covered or not. A decision listed more
than once (a file compiled into both FMUs) has a condition shown when any listing shows it.
A decision of one condition is covered to MC/DC when both of its outcomes were taken: MCDC_TXT
lists every branch (each `if`, loop, `?:` and each operand of `&&`/`||`) with its true and
false counts, once per macro expansion, and names those never taken; REPORT_TXT (`llvm-cov
report --show-branch-summary`) gives the branch outcomes per file, the figures printed.

The rows of the tables under a heading with "Justified exceptions" in VERIFICATION_MD whose
source is one of the SOURCEs name what the tests cannot reach: `| fmu/FILE.c | `LINE:COLUMN` Cn
... | reason |` a condition of the decision that starts there, `| fmu/FILE.c | `LINE:COLUMN`
true ... | reason |` (or false) a branch outcome; they are counted apart, as excepted. A row
naming what is covered, or what does not exist, fails (the table stays true). The table parser
is .ci/structural_coverage.py's, whose rows for the Rust sources are ignored here.

Prints one row per source (lines executed, from REPORT_TXT, besides) and a total; exits
non-zero unless every condition and branch outcome outside the exceptions is covered.
"""

import os
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from structural_coverage import percent, read_exceptions  # noqa: E402


def sort_key(key):
    line, column = key[0].split(":")
    return int(line), int(column), str(key[1])


def read_listing(path: Path):
    """({source: {(decision, condition number): shown}},
    {source: {(branch, "true"/"false"): [count of each listing]}})."""
    conditions, branches, current, decision = {}, {}, None, None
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
        m = re.search(r"Branch \((\d+:\d+)\): \[True: ([\d.]+k?), False: ([\d.]+k?)\]", line)
        if m:
            for outcome, count in (("true", m.group(2)), ("false", m.group(3))):
                branches.setdefault(current, {}).setdefault((m.group(1), outcome), []).append(count != "0")
    return conditions, branches


def read_report(path: Path) -> dict:
    """{base name: (branch outcomes, missed, lines, missed)} from the report."""
    figures = {}
    for line in path.read_text().splitlines():
        cells = line.split()
        if len(cells) == 16 and re.search(r"\.(c|h)$", cells[0]):
            # The file, then three columns (count, missed, cover) each for regions,
            # functions, lines, branches and MC/DC conditions.
            figures[os.path.basename(cells[0])] = tuple(int(cells[k]) for k in (10, 11, 7, 8))
    return figures


def exception_key(cell: str):
    m = re.match(r"`?(\d+:\d+)`?\s+(?:C(\d+)|(true|false))\b", cell)
    if not m:
        return None
    return (m.group(1), int(m.group(2))) if m.group(2) else (m.group(1), m.group(3))


def main() -> int:
    listing, report, doc = Path(sys.argv[1]), Path(sys.argv[2]), Path(sys.argv[3])
    sources = sys.argv[4:]
    conditions, branches = read_listing(listing)
    figures = read_report(report)
    failed = False
    excepted = {}
    for file, cell, _ in read_exceptions(doc):
        if file not in sources:
            continue
        key = exception_key(cell)
        if key is None:
            print(f"{doc}: exception `{cell}` in {file}: not `LINE:COLUMN` Cn, true or false")
            failed = True
        elif (conditions.get(file, {}).get(key, True) if isinstance(key[1], int)
              else all(branches.get(file, {}).get(key, [True]))):
            print(f"{doc}: exception `{cell}` in {file} excepts nothing: no such decision or branch, or it is covered")
            failed = True
        else:
            excepted.setdefault(file, set()).add(key)
    width = max(len(s) for s in sources)
    print(f"{'file':<{width}}  {'lines':>9}  {'MC/DC conditions':>16}  {'branch outcomes':>15}  excepted  not covered")
    totals = [0] * 7
    for source in sources:
        apart = excepted.get(source, set())
        shown = {k: v for k, v in conditions.get(source, {}).items() if k not in apart}
        outcomes = {k: v for k, v in branches.get(source, {}).items() if k not in apart}
        missing = [k for k, v in shown.items() if not v] + [k for k, v in outcomes.items() if not all(v)]
        excepted_outcomes = sum(v.count(False) for k, v in branches.get(source, {}).items() if k in apart)
        if source.endswith(".c") and os.path.basename(source) not in figures:
            print(f"{source}: no row in {report}: the tests measured nothing of it")
            failed = True
        total, missed, lines, missed_lines = figures.get(os.path.basename(source), (0, 0, 0, 0))
        if missed != excepted_outcomes and not missing:
            print(f"{source}: {missed} branch outcomes missed in {report}, {excepted_outcomes} excepted")
            failed = True
        excepted_conditions = sum(1 for k in apart if isinstance(k[1], int))
        row = (sum(shown.values()), len(shown), total - missed, total - excepted_outcomes,
               excepted_conditions + excepted_outcomes, lines - missed_lines, lines)
        totals = [t + r for t, r in zip(totals, row)]
        print(f"{source:<{width}}  {f'{row[5]}/{row[6]}':>9}  {f'{row[0]}/{row[1]}':>16}  {f'{row[2]}/{row[3]}':>15}  {row[4] or '-':>8}  "
              + (", ".join(f"{d} {'C' if isinstance(n, int) else ''}{n}" for d, n in sorted(missing, key=sort_key))
                 or "-"))
        failed = failed or bool(missing)
    print(f"{'total':<{width}}  {f'{totals[5]}/{totals[6]}':>9}  {f'{totals[0]}/{totals[1]}':>16}  {f'{totals[2]}/{totals[3]}':>15}  "
          f"{totals[4] or '-':>8}")
    print(f"MC/DC conditions {percent(totals[0], totals[1])}, branch outcomes {percent(totals[2], totals[3])}; "
          f"excepted conditions and branches ({doc}, \"Justified exceptions\"): {totals[4]}")
    if failed:
        print("FAIL: every MC/DC condition and branch outcome of the FMUs' C must be covered or a justified "
              "exception", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
