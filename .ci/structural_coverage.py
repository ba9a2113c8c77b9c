"""Region, line, branch and condition coverage of the named Rust sources, from `llvm-cov export`.

Usage: python3 .ci/structural_coverage.py LCOV_FILE JSON_FILE VERIFICATION_MD SOURCE...

LCOV_FILE (`llvm-cov export --format=lcov`) gives the lines: a line counts when llvm-cov gives
it an execution count (a `DA:` record). JSON_FILE (`llvm-cov export --format=text`) gives the
branch regions that rustc's `-Zcoverage-options=condition` makes: one per `if`/`while`/match
guard decision and one per operand of `&&` and `||`. Each region has two outcomes (true and
false), summed over every test executable and every instantiation of its function. A region
next to an `&&` or `||` is a condition of a lazy boolean; any other is a branch (a decision
of one condition). JSON_FILE also gives the code regions: the spans of code that run
together (a `?` exit, each arm of a match, each operand of a lazy boolean is one of its own,
whatever line it shares), each executed or not, summed the same way.

Excluded: a file's unit-test module (`#[cfg(test)]` followed by `mod tests {`, up to its
closing `}` in column 0, as rustfmt writes it): test code, not the library.

The table under the heading "Justified exceptions" in VERIFICATION_MD, rows
`| SOURCE | function | reason |`, names functions the tests cannot reach through the API;
whatever is not covered inside them is counted apart, as excepted, and a row that excepts
nothing fails (the table stays true). A source that the report does not name is listed with
0 lines if it holds no `fn` outside its test module (declarations only), as excepted if every
such `fn` is in the table, and fails otherwise.

Prints one row per source and a total; exits non-zero unless every region, line, branch
outcome and condition outcome outside the exceptions was executed, and unless the table under
the heading "Rust: regions, lines, branches, conditions" in VERIFICATION_MD holds this run's
figures (it prints the table to commit where it does not).
"""

import json
import re
import sys
from pathlib import Path


def test_module_lines(source: Path) -> range:
    lines = source.read_text().splitlines()
    for i in range(len(lines) - 1):
        if lines[i].strip() == "#[cfg(test)]" and re.fullmatch(r"(pub(\(crate\))? )?mod tests \{", lines[i + 1]):
            for j in range(i + 2, len(lines)):
                if lines[j] == "}":
                    return range(i + 1, j + 2)
            sys.exit(f"{source}: no closing brace of `mod tests` in column 0")
    return range(0)


def function_spans(source: Path, excluded: range) -> dict:
    """{name: range of lines} of each `fn` outside the test module (brace matching)."""
    lines = source.read_text().splitlines()
    spans = {}
    for n, text in enumerate(lines, 1):
        m = re.search(r"\bfn\s+([A-Za-z_][A-Za-z0-9_]*)", text)
        if not m or n in excluded or text.lstrip().startswith("//") or text.rstrip().endswith(";"):
            continue  # no function, test code, a comment, or a declaration without a body
        depth, opened = 0, False
        for end in range(n, len(lines) + 1):
            code = re.sub(r"//.*", "", lines[end - 1])
            depth += code.count("{") - code.count("}")
            opened = opened or "{" in code
            if opened and depth <= 0 or (not opened and code.rstrip().endswith(";")):
                break
        spans.setdefault(m.group(1), range(n, end + 1))
    return spans


def read_lcov(path: Path) -> dict:
    counts, current = {}, None
    for line in path.read_text().splitlines():
        if line.startswith("SF:"):
            current = counts.setdefault(str(Path(line[3:]).resolve()), {})
        elif line.startswith("DA:") and current is not None:
            number, hits = line[3:].split(",")[:2]
            current[int(number)] = current.get(int(number), 0) + int(hits)
        elif line == "end_of_record":
            current = None
    return counts


def read_branches(path: Path) -> dict:
    """{file: {(line, col, end_line, end_col): [true_count, false_count]}}, summed."""
    data = json.loads(path.read_text())["data"][0]
    regions = {}
    for function in data["functions"]:
        for line, col, end_line, end_col, true_count, false_count, file_id, _, _ in function["branches"]:
            key = str(Path(function["filenames"][file_id]).resolve())
            outcome = regions.setdefault(key, {}).setdefault((line, col, end_line, end_col), [0, 0])
            outcome[0] += true_count
            outcome[1] += false_count
    return regions


