#!/usr/bin/env python3
"""A run from Python against the same run from the command line, on the five-vessel
formation (diagrams/paper/formation.json, 70 s): wall time of load + run, median of
alternating repeats, as ratios against the command line in the same session.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_vs_cli.py build/flotilla [repeats]

Prints the medians and Python / CLI for a run in memory and a run with out= (which
writes the files `flotilla run --out` writes). A figure, not a test: the machine is shared.
"""

import statistics
import subprocess
import sys
import tempfile
import time
import pathlib

import flotilla

REPO = pathlib.Path(__file__).resolve().parents[1]
DIAGRAM = REPO / "diagrams/paper/formation.json"


def cli_run(executable, out):
    start = time.perf_counter()
    subprocess.run([executable, "run", str(DIAGRAM), "--out", out], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def python_run(out=None):
    start = time.perf_counter()
    result = flotilla.load(DIAGRAM).run(out=out)
    elapsed = time.perf_counter() - start
    assert result.completed
    return elapsed


def main():
    executable = sys.argv[1] if len(sys.argv) > 1 else str(REPO / "build/flotilla")
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    times = {"cli": [], "python": [], "python_out": []}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(repeats):
            times["cli"].append(cli_run(executable, f"{tmp}/cli"))
            times["python"].append(python_run())
            times["python_out"].append(python_run(f"{tmp}/py"))
    cli = statistics.median(times["cli"])
    print(f"five-vessel formation, 70 s, {repeats} alternating repeats (median wall time)")
    print(f"  command line (flotilla run --out):  {cli:.3f} s")
    for key, label in (("python", "Python, run() in memory:"),
                       ("python_out", "Python, run(out=DIR):")):
        median = statistics.median(times[key])
        print(f"  {label:<34} {median:.3f} s   Python / CLI = {median / cli:.3f}")


if __name__ == "__main__":
    main()
