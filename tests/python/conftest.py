"""Fixtures of the Python API's tests (run from ctest: tests/CMakeLists.txt sets
PYTHONPATH to the build's python/ and FLOTILLA_EXECUTABLE to its command line)."""

import csv
import os
import pathlib
import subprocess

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def repo():
    return REPO


@pytest.fixture
def cli():
    """Runs the command line; returns the CompletedProcess (text)."""
    executable = os.environ.get("FLOTILLA_EXECUTABLE")
    if not executable:
        pytest.fail("FLOTILLA_EXECUTABLE is not set (run the tests through ctest)")

    def run(*args, check=True):
        env = {k: v for k, v in os.environ.items()
               if k not in ("FLOTILLA_PATH", "FLOTILLA_PLUGIN_PATH")}
        done = subprocess.run([executable, *map(str, args)], capture_output=True, text=True,
                              env=env, cwd=REPO)
        if check and done.returncode != 0:
            raise AssertionError(f"flotilla {' '.join(map(str, args))} exited "
                                 f"{done.returncode}: {done.stderr}")
        return done

    return run


def read_csv(path):
    """A CSV file's header and its numbers as a 2-D array. The command line writes the
    shortest text that reads back as the same double, so float() gives the exact values."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = np.array([[float(x) for x in row] for row in rows[1:]], dtype=float)
    return header, data.reshape(len(rows) - 1, len(header))


@pytest.fixture(autouse=True)
def no_search_paths(monkeypatch):
    monkeypatch.delenv("FLOTILLA_PATH", raising=False)
    monkeypatch.delenv("FLOTILLA_PLUGIN_PATH", raising=False)