# The heading of VERIFICATION_MD's table of this run's figures, which must be the run's.
TABLE_HEADING = "Rust: regions, lines, branches, conditions"
CODE_REGION = 0  # llvm-cov's RegionKind: the other kinds are expansions, skipped, gaps, branches


def read_code_regions(path: Path) -> dict:
    """{file: {(line, col, end_line, end_col): execution count}}, summed."""
    data = json.loads(path.read_text())["data"][0]
    regions = {}
    for function in data["functions"]:
        for line, col, end_line, end_col, count, file_id, _, kind in function["regions"]:
            if kind != CODE_REGION:
                continue
            key = str(Path(function["filenames"][file_id]).resolve())
            spans = regions.setdefault(key, {})
            spans[(line, col, end_line, end_col)] = spans.get((line, col, end_line, end_col), 0) + count
    return regions


def is_condition(lines: list, region) -> bool:
    """Whether the region is an operand of `&&` or `||` (text next to it, either side)."""
    line, col, end_line, end_col = region
    after = lines[end_line - 1][end_col - 1:] + " " + " ".join(lines[end_line:end_line + 2])
    before = " ".join(lines[max(0, line - 3):line - 1]) + " " + lines[line - 1][: col - 1]
    return after.lstrip().startswith(("&&", "||")) or before.rstrip().endswith(("&&", "||"))


def table_cells(doc: Path, heading: str) -> list:
    """The cells of each body row (three cells or more) of the table under the heading that
    contains `heading`; the header row (first cell `source`) and the rule left out. `\\|` in a
    cell is a `|` of its text."""
    rows, inside = [], False
    for line in doc.read_text().splitlines():
        if line.startswith("#"):
            inside = heading in line
            continue
        if inside and line.startswith("|") and not re.match(r"^\|\s*-", line):
            # A cell may hold `\|` (a `|` of code, escaped for Markdown).
            cells = [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line.strip().strip("|"))]
            if len(cells) >= 3 and cells[0] != "source":
                rows.append(cells)
    return rows


def read_exceptions(doc: Path) -> list:
    return [(c[0].strip("`"), c[1].strip("`"), c[2]) for c in table_cells(doc, "Justified exceptions")]


def percent(covered: int, total: int) -> str:
    return f"{100.0 * covered / total:6.2f} %" if total else "     - "


