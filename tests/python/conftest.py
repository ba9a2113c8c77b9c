"""Shared fixtures: the release library (built by cargo, which does nothing when it is up
to date), Basilisk 2.12.1's module, and a summary of the measured figures that pytest
prints at the end of the run."""

import subprocess

import pytest

from bindings import LIBRARY, ROOT, Library

SUMMARY = pytest.StashKey[list]()


def pytest_configure(config):
    config.stash[SUMMARY] = []


def pytest_terminal_summary(terminalreporter, config):
    lines = config.stash[SUMMARY]
    if lines:
        terminalreporter.section("sunsafepoint against Basilisk 2.12.1 and exact arithmetic")
        for line in lines:
            terminalreporter.write_line(line)


@pytest.fixture(scope="session")
def summary(pytestconfig):
    """Appends lines to the end-of-run summary."""
    return pytestconfig.stash[SUMMARY].extend


@pytest.fixture(scope="session")
def library():
    subprocess.run(["cargo", "build", "--release", "--lib", "--locked", "--quiet"], cwd=ROOT, check=True)
    assert LIBRARY.is_file(), f"cargo did not leave {LIBRARY}"
    return Library()


@pytest.fixture(scope="session")
def basilisk():
    from basilisk_oracle import Basilisk

    return Basilisk()
