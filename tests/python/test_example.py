"""examples/python/formation.py runs and draws its figures."""

import csv
import os
import subprocess
import sys

import numpy as np


def test_the_formation_example_writes_figure_4_and_the_bars(repo, tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, str(repo / "examples/python/formation.py"),
                           "--out", str(tmp_path), "--t-final", "5"],
                          capture_output=True, text=True, env=env, cwd=repo, timeout=600)
    assert done.returncode == 0, done.stderr
    import matplotlib.image
    for name, (height, width) in {"fig4_trajectories.png": (620, 1400),
                                  "wdot_L2.png": (450, 800)}.items():
        image = matplotlib.image.imread(tmp_path / name)
        assert image.shape[:2] == (height, width)
        # Drawn: many distinct colours, not a blank canvas.
        assert len(np.unique(image.reshape(-1, image.shape[2]), axis=0)) > 50
    with open(tmp_path / "comparison.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    wdot = [r for r in rows if r["metric"] == "wdot_L2"]
    assert len(wdot) == 5
    # PNDSC's learning rate is the smaller, for every vessel (the paper's claim).
    assert all(float(r["pndsc"]) < float(r["ndsc"]) for r in wdot)
    assert "wrote" in done.stdout
