"""Ctrl-C during a run from Python: the run stops, the partial result is kept."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import flotilla


def send_sigint_after(seconds):
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_sigint_stops_a_run_and_keeps_what_it_logged(repo, tmp_path):
    d = flotilla.load(repo / "diagrams/paper/formation.json")
    full = d.run(t_final=0.5)  # its first rows, to compare the partial log with
    start = time.monotonic()
    timer = send_sigint_after(0.5)
    with pytest.raises(KeyboardInterrupt) as caught:
        d.run(out=tmp_path / "run")  # 70 s of simulated time: some seconds of wall time
    timer.join()
    waited = time.monotonic() - start
    e = caught.value
    assert isinstance(e, flotilla.RunInterrupted)
    partial = e.result
    assert partial.status == "interrupted"
    assert 0.0 < partial.end_time < 70.0
    assert len(partial.time) >= 2 and partial.time[-1] <= partial.end_time
    # The rows it has are the full run's rows, bit for bit.
    rows = min(len(partial.time), len(full.time))
    assert np.array_equal(partial.data[:rows], full.data[:rows])
    # The files of a run that did not complete are marked partial, as the command line's.
    assert (tmp_path / "run/signals.csv.partial").exists()
    assert (tmp_path / "run/run.json.partial").exists()
    assert not (tmp_path / "run/run.json").exists()
    assert waited < 60.0  # it stopped, and did not run to the end


def test_sigint_stops_a_sweep_between_or_within_cases(repo, tmp_path):
    timer = send_sigint_after(0.5)
    with pytest.raises(flotilla.RunInterrupted) as caught:
        flotilla.sweep(repo / "diagrams/paper/studies/seeds.json", out=tmp_path / "sweep")
    timer.join()
    partial = caught.value.result
    assert not partial.complete and partial.case_count == 40
    assert len(partial.cases["case"]) < 40
    assert (tmp_path / "sweep/sweep.json.partial").exists()
