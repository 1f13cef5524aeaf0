#!/usr/bin/python3
"""Validation: the Martin & Moyce (1952) dam break with CMPS-HS at l0 = a/20.

usage: check_dam_break.py TRIMPS CASE.yaml RUN_DIR [--data martin_moyce_1952.csv] [--max-retreat N]
                          [trimps options ...]
Runs TRIMPS on CASE (examples/dam_break/martin_moyce.yaml) into RUN_DIR at l0 = a/20 on one rank,
with the options after the fixed arguments passed on (e.g. --set physics/gravity=-19.62 to see
the test fail), and checks, printing every measured value against its limit:

1. The surge front stays in the band -9 % <= (Z_sim - Z_exp)/Z_exp <= +24 % at every data point
   with T <= 3 (13 points; the run interpolated at the data's T), and its speed dZ/dT over
   1.9 <= T <= 3 (least-squares slopes of the run's rows and of the 7 data points there) is within
   11 % of the data's (1.35).
2. The fluid particle count of the last snapshot equals the first's, and every position and
   velocity in it is finite; no fluid particle is more than l0 outside the tank.
3. The front is monotonically non-decreasing up to T = 3 within one l0: no row lies more than l0
   behind the largest front before it (the leading edge may jitter by a particle, not retreat).
   --max-retreat N allows N l0 instead, for a scheme that sheds single particles from the tip:
   the surge front sensor stops at a gap of 2 l0, so when a tip particle runs away from the body
   the front falls back by that gap (see test/dam_break/CMakeLists.txt for the measured case).

Basis (measured with examples/dam_break/resolution_study.sh, MPS, CMPS and CMPS-HS at l0 = a/10,
a/20, a/40; the table is in docs/validation.md, "Dam break (Martin & Moyce 1952)"):
- Every computed front runs ahead of Martin & Moyce's from T = 0.84 on. At the first point
  (T = 0.41, the front has moved 0.1a) the runs are at -4.3 % to +0.6 %; the lead is largest at
  T = 1.19 (+14.2 % to +20.3 %) and falls to +3.7 % to +10.4 % at T = 2.98. Delaying each run's
  clock by dT = 0.175-0.265 (9-14 ms) leaves only 2.8-3.2 % RMS, and the front speed over
  1.9 <= T <= 3 agrees with the data's (1.27-1.42 against 1.35, -6.0 % to +5.2 %): the gap is an
  offset in time, not a wrong speed. That is what a release that is not instantaneous (as it is in
  the model) does to the measured front, and refining does not remove it: the lead grows from a/10
  to a/40 and converges (largest deviation, CMPS-HS: +14.2, +18.1, +20.3 %; MPS +17.4, +19.0,
  +19.5 %). The band therefore pins the model's measured lead; it does not claim agreement with the
  experiment to within it.
- Band: from the least to the largest deviation measured at any spacing with any method, widened
  by one spacing of front discretisation at this test's l0 (the front is resolved to a particle,
  l0/a = 0.05) at the point where each extreme occurs: -4.3 % - 0.05/1.11 = -8.8 % -> -9 %;
  +20.3 % + 0.05/1.44 = +23.8 % -> +24 %. This test's run (CMPS-HS, a/20) measures -1.6 % .. +18.1 %.
- Speed: the largest measured deviation (6.0 %) plus twice the standard error of the data's own
  slope (0.031, 2.3 %): 10.6 % -> 11 %. A release delay shifts the front in time but leaves this
  speed alone, so this part of the comparison needs no allowance for it.
- It fails for a wrong gravity (the run's; T keeps g = 9.81), measured by hand at a/20:
  g x 2 (--set physics/gravity=-19.62): 12 of 13 points out of the band (+64 % at worst), speed
  +63 %; g x 1.25: 5 points out (+28 %), speed +19 %; g x 0.75: inside the band (-7.7 % at
  worst) but speed -19 %; g x 0.5: 9 points out (-25 %), speed -38 %.
Wall time about 5 s on one core (800 fluid particles, about 460 steps).
"""
import csv
import json
import math
import os
import subprocess
import sys

import h5py
import numpy as np

A = 0.05715            # column width [m] (2.25 in)
G = 9.81               # the experiment's gravity, used for T whatever the run's gravity
T_MAX = 3.0            # data points compared
BAND = (-0.09, 0.24)   # relative deviation allowed, see the docstring
SPEED_WINDOW = (1.9, 3.0)
SPEED_TOLERANCE = 0.11  # relative, on dZ/dT over SPEED_WINDOW
SPACING = A / 20       # the CI spacing
DT_CAP = 5.0e-4        # the case's step cap at a/20 (the Courant limit takes over once it moves)
TANK_X_MAX = 6 * A     # the case's tank (walls at x = 0 and 6a, floor at y = 0), pinned here too


