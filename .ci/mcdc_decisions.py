"""The decisions of the library, and the ones that condition coverage cannot show to MC/DC.

Usage: python3 .ci/mcdc_decisions.py VERIFICATION_MD SOURCE... [--mir MIR_FILE...]

Two readers, cross-checked: the sources themselves, and the compiler's mid-level IR of them
(MIR_FILE: `rustc --emit=mir -Zmir-include-spans=on`, as the coverage stage writes it for
each crate and code variant), which knows every value's type.

From the sources: a decision is the condition of an `if` or `while` (a match guard
included) or any other boolean expression made with `&&`, `||`, or `&`/`|` on booleans; its
conditions are the operands those operators join (grouping parentheses and `!` looked
through, function calls not: a boolean passed to a call is a decision of its own).
Unit-test modules (`#[cfg(test)]` then `mod tests {`, to the closing `}` in column 0) are
not library code and are skipped.

From the MIR, in every function of the library (derived impls, constants and test code
aside): each `switchInt` on a boolean is a branch, as `if`, `while`, guards, `&&` and `||`
make them; and flagged, whatever the source looks like, are
- `&`, `|` or `^` between booleans (locals, fields or calls alike),
- a comparison of a value that combines several: two values joined by an integer `&`, `|`
  or `^`, wrapping arithmetic (an unsigned range test), or a sum or fold over a loop (a
  bit trick or an accumulated test standing for several conditions),
- a boolean returned by a call into another crate other than a one-condition predicate
  (`is_finite`, `is_null`, ...): `contains` of a range, `all` or `any` over an iterator.

With short-circuit evaluation, 100 % condition coverage (every operand of `&&` and `||`
evaluated both true and false, as rustc's `-Zcoverage-options=condition` measures) is
masking MC/DC for a decision of one condition or of one operator only. That argument does
not hold for, and rustc does not instrument, a decision that
- mixes `&&` and `||` (or `&` and `|`),
- uses `&` or `|` on booleans (every operand evaluated: no branch per condition),
- is an `if let ... &&` chain, or a `matches!` with an `if` guard,
- or is flagged in the MIR as above.
Each such decision must be split, or listed in the table of VERIFICATION_MD under the
heading "Decisions shown by named tests", as a row
`| SOURCE | decision text in backticks | tests in backticks (path::name) |`, the decision text
as in the source (for a MIR finding: the text of its span) with runs of white space as one
space. The check fails on a flagged decision without a row, on a row that matches no
flagged decision, on a named test that does not exist (a `#[test]` function of that name in
that file), and where the readers disagree: a `&`/`|` on booleans the one finds and the other
does not, or a source `if`/`while` line where the MIR has no branch.

Prints the decisions by number of conditions, the flagged ones, and the verdict.
"""

import collections
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from structural_coverage import table_cells, test_module_lines  # noqa: E402

KEYWORDS_BEFORE_OPERAND = {"if", "while", "return", "match", "in", "let", "else", "move", "break", "mut", "as"}
BOUNDARY_KEYWORDS = {"if", "while", "return", "let", "match", "in", "else", "for", "loop", "break"}
BOUNDARY_PUNCT = {";", ",", "=>", "=", "+=", "-=", "*=", "/=", "|=", "&=", "^=", "->", "{", "}"}
OPENERS = {"(": ")", "[": "]", "{": "}"}
CLOSERS = {v: k for k, v in OPENERS.items()}
BOOL_METHODS = re.compile(r"^(is_[a-z_]+|contains|all|any|starts_with|ends_with|eq|ne|lt|le|gt|ge)$")
TOKEN = re.compile(
    r"""(?P<ws>\s+)
    |(?P<comment>//[^\n]*|/\*.*?\*/)
    |(?P<string>b?r\#*"(?:.|\n)*?"\#*|b?"(?:\\.|[^"\\])*")
    |(?P<char>b?'(?:\\.|[^'\\])'(?!'))
    |(?P<lifetime>'[A-Za-z_][A-Za-z0-9_]*)
    |(?P<number>\d[0-9A-Za-z_.]*(?:[eE][+-]?\d+)?)
    |(?P<ident>[A-Za-z_][A-Za-z0-9_]*!?)
    |(?P<punct>::|=>|->|==|!=|<=|>=|&&|\|\||\+=|-=|\*=|/=|\|=|&=|\^=|<<|>>|\.\.=|\.\.|[^\s])""",
    re.X | re.S,
)


