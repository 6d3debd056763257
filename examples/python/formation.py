#!/usr/bin/env python3
"""Section 3's comparison from Python: PNDSC against NDSC on the five-vessel formation
(diagrams/paper/formation.json), Figure 4 (the paths in the x-y plane, with the leader)
and the bars of ||W_hat_dot_i||_L2 per vessel, drawn with Matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/formation.py --out out/python

writes OUT/fig4_trajectories.png, OUT/wdot_L2.png and OUT/comparison.csv (the metrics
side by side); --t-final shortens the runs (the paper's is 70 s).
"""

import argparse
import csv
import os
import pathlib

import matplotlib

matplotlib.use("Agg")  # files, no window
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import flotilla  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[2]
VESSELS = 5


def figure4(comparison, path):
    """The formation's paths for each choice, the leader dashed (Figure 4)."""
    fig, axes = plt.subplots(1, 2, figsize=(14, 6.2))
    for ax, choice in zip(axes, ["ndsc", "pndsc"]):
        run = comparison.runs[choice]
        for i in range(1, VESSELS + 1):
            ax.plot(run[f"x{i}"], run[f"y{i}"], label=f"vessel {i}")
        ax.plot(run["x0"], run["y0"], "k--", linewidth=2, label="leader")
        ax.set_title(choice.upper())
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_aspect("equal")
        ax.legend(loc="upper right", fontsize="small")
    fig.suptitle("Figure 4: formation trajectories in the x-y plane")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def wdot_bars(comparison, path):
    """||W_hat_dot_i||_L2 of each vessel, the two choices side by side."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    index = np.arange(1, VESSELS + 1)
    width = 0.38
    for k, choice in enumerate(["pndsc", "ndsc"]):
        values = comparison.metrics[choice]["wdot_L2"]
        ax.bar(index + (k - 0.5) * width, values, width, label=choice.upper())
    ax.set_xticks(index, [f"vessel {i}" for i in index])
    ax.set_ylabel("||dW/dt||_L2")
    ax.set_yscale("log")
    ax.set_title("Learning rates: ||W_hat_dot_i||_L2 per vessel")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def write_table(comparison, path):
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        columns = list(comparison.table)
        writer.writerow(columns)
        for row in zip(*(comparison.table[c] for c in columns)):
            writer.writerow([repr(float(x)) if isinstance(x, (float, np.floating)) else x
                             for x in row])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="out/python", help="folder for the figures")
    parser.add_argument("--t-final", type=float, default=None,
                        help="final time of both runs [s] (default: the diagram's, 70 s)")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    comparison = flotilla.compare(REPO / "diagrams/paper/formation.json", variant="adaptation",
                                  choices=["pndsc", "ndsc"], t_final=args.t_final)
    if not comparison.completed:
        raise SystemExit("a run did not complete: " +
                         "; ".join(r.message for r in comparison.runs.values()))
    figure4(comparison, os.path.join(args.out, "fig4_trajectories.png"))
    wdot_bars(comparison, os.path.join(args.out, "wdot_L2.png"))
    write_table(comparison, os.path.join(args.out, "comparison.csv"))
    for choice in comparison.choices:
        run = comparison.runs[choice]
        print(f"{choice}: {run.stats['steps']} steps, {run.stats['wall_seconds']:.2f} s, "
              f"wdot_L2 = {np.round(comparison.metrics[choice]['wdot_L2'], 1).tolist()}")
    print(f"wrote {args.out}/fig4_trajectories.png, wdot_L2.png and comparison.csv")


if __name__ == "__main__":
    main()
