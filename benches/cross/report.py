#!/usr/bin/env python3
"""Prints the cross benchmark's tables from the files benches/cross/run.sh leaves.

Usage: report.py DIR INPUTS

DIR/NAME/{ours,port}.counts: one instruction count per update, branch by branch in the
order of bench_inputs.h (INPUTS each); .out: the program's "stack BRANCH BYTES" lines;
.text: the library_text.py / port_text.py line; .profile: each update's instructions by
function (count_instructions.py), summed here over all updates. Ratios are of medians; the cost goal
is ours <= port in every branch, and no sun at most 1.5 x the port. Last, the same figures as
the Markdown tables of docs/targets.md.
"""

import collections
import os
import re
import statistics
import sys

SHORT = {"m4f": "Cortex-M4F", "m7": "Cortex-M7", "ppc": "PowerPC 32", "leon3": "SPARC LEON3",
         "riscv64": "RISC-V RV64GC"}
TARGETS = [
    ("m4f", "Cortex-M4F (thumbv7em-none-eabihf, mps2-an386)"),
    ("m7", "Cortex-M7 +fp64 (mps2-an500)"),
    ("ppc", "PowerPC 32 (powerpc-unknown-linux-gnu, qemu-ppc)"),
    ("leon3", "SPARC V8 LEON3 (sparc-unknown-none-elf, leon3_generic)"),
    ("riscv64", "RISC-V RV64GC (riscv64gc-unknown-linux-gnu, qemu-riscv64)"),
]
ORDER = ["normal", "aligned", "opposed", "no-sun", "spin"]  # bench_inputs.h
SHOWN = ["normal", "no-sun", "aligned", "opposed", "spin"]
LIMIT = {"no-sun": 1.5}


def read(path):
    return open(path).read().split("\n") if os.path.exists(path) else None


def counts(directory, impl, inputs):
    lines = read(os.path.join(directory, f"{impl}.counts"))
    if not lines:
        return None
    values = [int(x) for x in lines if x.strip()]
    if len(values) != inputs * len(ORDER):
        return None
    return {b: values[i * inputs:(i + 1) * inputs] for i, b in enumerate(ORDER)}


def stacks(directory, impl):
    lines = read(os.path.join(directory, f"{impl}.out")) or []
    found = {}
    for line in lines:
        fields = line.split()
        if len(fields) >= 3 and fields[0] == "stack":
            found[fields[1]] = int(fields[2])
    return found


def spread(values):
    median = statistics.median(values)
    low, high = min(values), max(values)
    text = f"{median:,.0f}" if low == high else f"{median:,.0f} ({low:,}-{high:,})"
    return median, text


def text_bytes(line):
    """(total .text, the part in parentheses' second figure) from a library_text.py or
    port_text.py line: the builtins of ours, the libm of the port."""
    numbers = [int(n) for n in re.findall(r"(\d+) (?:bytes|sunsafepoint|compiler|transcription|libm)", line)]
    return (numbers[0], numbers[2]) if len(numbers) >= 3 else None


def markdown(rows):
    """docs/targets.md's tables from each target's (name, ours, port, stacks, texts)."""
    print("\n| target | " + " | ".join(b if b != "no-sun" else "no sun (<= 1.5)" for b in SHOWN) + " |")
    print("|---|" + "---|" * len(SHOWN))
    for name, ours, port, _, _ in rows:
        cells = []
        for branch in SHOWN:
            if not (ours and port):
                cells.append("port not measurable" if not cells else "")
                continue
            ratio = statistics.median(ours[branch]) / statistics.median(port[branch])
            cells.append(f"**{ratio:.3f}**" if ratio <= LIMIT.get(branch, 1.0) else f"{ratio:.3f}")
        print(f"| {SHORT[name]} | " + " | ".join(cells) + " |")
    print("\n| target | " + " | ".join(b.replace("-", " ") for b in SHOWN) + " |")
    print("|---|" + "---|" * len(SHOWN))
    for name, ours, port, _, _ in rows:
        cells = [f"{statistics.median(ours[b]):,.0f} / " + (f"{statistics.median(port[b]):,.0f}" if port else "-")
                 for b in SHOWN] if ours else ["-"] * len(SHOWN)
        print(f"| {SHORT[name]} | " + " | ".join(cells) + " |")
    print("\n| target | stack, ours | stack, port | `.text` ours (of it builtins) | `.text` port (of it libm) |")
    print("|---|---|---|---|---|")
    for name, _, _, (ours_stack, port_stack), (ours_text, port_text) in rows:
        stack = [max(s.values()) if s else "-" for s in (ours_stack, port_stack)]
        code = [f"{t[0]:,} ({t[1]:,})" if t else "-" for t in (ours_text, port_text)]
        print(f"| {SHORT[name]} | {stack[0]} | {stack[1]} | {code[0]} | {code[1]} |")


def main(root, inputs):
    verdicts = []
    rows = []
    for name, title in TARGETS:
        directory = os.path.join(root, name)
        ours, port = counts(directory, "ours", inputs), counts(directory, "port", inputs)
        ours_stack, port_stack = stacks(directory, "ours"), stacks(directory, "port")
        texts = [text_bytes((read(os.path.join(directory, f"{impl}.text")) or [""])[0]) for impl in ("ours", "port")]
        rows.append((name, ours, port, (ours_stack, port_stack), tuple(texts)))
        print(f"\n{title}")
        print(f"  {'branch':8} {'ours: median (min-max)':>26} {'port: median (min-max)':>26} {'ratio':>6}"
              f" {'stack ours':>10} {'stack port':>10}")
        for branch in SHOWN:
            o = spread(ours[branch]) if ours else (None, "not measured")
            p = spread(port[branch]) if port else (None, "not measurable" if name == "leon3" else "not measured")
            ratio = f"{o[0] / p[0]:.3f}" if o[0] and p[0] else "-"
            print(f"  {branch:8} {o[1]:>26} {p[1]:>26} {ratio:>6} {ours_stack.get(branch, '-'):>10}"
                  f" {port_stack.get(branch, '-'):>10}")
            if o[0] and p[0]:
                met = o[0] / p[0] <= LIMIT.get(branch, 1.0)
                verdicts.append(f"{name}:{branch}:{'met' if met else 'NOT met'}")
        for impl in ("ours", "port"):
            functions = collections.Counter()
            for line in read(os.path.join(directory, f"{impl}.profile")) or []:
                fields = line.split()
                if len(fields) == 3:
                    functions[fields[1]] += int(fields[2])
            total = sum(functions.values())
            if total:
                top = ", ".join(f"{f} {100 * n / total:.0f}%" for f, n in functions.most_common(4))
                print(f"  {impl}, instructions by function over all updates: {top}")
        for impl in ("ours", "port"):
            text = read(os.path.join(directory, f"{impl}.text"))
            if text and text[0]:
                print(f"  {impl}: {text[0]}")
    missed = [v for v in verdicts if v.endswith("NOT met")]
    print(f"\ncost goal (ours <= port per branch, no sun <= 1.5 x), by medians: "
          f"{len(verdicts) - len(missed)}/{len(verdicts)} met" + (f"; not met: {', '.join(m.rsplit(':', 1)[0] for m in missed)}" if missed else ""))
    print("\nthe tables of docs/targets.md:")
    markdown(rows)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], int(sys.argv[2]))