def strip_test_modules(path: Path) -> str:
    """The source with its unit-test module blanked (as the coverage report leaves it out),
    line numbers kept."""
    excluded = test_module_lines(path)
    return "\n".join("" if n in excluded else line for n, line in enumerate(path.read_text().split("\n"), 1))


def tokenize(text: str):
    tokens, line = [], 1
    for m in TOKEN.finditer(text):
        kind = m.lastgroup
        if kind not in ("ws", "comment"):
            tokens.append((kind, m.group(), line))
        line += m.group().count("\n")
    return tokens


def matching(tokens):
    pairs, stack = {}, []
    for i, (kind, value, _) in enumerate(tokens):
        if kind == "punct" and value in OPENERS:
            stack.append(i)
        elif kind == "punct" and value in CLOSERS and stack:
            j = stack.pop()
            pairs[i], pairs[j] = j, i
    return pairs


def ends_operand(token) -> bool:
    kind, value, _ = token
    if kind in ("number", "string", "char"):
        return True
    if kind == "ident":
        return value not in KEYWORDS_BEFORE_OPERAND and not value.endswith("!")
    return value in (")", "]", "?")


class Source:
    def __init__(self, path: Path, bool_functions: set):
        self.path = path
        self.tokens = tokenize(strip_test_modules(path))
        self.pairs = matching(self.tokens)
        self.bool_functions = bool_functions
        self.closure_pipes = self.find_closure_pipes()

    def find_closure_pipes(self) -> set:
        """Indices of `|` and `||` tokens that delimit closure parameters."""
        pipes, i, t = set(), 0, self.tokens
        while i < len(t):
            value = t[i][1]
            if t[i][0] == "punct" and value in ("|", "||") and (i == 0 or not ends_operand(t[i - 1])):
                pipes.add(i)
                if value == "|":
                    j = i + 1
                    while j < len(t) and t[j][1] != "|":
                        j = self.pairs.get(j, j) + 1 if t[j][1] in OPENERS else j + 1
                    pipes.add(j)
                    i = j
            i += 1
        return pipes

    def operand_is_boolean(self, start: int, end: int) -> bool:
        """Whether tokens[start:end], one operand of `&` or `|`, is boolean by its look."""
        t = self.tokens[start:end]
        values = [v for _, v, _ in t]
        if not values:
            return False
        if values[0] == "!":
            return self.operand_is_boolean(start + 1, end)
        if values[0] in ("true", "false"):
            return True
        if values[0] == "(" and self.pairs.get(start) == end - 1:
            return self.operand_is_boolean(start + 1, end - 1)
        # a comparison at the operand's own level
        depth = 0
        for v in values:
            if v in OPENERS:
                depth += 1
            elif v in CLOSERS:
                depth -= 1
            elif depth == 0 and v in ("==", "!=", "<", ">", "<=", ">=", "&&", "||"):
                return True
        # the last call of the operand: `name(...)` or `.method(...)` at its own level
        if values[-1] == ")":
            open_index = self.pairs.get(end - 1)
            if open_index is not None and open_index > start:
                name = self.tokens[open_index - 1][1]
                if name in self.bool_functions or BOOL_METHODS.match(name):
                    return True
        return False

    def binary_operators(self):
        """Indices of the boolean binary operators: `&&`, `||`, and `&`/`|` between booleans."""
        found = []
        for i, (kind, value, _) in enumerate(self.tokens):
            if kind != "punct" or value not in ("&&", "||", "&", "|") or i in self.closure_pipes:
                continue
            if i == 0 or not ends_operand(self.tokens[i - 1]):
                continue  # a reference `&x` / `&&x`
            if value in ("&", "|"):
                left = self.operand_start(i)
                right = self.operand_end(i)
                if not (self.operand_is_boolean(left, i) or self.operand_is_boolean(i + 1, right)):
                    continue
            found.append(i)
        return found

    def operand_start(self, i: int, stops=None) -> int:
        """The first token of the operand left of the operator at i (brackets skipped)."""
        j = i - 1
        while j >= 0:
            kind, value, _ = self.tokens[j]
            if value in (")", "]"):
                j = self.pairs.get(j, j) - 1
                continue
            if (
                value in OPENERS
                or value in BOUNDARY_PUNCT
                or j in self.closure_pipes
                or (kind == "ident" and value in BOUNDARY_KEYWORDS)
            ):
                return j + 1
            if value in ("&&", "||", "&", "|") and (stops is None or j in stops):
                return j + 1
            j -= 1
        return 0

    def operand_end(self, i: int, stops=None) -> int:
        """One past the last token of the operand right of the operator at i."""
        j = i + 1
        while j < len(self.tokens):
            kind, value, _ = self.tokens[j]
            if value in ("(", "["):
                j = self.pairs.get(j, j) + 1
                continue
            if (
                value in CLOSERS
                or value in BOUNDARY_PUNCT
                or j in self.closure_pipes
                or (kind == "ident" and value in BOUNDARY_KEYWORDS)
            ):
                return j
            if value in ("&&", "||", "&", "|") and (stops is None or j in stops):
                return j
            j += 1
        return j

    def grouping(self, open_index: int) -> bool:
        """Whether the `(` at open_index groups (rather than calls or makes a tuple)."""
        if open_index == 0:
            return True
        before = self.tokens[open_index - 1]
        return not ends_operand(before) and not before[1].endswith("!")

    def chain(self, i: int):
        """The operands joined by boolean operators at the level of the one at i: [start, end)."""
        ops = self.operators
        start = self.operand_start(i, ops)
        while start - 1 in ops:
            start = self.operand_start(start - 1, ops)
        end = self.operand_end(i, ops)
        while end in ops:
            end = self.operand_end(end, ops)
        return start, end

    def decision_span(self, i: int):
        """The extent [start, end) of the decision the operator at i belongs to: its chain,
        widened over grouping parentheses and `!` into the chain that holds them."""
        start, end = self.chain(i)
        while True:
            outer_start, outer_end = start, end
            while outer_start > 0 and self.tokens[outer_start - 1][1] == "!":
                outer_start -= 1
            if (
                outer_start > 0
                and self.tokens[outer_start - 1][1] == "("
                and self.grouping(outer_start - 1)
                and self.pairs.get(outer_start - 1) == outer_end
            ):
                outer_start, outer_end = outer_start - 1, outer_end + 1
                while outer_start > 0 and self.tokens[outer_start - 1][1] == "!":
                    outer_start -= 1
            if (outer_start, outer_end) == (start, end):
                return start, end
            if outer_start - 1 in self.operators:
                start, end = self.chain(outer_start - 1)
            elif outer_end in self.operators:
                start, end = self.chain(outer_end)
            else:
                start, end = outer_start, outer_end

    def text(self, start: int, end: int) -> str:
        out = ""
        for k in range(start, end):
            value = self.tokens[k][1]
            if out and not (
                value in (")", "]", ",", ".", "?", ";", "(") and value != "(" or out.endswith(("(", "[", ".", "!", "::"))
            ):
                if not (value in "([" and (out[-1].isalnum() or out[-1] in "_!")) and value not in ("::", "."):
                    out += " "
            out += value
        return out

    def decisions(self):
        """(line, text, conditions, operators, flags) for every decision."""
        self.operators = set(self.binary_operators())
        spans = {}
        for i in sorted(self.operators):
            spans.setdefault(self.decision_span(i), None)
        # conditions of if / while (match guards included): up to `{` or `=>` at depth 0
        t = self.tokens
        for i, (kind, value, _) in enumerate(t):
            if kind == "ident" and value in ("if", "while"):
                j = i + 1
                while j < len(t) and t[j][1] not in ("{", "=>"):
                    j = self.pairs.get(j, j) + 1 if t[j][1] in ("(", "[") else j + 1
                span = (i + 1, j)
                inner = [s for s in spans if s[0] >= span[0] and s[1] <= span[1]]
                if not any(self.strip(s) == self.strip(span) for s in inner):
                    spans[span] = value
        results = []
        for (start, end), keyword in sorted(spans.items()):
            ops = [k for k in range(start, end) if k in self.operators and self.level_of(k, start, end)]
            kinds = {t[k][1] for k in ops}
            flags = []
            if ({"&&", "&"} & kinds) and ({"||", "|"} & kinds):
                flags.append("mixes AND and OR")
            if {"&", "|"} & kinds:
                flags.append("& or | on booleans")
            values = [t[k][1] for k in range(start, end)]
            if "let" in values and ops:
                flags.append("if let chain")
            results.append((t[start][2], self.text(start, end), len(ops) + 1, kinds, flags))
        # matches! with an if guard
        for i, (kind, value, line) in enumerate(t):
            if value == "matches!" and i + 1 < len(t) and t[i + 1][1] == "(":
                close = self.pairs.get(i + 1, i + 1)
                if any(t[k][1] == "if" for k in range(i + 2, close)):
                    results.append((line, self.text(i, close + 1), 2, set(), ["matches! with a guard"]))
        return results

    def strip(self, span):
        start, end = span
        t = self.tokens
        changed = True
        while changed and start < end:
            changed = False
            if t[start][1] == "!":
                start += 1
                changed = True
            if start < end and t[start][1] == "(" and self.pairs.get(start) == end - 1:
                start, end = start + 1, end - 1
                changed = True
        return start, end

    def level_of(self, k: int, start: int, end: int) -> bool:
        """Whether the operator at k joins conditions of the decision [start, end) (not inside a
        call, index, closure body or block within it)."""
        j = start
        while j < end:
            value = self.tokens[j][1]
            if j == k:
                return True
            if value in OPENERS and j in self.pairs:
                close = self.pairs[j]
                if close >= k:
                    return value == "(" and self.grouping(j) and self.level_of(k, j + 1, close)
                j = close + 1
                continue
            if j in self.closure_pipes:
                return False
            j += 1
        return False


