#!/usr/bin/env python3
"""Compares a run of diagrams/heading_autopilot.json with its closed form.

Usage: check_closed_form.py SIGNALS_CSV

The PD-controlled Nomoto ship T psi'' + (1 + K Kd) psi' + K Kp psi = K Kp psi_ref, from
rest, is psi(t) = psi_ref (1 - exp(-sigma t) (cos(wd t) + sigma / wd sin(wd t))), with
sigma = (1 + K Kd) / (2 T) and wd = sqrt(K Kp / T - sigma^2). Exits 1 when psi or r
differs from it by more than 1e-8 rad (rad/s) at any logged time, or the log is not the
expected 121 rows.
"""
import csv
import math
import sys

K, T, KP, KD, PSI_REF = 0.5, 10.0, 2.0, 8.0, 0.5
TOLERANCE = 1e-8


def closed_form(t):
    sigma = (1 + K * KD) / (2 * T)
    wd = math.sqrt(K * KP / T - sigma * sigma)
    decay = math.exp(-sigma * t)
    psi = PSI_REF * (1 - decay * (math.cos(wd * t) + sigma / wd * math.sin(wd * t)))
    r = PSI_REF * decay * (sigma * sigma / wd + wd) * math.sin(wd * t)  # d psi / dt
    return psi, r


def main(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if len(rows) != 121:
        print(f"check_closed_form: {path}: {len(rows)} rows, expected 121 (t = 0, 0.5, ..., 60)")
        return 1
    worst = 0.0
    for row in rows:
        t = float(row["time"])
        psi, r = closed_form(t)
        worst = max(worst, abs(float(row["psi"]) - psi), abs(float(row["r"]) - r))
    ok = worst <= TOLERANCE
    print(f"check_closed_form: {path}: largest |error| {worst:.3g} over {len(rows)} rows "
          f"({'within' if ok else 'above'} {TOLERANCE:g})")
    return 0 if ok else 1


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
