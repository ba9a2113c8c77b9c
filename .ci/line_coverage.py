"""Line coverage of the named Rust sources from an lcov file written by `llvm-cov export`.

Usage: python3 .ci/line_coverage.py LCOV_FILE SOURCE...

Prints one row per source (lines counted, covered, the numbers of those missed) and a
total, and exits non-zero unless every counted line was executed. A line counts when
llvm-cov gives it an execution count (a `DA:` record): llvm-cov's own choice of the lines
that hold code. The one exclusion is a file's unit-test module (`#[cfg(test)]` followed by
`mod tests {`, up to its closing `}` in column 0, as rustfmt writes it): test code, not the
library. A source that the report does not name is listed with 0 lines if it holds no `fn`
(declarations and derives only: llvm-cov has nothing to count there) and fails otherwise.
"""

import re
import sys
from pathlib import Path


def test_module_lines(source: Path) -> range:
    lines = source.read_text().splitlines()
    for i in range(len(lines) - 1):
        if lines[i].strip() == "#[cfg(test)]" and lines[i + 1] == "mod tests {":
            for j in range(i + 2, len(lines)):
                if lines[j] == "}":
                    return range(i + 1, j + 2)
            sys.exit(f"{source}: no closing brace of `mod tests` in column 0")
    return range(0)


def read_lcov(path: Path) -> dict:
    counts = {}
    current = None
    for line in path.read_text().splitlines():
        if line.startswith("SF:"):
            current = counts.setdefault(str(Path(line[3:]).resolve()), {})
        elif line.startswith("DA:") and current is not None:
            number, hits = line[3:].split(",")[:2]
            current[int(number)] = current.get(int(number), 0) + int(hits)
        elif line == "end_of_record":
            current = None
    return counts


def main() -> int:
    lcov, sources = Path(sys.argv[1]), [Path(s) for s in sys.argv[2:]]
    counts = read_lcov(lcov)
    width = max(len(str(s)) for s in sources)
    print(f"{'file':<{width}}  {'lines':>5}  {'covered':>7}  {'test module (not counted)':<25}  missed")
    total = covered = 0
    failed = False
    for source in sources:
        key = str(source.resolve())
        excluded = test_module_lines(source)
        if key not in counts:
            text = source.read_text().splitlines()
            if any(re.search(r"\bfn\b", t) for n, t in enumerate(text, 1) if n not in excluded):
                print(f"{str(source):<{width}}  has functions but is not in the coverage report")
                failed = True
                continue
        lines = {n: hits for n, hits in counts.get(key, {}).items() if n not in excluded}
        missed = sorted(n for n, hits in lines.items() if hits == 0)
        total += len(lines)
        covered += len(lines) - len(missed)
        excluded_text = f"lines {excluded.start}-{excluded.stop - 1}" if excluded else "-"
        print(
            f"{str(source):<{width}}  {len(lines):>5}  {len(lines) - len(missed):>7}  {excluded_text:<25}  "
            + (", ".join(map(str, missed)) or "-")
        )
    percent = 100.0 * covered / total if total else 0.0
    print(f"{'total':<{width}}  {total:>5}  {covered:>7}  ({percent:.2f} %)")
    if failed or covered != total:
        print("FAIL: 100 % of the lines is required", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