def read_data(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#")) if r]
    assert rows[0] == ["T", "Z"], f"{path}: header {rows[0]}"
    return np.array([[float(v) for v in r] for r in rows[1:]])


def snapshot(path):
    with h5py.File(path, "r") as f:
        return f["kind"][:], f["coordinates"][:], f["velocity"][:], float(f.attrs["time"])


def main():
    args = sys.argv[1:]
    if len(args) < 3:
        sys.exit(__doc__)
    trimps, case, run_dir = args[:3]
    extra = args[3:]
    data_path = os.path.join(os.path.dirname(os.path.abspath(case)), "martin_moyce_1952.csv")
    max_retreat = 1.0
    while extra[:1] in (["--data"], ["--max-retreat"]):
        if extra[0] == "--data":
            data_path = extra[1]
        else:
            max_retreat = float(extra[1])
        extra = extra[2:]
    data = read_data(data_path)

    command = [trimps, case, "--output", run_dir, "--overwrite", "--quiet",
               "--set", f"particles/spacing={SPACING!r}", "--set", f"time/dt={DT_CAP!r}",
               "--set", "geometry/tank/x min=0.0", "--set", f"geometry/tank/x max={TANK_X_MAX!r}",
               "--set", "output/snapshot interval=0"] + extra
    print(" ".join(command), flush=True)
    completed = subprocess.run(command)
    if completed.returncode != 0:
        sys.exit(f"FAIL: trimps exited with {completed.returncode}")

    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(run_dir, "sensors.csv")) as f:
        rows = list(csv.reader(f))
    column = rows[0].index("surge front")
    history = np.array([[float(r[0]), float(r[column])] for r in rows[1:] if r])
    l0 = summary["options"]["spacing"]
    scale = math.sqrt(2.0 * G / A)
    T, Z = history[:, 0] * scale, history[:, 1] / A   # x_wall = 0 in the case
    failures = []

    # 1. The band.
    points = data[data[:, 0] <= T_MAX]
    if T[-1] < points[-1, 0]:
        failures.append(f"the run ends at T = {T[-1]:.2f}, before the last data point T = {points[-1, 0]}")
    if not np.all(np.isfinite(Z)):
        failures.append("the surge front has non-finite values")
    relative = (np.interp(points[:, 0], T, Z) - points[:, 1]) / points[:, 1]
    print(f"surge front against Martin & Moyce, band {100 * BAND[0]:+.0f} % .. {100 * BAND[1]:+.0f} %:")
    for (Te, Ze), r in zip(points, relative):
        inside = BAND[0] <= r <= BAND[1]
        print(f"  T = {Te:4.2f}  Z_exp = {Ze:4.2f}  Z_sim = {Ze * (1 + r):5.3f}  {100 * r:+6.1f} %"
              f"{'' if inside else '  OUT OF BAND'}")
        if not inside:
            failures.append(f"front at T = {Te}: {100 * r:+.1f} % outside {100 * BAND[0]:+.0f}..{100 * BAND[1]:+.0f} %")

    window = (data[:, 0] >= SPEED_WINDOW[0]) & (data[:, 0] <= SPEED_WINDOW[1])
    rows_in = (T >= SPEED_WINDOW[0]) & (T <= SPEED_WINDOW[1])
    speed_exp = np.polyfit(data[window, 0], data[window, 1], 1)[0]
    speed_sim = np.polyfit(T[rows_in], Z[rows_in], 1)[0] if np.count_nonzero(rows_in) >= 2 else math.nan
    speed_dev = speed_sim / speed_exp - 1.0
    print(f"front speed dZ/dT over {SPEED_WINDOW[0]} <= T <= {SPEED_WINDOW[1]}: {speed_sim:.3f} against "
          f"{speed_exp:.3f} ({100 * speed_dev:+.1f} %, limit +-{100 * SPEED_TOLERANCE:.0f} %)")
    if not abs(speed_dev) <= SPEED_TOLERANCE:
        failures.append(f"front speed {100 * speed_dev:+.1f} % off the data's")

    # 2. Particles kept, finite, inside the tank.
    snapshots = sorted(os.listdir(os.path.join(run_dir, "snapshots")))
    kind0, _, _, _ = snapshot(os.path.join(run_dir, "snapshots", snapshots[0]))
    kind, position, velocity, time = snapshot(os.path.join(run_dir, "snapshots", snapshots[-1]))
    fluid0, fluid = int(np.count_nonzero(kind0 == 0)), int(np.count_nonzero(kind == 0))
    print(f"fluid particles: {fluid0} at t = 0, {fluid} at t = {time:.4f} s (summary: {summary['particles']['fluid']})")
    if not (fluid == fluid0 == summary["particles"]["fluid"]):
        failures.append(f"fluid particle count changed: {fluid0} -> {fluid}")
    finite = np.all(np.isfinite(position)) and np.all(np.isfinite(velocity))
    print(f"positions and velocities finite: {bool(finite)}")
    if not finite:
        failures.append("non-finite positions or velocities in the last snapshot")
    xf, yf = position[kind == 0, 0], position[kind == 0, 1]
    outside = np.count_nonzero((xf < -l0) | (xf > TANK_X_MAX + l0) | (yf < -l0))
    print(f"fluid particles more than l0 outside the tank: {outside} (x in [{xf.min():.4f}, {xf.max():.4f}], "
          f"y >= {yf.min():.4f}; walls at x = 0 and {TANK_X_MAX:.4f}, floor y = 0)")
    if outside:
        failures.append(f"{outside} fluid particles left the tank")

    # 3. Monotonic up to T = 3 within one l0.
    early = history[T <= T_MAX, 1]
    retreat = float(np.max(np.maximum.accumulate(early) - early)) if len(early) else 0.0
    print(f"largest retreat of the front below its running maximum up to T = {T_MAX}: {retreat * 1e3:.3f} mm "
          f"(limit {max_retreat:g} l0 = {max_retreat * l0 * 1e3:.3f} mm)")
    if retreat > max_retreat * l0 * (1 + 1e-9):
        failures.append(f"the front retreats by {retreat:.5f} m > {max_retreat:g} l0 before T = {T_MAX}")

    print(f"run: {summary['steps']} steps, {summary['wall time']:.1f} s wall, {summary['method']}, l0 = {l0} m")
    if failures:
        print("FAIL:\n  " + "\n  ".join(failures))
        sys.exit(1)
    print("PASS")


if __name__ == "__main__":
    main()
