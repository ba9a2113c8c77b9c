#!/usr/bin/env python3
"""Checks the requirements trace of docs/requirements.md against the tests themselves.

Usage: trace_requirements.py [SOURCE_DIR [BUILD_DIR]]

The requirements are the rows `| SSP-<AREA>-<n> | text | tests |` of docs/requirements.md,
the tests column naming test identifiers in backticks. The tests are found, not listed:
- Rust: every `#[test]` function (proptest cases included) in tests/, src/, examples/ and capi/, as
  `path/to/file.rs::name`;
- pytest: every `test*` function and `Test*` class method in `test_*.py` and `*_test.py`
  files under tests/, as `path/to/test_file.py::name`;
- CTest: every test the CMake project registers (configured afresh in BUILD_DIR, by
  default build/trace; configuring is enough, nothing is built), as the C or C++ source holding the program's `main`, or the script
  it runs (`cmake -P script`, `sh script`, `python script`); CTest variants of one program
  or script are one test.
Each test names its requirements on a line `Verifies: SSP-AREA-n, ...`: a Rust or Python
function in the comment block directly above it (Python also in its docstring), a program
or script in the file's first comment block.

It fails when a requirement has no test, an ID is defined twice or has an unknown area, a
test has no `Verifies:` line or cites an unknown ID, the table names a test that does not
exist, or the table and a test's `Verifies:` line disagree.
"""

import ast
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

AREAS = {"EQ", "BR", "RST", "TLM", "POL", "ABI", "BLD", "ACC", "DET", "FS", "BSK", "SL", "SM", "FMI"}
ROW = re.compile(r"^\|\s*(SSP-[A-Z]+-[0-9]+)\s*\|(.*)\|([^|]*)\|\s*$")
ID = re.compile(r"\bSSP-[A-Z]+-[0-9]+\b")
VERIFIES = re.compile(r"Verifies:\s*(.*)")
RUST_TEST_ATTR = re.compile(r"^\s*#\[test\]\s*$")
RUST_FN = re.compile(r"^\s*(?:pub\s+)?(?:async\s+)?fn\s+([A-Za-z0-9_]+)")
# A program's entry: main(), or the _start of a program linked without a C runtime.
C_MAIN = re.compile(r"\bint\s+main\s*\(|^\s*\"_start:", re.M)


def parse_requirements(text):
    """(ID -> set of test identifiers, list of problems) from the Markdown tables."""
    requirements, problems = {}, []
    for number, line in enumerate(text.splitlines(), 1):
        match = ROW.match(line.strip())
        if not match:
            continue
        ident, tests = match.group(1), set(re.findall(r"`([^`]+)`", match.group(3)))
        if ident in requirements:
            problems.append(f"docs/requirements.md:{number}: {ident} is defined twice")
        if ident.split("-")[1] not in AREAS:
            problems.append(f"docs/requirements.md:{number}: {ident} has an unknown area")
        requirements[ident] = tests
    return requirements, problems


def cited_ids(lines):
    """The IDs on the `Verifies:` lines among `lines`, or None if there is no such line."""
    ids = None
    for line in lines:
        match = VERIFIES.search(line)
        if match:
            ids = (ids or set()) | set(ID.findall(match.group(1)))
    return ids


def rust_tests(root):
    """Test identifier -> cited IDs (None: no `Verifies:` line), for every Rust #[test]."""
    tests = {}
    files = sorted(p for d in ("tests", "src", "examples", "capi") if (root / d).is_dir() for p in (root / d).rglob("*.rs"))
    for path in files:
        lines = path.read_text(encoding="utf-8").splitlines()
        for i, line in enumerate(lines):
            if not RUST_TEST_ATTR.match(line):
                continue
            name = next((m.group(1) for m in map(RUST_FN.match, lines[i + 1 : i + 8]) if m), None)
            if name is None:
                continue
            # The comment block directly above, through any other attributes.
            start = i
            while start > 0 and re.match(r"^\s*(//|#\[)", lines[start - 1]):
                start -= 1
            ident = f"{path.relative_to(root).as_posix()}::{name}"
            tests[ident] = cited_ids(lines[start:i])
    return tests


def pytest_files(root):
    for path in sorted((root / "tests").rglob("*.py")):
        if path.name.startswith("test_") or path.name.endswith("_test.py"):
            yield path


def pytest_tests(root):
    """Test identifier -> cited IDs, for every pytest test function."""
    tests = {}
    for path in pytest_files(root):
        source = path.read_text(encoding="utf-8")
        lines = source.splitlines()
        functions = []
        for node in ast.parse(source).body:
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.name.startswith("test"):
                functions.append(node)
            elif isinstance(node, ast.ClassDef) and node.name.startswith("Test"):
                functions += [f for f in node.body if isinstance(f, (ast.FunctionDef, ast.AsyncFunctionDef))
                              and f.name.startswith("test")]
        for function in functions:
            first = min([function.lineno] + [d.lineno for d in function.decorator_list]) - 1
            start = first
            while start > 0 and lines[start - 1].lstrip().startswith("#"):
                start -= 1
            docstring = (ast.get_docstring(function) or "").splitlines()
            ids = cited_ids(lines[start:first] + docstring)
            tests[f"{path.relative_to(root).as_posix()}::{function.name}"] = ids
    return tests


def first_comment_block(path):
    """The lines of a file's first comment block (C, C++, CMake, shell or Python)."""
    text = path.read_text(encoding="utf-8")
    if path.suffix in (".c", ".cc", ".cpp", ".h", ".hpp"):
        stripped = text.lstrip()
        if stripped.startswith("/*"):
            return stripped[: stripped.find("*/")].splitlines()
        return [line for line in _leading(stripped.splitlines(), "//")]
    if path.suffix == ".py":
        docstring = ast.get_docstring(ast.parse(text))
        if docstring:
            return docstring.splitlines()
    lines = text.splitlines()
    if lines and lines[0].startswith("#!"):
        lines = lines[1:]
    return list(_leading(lines, "#"))


