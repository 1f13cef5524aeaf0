#!/usr/bin/python3
"""Validation: the wall pressure of the Buchner (2002) dam break, the coarse check of
examples/dam_break/buchner.yaml (l0 = H/20, the tank 107 l0 = 3.21 m long, sensors of radius l0).

usage: check_wall_pressure.py TRIMPS CASE.yaml RUN_DIR [trimps options ...]
Runs TRIMPS on CASE at H/20 on one rank (the options after the fixed arguments are passed on:
--set method=CMPS-HS, or --set physics/gravity=-12.26 to see the test fail), computes the
statistics of examples/dam_break/plot_wall_pressure.py on the averaged sensors, prints each
against its limit and fails if any is outside:

1. Dry wall: before the surge can reach the right wall (t sqrt(g/H) < 2.2), |p| <= 0.005 rho g H
   at both sensors (30 Pa). The wall particles there are dry, so the PPE must give them 0; before
   the wall source of `enhanced` took the number-density terms off wall particles, the dry second
   wall layer read its deficit of neighbours as expansion and the sensors sat at -100 to -350 Pa
   (-0.03 to -0.06 rho g H, measured at H/40 and H/80).
2. Rise of P1 (first sample >= 0.1 rho g H) within 0.25 of the experiment's 2.45. Measured with
   enhanced: 2.59 (H/20), 2.60 (H/40), 2.60 (H/80); CMPS-HS 2.77 (H/20), 2.71 (H/40). A gravity
   25 % low (--set physics/gravity=-7.36) delays the surge by 1 - sqrt(0.75) = 13 %, 0.3 in
   t sqrt(g/H), which fails.
3. P1's plateau mean (3.2 <= t sqrt(g/H) <= 5.2) within 20 % of the experiment's 0.54. Measured:
   enhanced 0.490 (H/20), 0.466 (H/40), 0.455 (H/80), that is -9 % to -16 %; 20 % holds them with
   the scatter of a 2 s window of a noisy record (its standard error, std/sqrt(rows between
   independent samples), is about 0.01).
4. P1 never below -0.3 rho g H. Measured lowest: -0.25 (H/20), -0.42 (H/40; one spike at the
   first impact), so this coarse check bounds the H/20 record; the -2 MPa (-350 rho g H) that a
   last step cut to a tenth of the others gave MPS (its source grows as 1/dt^2) is caught by the
   cli test landing_on_the_end, which checks the step.
5. P2 rises to a peak of at least 0.15 rho g H between 4.5 and 6.6 (experiment: 0.236 at 5.59;
   enhanced: 0.93 (H/20, a noise spike on the record), 0.36 (H/40), 0.46 (H/80)): the water that
   runs up the wall and falls back reaches the upper transducer.
6. P1's step-to-step noise (the standard deviation of its 1 ms first difference over the plateau)
   at most 0.3 rho g H. Measured: 0.21 (H/20), 0.14 (H/40), 0.22 (H/80). This is far from the
   0.05 a smooth transducer record would have (docs/dam_break.md explains what sets it); the bound
   catches a sensor or scheme that gets noisier, not one that is good enough.
Wall time about 30 s on one core (800 fluid particles, about 1 900 steps).
"""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "..", "examples", "dam_break")
sys.path.insert(0, EXAMPLE)
import plot_wall_pressure as walls  # noqa: E402

import numpy as np  # noqa: E402

H = 0.6
SPACING = 0.03      # H/20
WALL = 3.21         # 5.366 H to a whole number of spacings (107 l0)


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    trimps, case, run_dir = sys.argv[1:4]
    extra = sys.argv[4:]
    command = [trimps, case, "--output", run_dir, "--overwrite", "--quiet",
               "--set", f"particles/spacing={SPACING}", "--set", f"geometry/tank/x max={WALL}",
               "--set", f"pressure sensors/P1/x={WALL}", "--set", f"pressure sensors/P2/x={WALL}",
               "--set", f"pressure sensors/P1/radius={SPACING}", "--set", f"pressure sensors/P2/radius={SPACING}",
               *extra]
    print(" ".join(command), flush=True)
    if subprocess.call(command) != 0:
        sys.exit("check_wall_pressure: the run failed")
    _, t, series = walls.read_run(run_dir, "average", H)
    s = walls.statistics(t, series)
    dry = t < 2.2
    checks = [
        ("dry-wall |p| before t~ = 2.2, P1", float(np.max(np.abs(series["P1"][dry]))), None, 0.005),
        ("dry-wall |p| before t~ = 2.2, P2", float(np.max(np.abs(series["P2"][dry]))), None, 0.005),
        ("P1 rise", s["P1 rise"], 2.45 - 0.25, 2.45 + 0.25),
        ("P1 plateau mean", s["P1 plateau mean"], 0.54 * 0.8, 0.54 * 1.2),
        ("P1 lowest", s["P1 lowest"], -0.3, None),
        ("P2 peak", s["P2 peak"], 0.15, None),
        ("P1 noise", s["P1 noise"], None, 0.3),
    ]
    failed = 0
    for name, value, low, high in checks:
        ok = np.isfinite(value) and (low is None or value >= low) and (high is None or value <= high)
        failed += not ok
        bounds = f"[{'-inf' if low is None else f'{low:.3f}'}, {'inf' if high is None else f'{high:.3f}'}]"
        print(f"{'ok  ' if ok else 'FAIL'} {name:36s} {value:9.4f}  in {bounds}")
    print(f"(second peak {s['P1 second peak']:.3f} at {s['P1 second peak time']:.2f}, plateau std "
          f"{s['P1 plateau std']:.3f}, P1 samples below -0.05: {s['P1 samples below -0.05']})")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