MIR_SPAN = re.compile(r"// (?:scope \d+ at|in scope \d+ at) (\S+):(\d+):(\d+): (\d+):(\d+)")
MIR_LOCAL = re.compile(r"^\s*let (?:mut )?(_\d+): (.*?);")
MIR_ARGUMENT = re.compile(r"(_\d+): ([^,()]+(?:\([^()]*\))?[^,()]*)")
MIR_ASSIGN = re.compile(r"^\s*(_\d+) = (.*?)(?:\s*->\s*\[[^\]]*\])?;\s*//")
MIR_SWITCH = re.compile(r"^\s*switchInt\((?:move |copy )?(_\d+)\)")
MIR_BINARY = re.compile(r"^(BitAnd|BitOr|BitXor|Shl|Shr|Lt|Le|Gt|Ge|Eq|Ne)\((.*)\)$")
BIT_OPERATIONS = {"BitAnd", "BitOr", "BitXor", "Shl", "Shr"}
COMPARISONS = {"Lt", "Le", "Gt", "Ge", "Eq", "Ne"}
# Predicates of one condition each (a class or a comparison), wherever they are defined.
ONE_CONDITION_PREDICATES = {
    "is_finite", "is_nan", "is_infinite", "is_normal", "is_subnormal", "is_sign_negative", "is_sign_positive",
    "is_null", "is_aligned", "is_some", "is_none", "is_ok", "is_err", "eq", "ne", "lt", "le", "gt", "ge",
}
# A value accumulated over a loop: a comparison of it tests every element at once.
ACCUMULATORS = {"fold", "sum", "product"}
DERIVED = ("::fmt", "::clone", "::eq", "::assert_fields_are_eq", "::hash")


