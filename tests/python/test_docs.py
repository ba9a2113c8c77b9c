"""The documentation names only what exists: every relative link (and its #anchor), every
repository path in backticks, every script a command runs, and the README's C example
compiles and prints what the README says it prints."""

import glob
import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md", ROOT / "CHANGELOG.md", *sorted((ROOT / "docs").glob("*.md"))]
# Top-level folders whose paths the docs name; build outputs (target/, build/) are not
# checked, nor are paths under a user's install prefix.
TRACKED = ("src/", "capi/", "include/", "c_tests/", "tests/", "docs/", "examples/", "benches/",
           "fuzz/", "basilisk/", "cmake/", "fmu/", ".ci/")
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
CODE = re.compile(r"`([^`\n]+)`")


def anchors(page: Path) -> set:
    """GitHub's heading anchors: lower case, punctuation dropped, spaces to hyphens."""
    slugs = set()
    for line in page.read_text().splitlines():
        if line.startswith("#"):
            title = line.lstrip("#").strip().lower()
            slugs.add(re.sub(r"\s", "-", re.sub(r"[^\w\s-]", "", title)))
    return slugs


def ignored(path: str) -> bool:
    """Build outputs, corpora and the like, which .gitignore names."""
    return subprocess.run(["git", "check-ignore", "-q", "--no-index", path], cwd=ROOT).returncode == 0


def named_paths(text: str):
    """Repository paths in code spans (`a.{h,c}` stands for two), with a Rust or pytest
    test name (`::name`) apart; paths that .gitignore names are not the repository's."""
    for span in CODE.findall(text):
        for word in span.split():
            word = word.strip(",;:()'\"").rstrip(".")
            if not word.startswith(TRACKED) or any(c in word for c in "$<…"):
                continue
            path, _, item = word.partition("::")
            braces = re.match(r"(.*)\{([^}]*)\}(.*)", path)
            for expanded in ([braces[1] + alt + braces[3] for alt in braces[2].split(",")] if braces else [path]):
                if not ignored(expanded):
                    yield expanded, item


# Verifies: SSP-BLD-8
@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_links_and_paths_in_the_docs_exist(page):
    text = page.read_text()
    missing = []
    for target in LINK.findall(text):
        if "://" in target or target.startswith("mailto:"):
            continue
        path, _, anchor = target.partition("#")
        linked = (page.parent / path).resolve() if path else page
        if not linked.exists():
            missing.append(target)
        elif anchor and linked.suffix == ".md" and anchor not in anchors(linked):
            missing.append(target)
    for path, item in named_paths(text):
        matches = glob.glob(str(ROOT / path))
        if not matches:
            missing.append(path)
        elif item and not any(re.search(rf"\b(fn|def) {re.escape(item)}\b", Path(m).read_text()) for m in matches
                              if Path(m).is_file()):
            missing.append(f"{path}::{item}")
    assert not missing, f"{page.relative_to(ROOT)} names what does not exist: {missing}"


# Verifies: SSP-BLD-8
def test_scripts_the_docs_run_exist():
    commands = re.compile(r"\b(?:bash|python3?|sh) ((?:\./)?[\w./-]+\.(?:sh|py))")
    missing = [f"{page.name}: {script}" for page in PAGES for script in commands.findall(page.read_text())
               if not (ROOT / script).exists()]
    assert not missing, missing


# Verifies: SSP-BLD-8
def test_readme_c_example_prints_what_the_readme_says(tmp_path):
    readme = (ROOT / "README.md").read_text()
    source = re.search(r"```c\n(.*?)```", readme, re.S).group(1)
    promised = re.search(r"It prints `([^`]+)`", readme).group(1)
    build = re.search(r"^(cc [^\n]*?) && \./app$", readme, re.M).group(1)
    library = ROOT / "target" / "release" / "libsunsafepoint.a"
    subprocess.run(["cargo", "build", "--release", "--locked", "--quiet", "-p", "sunsafepoint-capi"],
                   cwd=ROOT, check=True)
    (tmp_path / "app.c").write_text(source)
    command = build.replace("-Iinclude", f"-I{ROOT / 'include'}").replace(
        "target/release/libsunsafepoint.a", str(library)).replace("-o app", f"-o {tmp_path / 'app'}")
    subprocess.run(command.replace("app.c", str(tmp_path / "app.c"), 1) + " -Wall -Wextra -Werror",
                   shell=True, check=True)
    printed = subprocess.run([str(tmp_path / "app")], capture_output=True, text=True, check=True).stdout
    assert printed.strip() == promised
