"""The GIL is released while a run integrates: other Python threads go on, and runs in
several threads give the numbers they give alone."""

import threading
import time

import numpy as np

import flotilla


def test_another_thread_runs_while_a_diagram_integrates(repo):
    d = flotilla.load(repo / "diagrams/paper/formation.json")
    ticks = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    time.sleep(0.05)
    before = ticks[0]
    start = time.monotonic()
    d.run(t_final=8)
    seconds = time.monotonic() - start
    during = ticks[0] - before
    stop.set()
    counter.join()
    # With the GIL held, the counter could not run at all during the run (1 ms sleeps:
    # hundreds of ticks a second when it can).
    assert seconds > 0.2
    assert during > 20 * seconds


def test_runs_in_threads_equal_runs_alone(repo):
    paths = [repo / "diagrams/examples/van_der_pol_stiff.json",
             repo / "diagrams/examples/mass_spring_damper.json",
             repo / "diagrams/paper/formation.json"]
    alone = [flotilla.load(p).run(t_final=2).data for p in paths]
    together = [None] * len(paths)

    def work(i):
        together[i] = flotilla.load(paths[i]).run(t_final=2).data

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(paths))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(alone, together):
        assert np.array_equal(a, b)


def test_one_diagram_run_from_several_threads_gives_its_numbers(repo):
    # Fcn keeps an evaluation stack between calls: the runs of one Diagram take turns.
    d = flotilla.load(repo / "diagrams/examples/van_der_pol_fcn.json")
    alone = d.run(t_final=300000, output_interval=50).data  # about a second
    results = [None] * 3

    def work(i):
        results[i] = d.run(t_final=300000, output_interval=50).data

    threads = [threading.Thread(target=work, args=(i,)) for i in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert np.array_equal(r, alone)


def test_blocks_while_another_thread_loads(repo):
    done = []

    def load_many():
        for _ in range(20):
            flotilla.load(repo / "diagrams/examples/mass_spring_damper.json")
        done.append(True)

    loader = threading.Thread(target=load_many)
    loader.start()
    for _ in range(20):
        assert "Gain" in flotilla.blocks()
    loader.join()
    assert done == [True]


def test_to_pandas_without_pandas_says_what_is_missing(repo, monkeypatch):
    import sys
    import pytest
    r = flotilla.load(repo / "diagrams/examples/mass_spring_damper.json").run()
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas now fails
    with pytest.raises(ImportError, match="needs pandas"):
        r.to_pandas()