def mir_bodies(text: str):
    """(header, lines) of each function body of a MIR dump (constants and promoteds aside)."""
    header, lines = None, []
    for line in text.splitlines():
        if line.startswith(("fn ", "const ", "static ", "promoted")) and line.rstrip().endswith("{"):
            header, lines = line, []
        elif line == "}" and header is not None:
            if header.startswith("fn "):
                yield header, lines
            header = None
        elif header is not None:
            lines.append(line)


def called_function(call: str) -> str:
    """`path::name` of a MIR call `path::<T>::name::<U>(args)`, generic arguments dropped."""
    depth, end = 0, len(call)
    for i in range(len(call) - 1, -1, -1):  # the argument list: the last top-level (...)
        depth += {")": 1, "(": -1}.get(call[i], 0)
        if depth == 0 and call[i] == "(":
            end = i
            break
    callee = call[:end]
    while re.search(r"<[^<>]*>", callee):
        callee = re.sub(r"(::)?<[^<>]*>", "", callee)
    return callee


def span_text(span, root: Path) -> str:
    file, line, col, end_line, end_col = span
    lines = (root / file).read_text().splitlines()
    if line == end_line:
        text = lines[line - 1][col - 1 : end_col - 1]
    else:
        text = "\n".join([lines[line - 1][col - 1 :], *lines[line : end_line - 1], lines[end_line - 1][: end_col - 1]])
    return " ".join(text.split())


