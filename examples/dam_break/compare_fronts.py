#!/usr/bin/python3
"""Compares the surge front of dam-break runs, read from their snapshots, with each other and with
Martin & Moyce (1952): the front is the largest x of a fluid particle plus half a spacing, as
Z = front / a against T = t sqrt(2 g / a). Works for 2D and 3D runs alike (a 3D case has no surge
front sensor yet), so it is what compares a narrow 3D tank with the 2D case at the same spacing.

usage: compare_fronts.py RUN_DIR [RUN_DIR ...] --a A --spacing L0 [--until T] [--check TOL] [--png OUT.png]

Prints, at each of Martin & Moyce's times up to --until (default 2.9: the front reaches the wall of
a 4a tank at T ~ 2.95), every run's Z and the mean deviation of each run from the data. With
--check TOL and two runs, exits 1 unless the two runs' fronts differ by at most TOL (in column
widths) at every such time. Uses Debian's python3-h5py, numpy and (for --png) matplotlib."""
import argparse
import csv
import glob
import math
import os
import sys

import h5py
import numpy as np

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "martin_moyce_1952.csv")


def measured():
    with open(DATA) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    return [(float(t), float(z)) for t, z in rows[1:]]


def front_history(directory, a, spacing):
    history = []
    for path in sorted(glob.glob(os.path.join(directory, "snapshots", "snapshot_*.h5"))):
        with h5py.File(path, "r") as snapshot:
            x = snapshot["coordinates"][:, 0]
            fluid = snapshot["kind"][:] == 0
            history.append((snapshot.attrs["time"] * math.sqrt(2 * 9.81 / a), (x[fluid].max() + spacing / 2) / a))
    if len(history) < 2:
        sys.exit(f"{directory}: fewer than two snapshots")
    return np.array(history)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--a", type=float, required=True, help="the column's width [m]")
    parser.add_argument("--spacing", type=float, required=True, help="the particle spacing l0 [m]")
    parser.add_argument("--until", type=float, default=2.9)
    parser.add_argument("--check", type=float)
    parser.add_argument("--png")
    args = parser.parse_args()
    histories = [front_history(run, args.a, args.spacing) for run in args.runs]
    data = [(t, z) for t, z in measured() if t <= args.until and all(t <= h[-1, 0] for h in histories)]
    print("T      Martin & Moyce  " + "  ".join(os.path.basename(os.path.normpath(r)) for r in args.runs))
    fronts = []
    for t, z in data:
        row = [float(np.interp(t, h[:, 0], h[:, 1])) for h in histories]
        fronts.append(row)
        print(f"{t:5.2f}  {z:5.2f}           " + "  ".join(f"{v:5.2f}" for v in row))
    fronts = np.array(fronts)
    for k, run in enumerate(args.runs):
        print(f"{run}: mean deviation from the data {np.mean(fronts[:, k] - [z for _, z in data]):+.3f} a")
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        figure, axes = plt.subplots(figsize=(6, 4))
        axes.plot([t for t, _ in measured()], [z for _, z in measured()], "ko", label="Martin & Moyce (1952)")
        for run, h in zip(args.runs, histories):
            axes.plot(h[:, 0], h[:, 1], label=os.path.basename(os.path.normpath(run)))
        axes.set_xlabel("T = t (2g/a)^1/2")
        axes.set_ylabel("Z = front / a")
        axes.legend()
        figure.tight_layout()
        figure.savefig(args.png, dpi=120)
        print(f"wrote {args.png}")
    if args.check is not None:
        if len(args.runs) != 2:
            sys.exit("--check compares exactly two runs")
        worst = float(np.max(np.abs(fronts[:, 0] - fronts[:, 1])))
        print(f"largest difference between the two runs: {worst:.3f} a (tolerance {args.check} a)")
        if not worst <= args.check:
            print("FAILED")
            sys.exit(1)
        print("passed")


if __name__ == "__main__":
    main()