def _leading(lines, prefix):
    for line in lines:
        if not line.lstrip().startswith(prefix):
            return
        yield line


def _tool(name):
    """A CMake tool from PATH, or from next to this Python (a venv with PyPI's cmake)."""
    return shutil.which(name) or str(Path(sys.executable).parent / name)


def ctest_tests(root, build_dir):
    """Test identifier -> cited IDs, for every test the CMake project registers with CTest."""
    query = build_dir / ".cmake/api/v1/query/codemodel-v2"
    query.parent.mkdir(parents=True, exist_ok=True)
    query.touch()
    subprocess.run([_tool("cmake"), "-S", str(root), "-B", str(build_dir)], check=True, capture_output=True)
    programs = _program_sources(root, build_dir)
    tests, problems = {}, []
    for name, command in _registered_tests(build_dir):
        ident = _ctest_identifier(root, command, programs)
        if ident is None:
            problems.append(f"CTest test {name}: no program source or script found in its command {command}")
            continue
        tests[ident] = cited_ids(first_comment_block(root / ident))
    return tests, problems


def _registered_tests(build_dir):
    """(name, command) of every add_test in the CTestTestfile.cmake files CMake wrote."""
    for testfile in sorted(build_dir.rglob("CTestTestfile.cmake")):
        for line in testfile.read_text(encoding="utf-8").splitlines():
            if line.startswith("add_test("):
                arguments = [re.sub(r"\\(.)", r"\1", a) for a in re.findall(r'"((?:[^"\\]|\\.)*)"', line)]
                yield arguments[0], arguments[1:]


def _program_sources(root, build_dir):
    """Executable path -> the source under `root` that defines its main()."""
    reply = build_dir / ".cmake/api/v1/reply"
    index = json.loads(max(reply.glob("index-*.json")).read_text())
    codemodel = json.loads((reply / index["reply"]["codemodel-v2"]["jsonFile"]).read_text())
    programs = {}
    for configuration in codemodel["configurations"]:
        for entry in configuration["targets"]:
            target = json.loads((reply / entry["jsonFile"]).read_text())
            if target["type"] != "EXECUTABLE":
                continue
            source_dir = Path(codemodel["paths"]["source"])
            mains = []
            for source in target.get("sources", []):
                path = (source_dir / source["path"]).resolve()
                if path.suffix in (".c", ".cc", ".cpp") and path.is_file() and root.resolve() in path.parents \
                        and C_MAIN.search(path.read_text(encoding="utf-8")):
                    mains.append(path.relative_to(root.resolve()).as_posix())
            for artifact in target.get("artifacts", []):
                artifact_path = Path(artifact["path"])
                if not artifact_path.is_absolute():
                    artifact_path = Path(codemodel["paths"]["build"]) / artifact_path
                if len(mains) == 1:
                    programs[str(artifact_path.resolve())] = mains[0]
    return programs


def _ctest_identifier(root, command, programs):
    if not command:
        return None
    executable = str(Path(command[0]).resolve())
    if executable in programs:
        return programs[executable]
    arguments = command[1:]
    if "-P" in arguments and arguments.index("-P") + 1 < len(arguments):
        candidates = [arguments[arguments.index("-P") + 1]]
    else:
        candidates = arguments
    for candidate in candidates:
        path = Path(candidate)
        if path.is_absolute() and path.is_file() and root.resolve() in path.resolve().parents \
                and path.suffix in (".cmake", ".sh", ".py"):
            return path.resolve().relative_to(root.resolve()).as_posix()
    return None


def check(requirements, tests):
    """The trace's problems, from ID -> named tests and test -> cited IDs (None: untagged)."""
    problems = []
    for ident, named in sorted(requirements.items()):
        if not named:
            problems.append(f"{ident} names no test")
        for test in sorted(named):
            if test not in tests:
                problems.append(f"{ident} names `{test}`, which is no test")
            elif tests[test] is not None and ident not in tests[test]:
                problems.append(f"{ident} names `{test}`, whose Verifies: line does not cite {ident}")
    for test, cited in sorted(tests.items()):
        if cited is None:
            problems.append(f"`{test}` has no Verifies: line")
            continue
        if not cited:
            problems.append(f"`{test}` has a Verifies: line citing no requirement")
        for ident in sorted(cited):
            if ident not in requirements:
                problems.append(f"`{test}` cites {ident}, which is no requirement")
            elif test not in requirements[ident]:
                problems.append(f"`{test}` cites {ident}, whose row does not name it")
    return problems


def main(root, build_dir):
    requirements, problems = parse_requirements((root / "docs/requirements.md").read_text(encoding="utf-8"))
    tests = rust_tests(root)
    rust_count = len(tests)
    python = pytest_tests(root)
    tests.update(python)
    ctest, ctest_problems = ctest_tests(root, build_dir)
    tests.update(ctest)
    problems += ctest_problems + check(requirements, tests)
    print(f"{len(requirements)} requirements; {len(tests)} tests: {rust_count} Rust, {len(python)} pytest, "
          f"{len(ctest)} CTest programs and scripts")
    for problem in problems:
        print("FAIL", problem)
    return 1 if problems else 0


if __name__ == "__main__":
    source = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent).resolve()
    build = Path(sys.argv[2]).resolve() if len(sys.argv) > 2 else source / "build/trace"
    sys.exit(main(source, build))