def mir_findings(mir_files, sources, root: Path):
    """({(file, line, text): kind} of the flagged values, {file: set of lines with a branch},
    {(file, line)} of the `&`/`|` between booleans), from the MIR of the library's functions."""
    names = set()
    for source in sources:
        names |= set(re.findall(r"\bfn\s+([A-Za-z_][A-Za-z0-9_]*)", source.read_text()))
    wanted = {str(source) for source in sources}
    excluded = {str(source): test_module_lines(source) for source in sources}
    flagged, branches, boolean_bit_ops, findings = {}, collections.defaultdict(set), set(), []
    for mir in mir_files:
        for header, lines in mir_bodies(Path(mir).read_text()):
            name = header[3 : header.index("(")]
            impl = re.search(r"<impl at (\S+):(\d+):", name)
            if impl and name.endswith(DERIVED) and impl.group(1) in wanted:
                if "derive(" in (root / impl.group(1)).read_text().splitlines()[int(impl.group(2)) - 1]:
                    continue  # derived by the compiler
            if name.startswith("tests::") or "::tests::" in name:
                continue
            types = dict(MIR_ARGUMENT.findall(header[header.index("(") : header.rindex(")")]))
            for line in lines:
                m = MIR_LOCAL.match(line)
                if m:
                    types[m.group(1)] = m.group(2)
            # Locals that only feed an overflow or bounds check (`assert`): not decisions.
            checks = set(re.findall(r"^\s*assert\((?:!)?(?:move |copy )?(_\d+)", "\n".join(lines), re.M))
            tainted = set()  # locals made by combining values bit by bit, or by wrapping arithmetic
            for line in lines:
                span_match = MIR_SPAN.search(line)
                if not span_match or span_match.group(1) not in wanted:
                    continue
                file = span_match.group(1)
                span = (file, *map(int, span_match.groups()[1:]))
                if span[1] in excluded[file]:
                    continue
                switch = MIR_SWITCH.match(line)
                if switch:
                    if types.get(switch.group(1)) == "bool":
                        branches[file].add(span[1])
                    continue
                assign = MIR_ASSIGN.match(line)
                if not assign:
                    continue
                target, value = assign.groups()
                is_call = re.search(r"\)\s*->\s*\[", line) is not None
                operands = re.findall(r"\b_\d+\b", value)
                binary = MIR_BINARY.match(value)
                if binary and binary.group(1) in BIT_OPERATIONS:
                    if types.get(target) == "bool":
                        boolean_bit_ops.add((file, span[1]))
                        findings.append((span, "& or | on booleans"))
                    elif binary.group(1) in ("BitAnd", "BitOr", "BitXor") and len(operands) == 2 or tainted & set(operands):
                        tainted.add(target)  # two values combined into one
                    continue
                if binary and binary.group(1) in COMPARISONS:
                    if tainted & set(operands) and target not in checks:
                        findings.append((span, "bit trick in a comparison"))
                    continue
                if is_call:
                    callee = called_function(value)
                    method = callee.rsplit("::", 1)[-1]
                    if method.startswith(("wrapping_", "overflowing_")) or method in ACCUMULATORS:
                        tainted.add(target)
                    elif types.get(target) == "bool" and method not in ONE_CONDITION_PREDICATES and method not in names:
                        if not (method in ("call", "call_mut", "call_once") and "{closure@" in value):
                            findings.append((span, f"predicate `{method}` of another crate"))
                    continue
                if tainted & set(operands) and not value.startswith(("&", "move &", "copy &")):
                    tainted.add(target)
    # The outermost of nested findings of one kind (`a & b & c` holds `a & b`).
    for span, kind in findings:
        file, line, col, end_line, end_col = span
        inside = any(
            other != span and other_kind == kind and other[0] == file
            and (other[1], other[2]) <= (line, col) and (end_line, end_col) <= (other[3], other[4])
            for other, other_kind in findings
        )
        if not inside:
            flagged[(file, line, span_text(span, root))] = kind
    return flagged, branches, boolean_bit_ops