def main() -> int:
    lcov, report, doc = Path(sys.argv[1]), Path(sys.argv[2]), Path(sys.argv[3])
    sources = [Path(s) for s in sys.argv[4:]]
    line_counts, branch_counts, region_counts = read_lcov(lcov), read_branches(report), read_code_regions(report)
    exceptions = read_exceptions(doc)
    used_exceptions = set()
    width = max(len(str(s)) for s in sources)
    print(f"{'file':<{width}}  {'regions':>11}  {'lines':>11}  {'branch outcomes':>15}  {'condition outcomes':>18}  excepted  missed")
    rows = []  # the figures as the table of VERIFICATION_MD shows them
    totals = {"regions": [0, 0], "lines": [0, 0], "branches": [0, 0], "conditions": [0, 0], "excepted": 0}
    failed = False
    for source in sources:
        key = str(source.resolve())
        excluded = test_module_lines(source)
        spans = function_spans(source, excluded)
        excepted_functions = {name for file, name, _ in exceptions if file == str(source) and name in spans}
        for index, (file, name, _) in enumerate(exceptions):
            if file == str(source) and name not in spans:
                print(f"{doc}: exception `{name}` in {file}: no such function")
                failed = True

        excepting = set()

        def excepted_line(n: int) -> bool:
            names = [name for name in excepted_functions if n in spans[name]]
            excepting.update(names)
            return bool(names)

        if key not in line_counts:
            unlisted = sorted(set(spans) - excepted_functions)
            if unlisted:
                print(f"{str(source):<{width}}  has functions but is not in the coverage report: {', '.join(unlisted)}")
                failed = True
                continue
            for index, (file, name, _) in enumerate(exceptions):
                if file == str(source):
                    used_exceptions.add(index)
            # Not built for the tests at all: the code lines of the excepted functions.
            text_lines = source.read_text().splitlines()
            excepted = sum(
                1
                for n, text in enumerate(text_lines, 1)
                if excepted_line(n) and text.strip() and not text.strip().startswith(("//", "#["))
            )
            print(f"{str(source):<{width}}  {'0/0':>11}  {'0/0':>11}  {'0/0':>15}  {'0/0':>18}  {excepted or '-':>8}  -")
            rows.append([f"`{source}`", "0/0", "0/0", "0/0", "0/0", str(excepted or "-")])
            totals["excepted"] += excepted
            continue
        text_lines = source.read_text().splitlines()
        missed, excepted = [], 0
        lines = {n: hits for n, hits in line_counts[key].items() if n not in excluded}
        covered_lines = 0
        for n, hits in sorted(lines.items()):
            if hits > 0:
                covered_lines += 1
            elif excepted_line(n):
                excepted += 1
            else:
                missed.append(f"line {n}")
        counted_lines = len(lines) - excepted
        regions = [0, 0]
        for (line, col, _, _), count in sorted(region_counts.get(key, {}).items()):
            if line in excluded:
                continue
            if count > 0:
                regions[0] += 1
                regions[1] += 1
            elif excepted_line(line):
                excepted += 1
            else:
                regions[1] += 1
                missed.append(f"region {line}:{col}")
        outcomes = {"branches": [0, 0], "conditions": [0, 0]}
        for region, (true_count, false_count) in sorted(branch_counts.get(key, {}).items()):
            if region[0] in excluded:
                continue
            kind = "conditions" if is_condition(text_lines, region) else "branches"
            for value, count in (("true", true_count), ("false", false_count)):
                if count > 0:
                    outcomes[kind][0] += 1
                    outcomes[kind][1] += 1
                elif excepted_line(region[0]):
                    excepted += 1
                else:
                    outcomes[kind][1] += 1
                    missed.append(f"{kind.removesuffix('es').removesuffix('s')} {region[0]}:{region[1]} never {value}")
        for index, (file, name, _) in enumerate(exceptions):
            if file == str(source) and name in excepted_functions and name in excepting:
                used_exceptions.add(index)
        totals["regions"][0] += regions[0]
        totals["regions"][1] += regions[1]
        totals["lines"][0] += covered_lines
        totals["lines"][1] += counted_lines
        for kind in ("branches", "conditions"):
            totals[kind][0] += outcomes[kind][0]
            totals[kind][1] += outcomes[kind][1]
        totals["excepted"] += excepted
        b, c = outcomes["branches"], outcomes["conditions"]
        rows.append([f"`{source}`", f"{regions[0]}/{regions[1]}", f"{covered_lines}/{counted_lines}", f"{b[0]}/{b[1]}",
                     f"{c[0]}/{c[1]}", str(excepted or "-")])
        print(
            f"{str(source):<{width}}  {f'{regions[0]}/{regions[1]}':>11}  {f'{covered_lines}/{counted_lines}':>11}  {f'{b[0]}/{b[1]}':>15}  "
            f"{f'{c[0]}/{c[1]}':>18}  {excepted or '-':>8}  " + (", ".join(missed) or "-")
        )
        failed = failed or bool(missed)
    for index, (file, name, _) in enumerate(exceptions):
        if index not in used_exceptions and any(str(s) == file for s in sources):
            print(f"{doc}: exception `{name}` in {file} excepts nothing: everything in it is covered")
            failed = True
    region_total, line_total = totals["regions"], totals["lines"]
    branch_total, condition_total = totals["branches"], totals["conditions"]
    print(
        f"{'total':<{width}}  {f'{region_total[0]}/{region_total[1]}':>11}  {f'{line_total[0]}/{line_total[1]}':>11}  {f'{branch_total[0]}/{branch_total[1]}':>15}  "
        f"{f'{condition_total[0]}/{condition_total[1]}':>18}  {totals['excepted'] or '-':>8}"
    )
    print(
        f"regions {percent(*region_total)}, lines {percent(*line_total)}, branch outcomes {percent(*branch_total)}, condition outcomes "
        f"{percent(*condition_total)}; excepted lines and outcomes ({doc}, \"Justified exceptions\"): {totals['excepted']}"
    )
    rows.append(["**total**"] + [f"{t[0]}/{t[1]}" for t in (region_total, line_total, branch_total, condition_total)]
                + [str(totals["excepted"] or "-")])
    if table_cells(doc, TABLE_HEADING) != rows:
        print(f'{doc}: the table under "{TABLE_HEADING}" is not this run\'s; this run\'s:')
        print("| source | regions | lines | branch outcomes | condition outcomes | excepted |\n|---|---|---|---|---|---|")
        print("\n".join("| " + " | ".join(row) + " |" for row in rows))
        failed = True
    if failed:
        print("FAIL: 100 % of the regions, lines, branch outcomes and condition outcomes is required", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
