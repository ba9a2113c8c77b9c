"""The requirements trace (tests/trace_requirements.py): complete for this repository, and
able to fail, on traces broken in each way it must report and on test trees it must read."""

import subprocess
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))
import trace_requirements as trace  # noqa: E402


# Verifies: SSP-BLD-5
def test_the_trace_of_this_repository_is_complete(capsys):
    status = trace.main(ROOT, ROOT / "build/trace")
    out = capsys.readouterr().out
    print(out)
    assert status == 0, out
    assert "FAIL" not in out


# Verifies: SSP-BLD-5
def test_every_kind_of_broken_trace_is_reported():
    table = textwrap.dedent("""\
        | ID | requirement | tests |
        |---|---|---|
        | SSP-EQ-1 | traced both ways | `a.rs::one` |
        | SSP-EQ-2 | no test | |
        | SSP-EQ-3 | names a test that does not exist | `a.rs::gone` |
        | SSP-EQ-4 | names a test that does not cite it | `a.rs::one` |
        | SSP-XX-1 | unknown area | `a.rs::one` |
        | SSP-EQ-1 | defined twice | `a.rs::one` |
        """)
    requirements, problems = trace.parse_requirements(table)
    assert any("SSP-EQ-1 is defined twice" in p for p in problems)
    assert any("SSP-XX-1 has an unknown area" in p for p in problems)
    tests = {
        "a.rs::one": {"SSP-EQ-1", "SSP-XX-1"},
        "a.rs::untagged": None,
        "a.rs::empty": set(),
        "a.rs::unknown": {"SSP-EQ-99"},
        "a.rs::unlisted": {"SSP-EQ-1"},
    }
    problems = trace.check(requirements, tests)
    want = [
        "SSP-EQ-2 names no test",
        "SSP-EQ-3 names `a.rs::gone`, which is no test",
        "SSP-EQ-4 names `a.rs::one`, whose Verifies: line does not cite SSP-EQ-4",
        "`a.rs::untagged` has no Verifies: line",
        "`a.rs::empty` has a Verifies: line citing no requirement",
        "`a.rs::unknown` cites SSP-EQ-99, which is no requirement",
        "`a.rs::unlisted` cites SSP-EQ-1, whose row does not name it",
    ]
    assert sorted(problems) == sorted(want)
    # And a consistent trace passes.
    assert trace.check({"SSP-EQ-1": {"a.rs::one"}}, {"a.rs::one": {"SSP-EQ-1"}}) == []


def write(root, path, text):
    (root / path).parent.mkdir(parents=True, exist_ok=True)
    (root / path).write_text(textwrap.dedent(text))


# Verifies: SSP-BLD-5
def test_tests_are_discovered_with_their_tags(tmp_path):
    write(tmp_path, "src/lib.rs", """\
        #[cfg(test)]
        mod tests {
            /// What it checks.
            /// Verifies: SSP-EQ-1
            #[test]
            fn unit() {}
        }
        """)
    write(tmp_path, "tests/t.rs", """\
        // Verifies: SSP-EQ-2, SSP-EQ-3
        #[test]
        #[ignore]
        fn tagged() {}

        #[test]
        fn untagged() {}

        fn helper() {}

        proptest! {
            /// Verifies: SSP-EQ-4
            #[test]
            fn property(x in 0..10u8) {}
        }
        """)
    write(tmp_path, "tests/python/test_p.py", '''\
        import pytest

        # Verifies: SSP-BR-1
        @pytest.mark.parametrize("x", [1, 2])
        def test_commented(x):
            pass

        def test_docstring():
            """Checks something.

            Verifies: SSP-BR-2
            """

        def test_untagged():
            pass

        class TestGroup:
            # Verifies: SSP-BR-3
            def test_method(self):
                pass

        def helper():
            pass
        ''')
    assert trace.rust_tests(tmp_path) == {
        "src/lib.rs::unit": {"SSP-EQ-1"},
        "tests/t.rs::tagged": {"SSP-EQ-2", "SSP-EQ-3"},
        "tests/t.rs::untagged": None,
        "tests/t.rs::property": {"SSP-EQ-4"},
    }
    assert trace.pytest_tests(tmp_path) == {
        "tests/python/test_p.py::test_commented": {"SSP-BR-1"},
        "tests/python/test_p.py::test_docstring": {"SSP-BR-2"},
        "tests/python/test_p.py::test_untagged": None,
        "tests/python/test_p.py::test_method": {"SSP-BR-3"},
    }

    # CTest: a program of two sources in two variants, a C++ program, and a script.
    write(tmp_path, "CMakeLists.txt", """\
        cmake_minimum_required(VERSION 3.21)
        project(probe LANGUAGES C)
        enable_testing()
        add_executable(prog c/prog.c c/helper.c)
        add_test(NAME prog.a COMMAND prog a)
        add_test(NAME prog.b COMMAND prog b)
        add_executable(untagged c/untagged.c)
        add_test(NAME untagged COMMAND untagged)
        add_test(NAME script COMMAND ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/s/check.cmake)
        add_test(NAME shell COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/s/check.sh arg)
        """)
    write(tmp_path, "c/prog.c", """\
        /* A program.
         * Verifies: SSP-ABI-1, SSP-ABI-2 */
        int helper(void);
        int main(void) { return helper(); }
        """)
    write(tmp_path, "c/helper.c", "int helper(void) { return 0; }\n")
    write(tmp_path, "c/untagged.c", "/* No tag. */\nint main(void) { return 0; }\n")
    write(tmp_path, "s/check.cmake", "# A script.\n# Verifies: SSP-BLD-1\nmessage(STATUS ok)\n")
    write(tmp_path, "s/check.sh", "#!/bin/sh\n# Verifies: SSP-BLD-2\ntrue\n")
    tests, problems = trace.ctest_tests(tmp_path, tmp_path / "build")
    assert problems == []
    assert tests == {
        "c/prog.c": {"SSP-ABI-1", "SSP-ABI-2"},
        "c/untagged.c": None,
        "s/check.cmake": {"SSP-BLD-1"},
        "s/check.sh": {"SSP-BLD-2"},
    }
    # A test command the checker cannot map to a source is reported, not skipped.
    with open(tmp_path / "CMakeLists.txt", "a") as cmake:
        cmake.write('add_test(NAME opaque COMMAND ${CMAKE_COMMAND} -E true)\n')
    tests, problems = trace.ctest_tests(tmp_path, tmp_path / "build")
    assert len(problems) == 1 and "CTest test opaque" in problems[0]


# Verifies: SSP-BLD-5
def test_the_command_line_fails_on_a_broken_trace(tmp_path):
    write(tmp_path, "docs/requirements.md", "| SSP-EQ-1 | a promise | `tests/t.rs::missing` |\n")
    write(tmp_path, "CMakeLists.txt", "cmake_minimum_required(VERSION 3.21)\nproject(p NONE)\nenable_testing()\n")
    run = subprocess.run([sys.executable, str(ROOT / "tests/trace_requirements.py"), str(tmp_path)],
                         capture_output=True, text=True)
    assert run.returncode == 1
    assert "FAIL SSP-EQ-1 names `tests/t.rs::missing`, which is no test" in run.stdout