def read_table(doc: Path):
    """The rows of the "Decisions shown by named tests" table: (file, text, [tests])."""
    rows = []
    for cells in table_cells(doc, "Decisions shown by named tests"):
        code = re.findall(r"`([^`]*)`", cells[1])
        tests = re.findall(r"`([^`]*::[^`]*)`", cells[2])
        rows.append((cells[0].strip("`"), " ".join(code[0].split()) if code else "", tests))
    return rows


def test_exists(root: Path, name: str) -> bool:
    path, _, function = name.rpartition("::")
    file = root / path
    if not file.is_file():
        return False
    text = file.read_text()
    return re.search(r"#\[test\]\s*(?:#\[[^\]]*\]\s*)*fn\s+" + re.escape(function) + r"\b", text) is not None


def main() -> int:
    arguments = sys.argv[1:]
    mir_files = arguments[arguments.index("--mir") + 1 :] if "--mir" in arguments else []
    arguments = arguments[: arguments.index("--mir")] if "--mir" in arguments else arguments
    doc, sources = Path(arguments[0]), [Path(s) for s in arguments[1:]]
    root = Path(".")
    bool_functions = set()
    for source in sources:
        bool_functions |= set(re.findall(r"fn\s+([A-Za-z_][A-Za-z0-9_]*)\s*(?:<[^>]*>)?\([^)]*\)\s*->\s*bool\b", source.read_text()))
    by_conditions = collections.Counter()
    flagged = []
    source_bit_ops, keyword_lines = set(), set()
    for source in sources:
        for line, text, conditions, kinds, flags in Source(source, bool_functions).decisions():
            by_conditions[conditions] += 1
            if flags:
                flagged.append((str(source), line, " ".join(text.split()), conditions, flags))
            if "& or | on booleans" in flags:
                source_bit_ops.add((str(source), line))
            if re.match(r"\s*(\}\s*else\s+)?(if|while)\b(?!\s+let\b)", source.read_text().splitlines()[line - 1]) and not kinds:
                keyword_lines.add((str(source), line))
    print("decisions by number of conditions: " + ", ".join(f"{n}: {by_conditions[n]}" for n in sorted(by_conditions)))
    print(f"total: {sum(by_conditions.values())} decisions in {len(sources)} files")
    failed = False
    if mir_files:
        found, branches, mir_bit_ops = mir_findings(mir_files, sources, root)
        print(
            f"MIR ({len(mir_files)} files): {sum(len(b) for b in branches.values())} lines with a branch on a "
            f"boolean, {len(found)} values flagged"
        )
        known = {(file, text) for file, _, text, _, _ in flagged}
        for (file, line, text), kind in sorted(found.items()):
            if (file, text) not in known:
                flagged.append((file, line, text, None, [kind]))
                known.add((file, text))
        for file, line in sorted(source_bit_ops ^ {(f, n) for f, n in mir_bit_ops}):
            side = "the source reader" if (file, line) in source_bit_ops else "the MIR"
            print(f"  {file}:{line}: only {side} finds `&` or `|` between booleans here")
            failed = True
        for file, line in sorted(keyword_lines):
            if line not in branches.get(file, set()):
                print(f"  {file}:{line}: an `if` or `while` of the source with no branch in the MIR of any variant")
                failed = True
    rows = read_table(doc)
    used = set()
    for file, line, text, conditions, flags in flagged:
        row = next((r for r in rows if r[0] == file and r[1] == text), None)
        verdict = "shown by " + ", ".join(row[2]) if row else "NOT SPLIT AND NOT SHOWN"
        count = f"{conditions} conditions, " if conditions else "MIR: "
        print(f"  {file}:{line}: {count}{'; '.join(flags)}: `{text}`: {verdict}")
        if row is None:
            failed = True
            continue
        used.add(rows.index(row))
        missing = [t for t in row[2] if not test_exists(root, t)]
        if not row[2] or missing:
            print(f"    no such test: {', '.join(missing) or '(none named)'}")
            failed = True
    for index, (file, text, _) in enumerate(rows):
        if index not in used:
            print(f"  {doc}: the row for `{text}` in {file} matches no decision that needs it")
            failed = True
    if failed:
        print(
            "FAIL: split each decision above, or name the tests that show its independence pairs in "
            f"{doc} (\"Decisions shown by named tests\")",
            file=sys.stderr,
        )
        return 1
    print("every decision is one condition, or one operator with short-circuit evaluation, or shown by named tests")
    return 0


if __name__ == "__main__":
    sys.exit(main())
