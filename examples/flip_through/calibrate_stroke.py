#!/usr/bin/python3
"""Calibrates the paddle stroke of the flip-through flume, as the CMPS-HS paper did: at fixed period, the
stroke is adjusted until the water level at the wall swings between the measured crest (+6.9 cm)
and trough (-1.6 cm, both relative to the still water level).

usage: calibrate_stroke.py TRIMPS CASE.yaml OUTPUT_DIR [--stroke S0] [--iterations N]
         [--waves T0 T1] [--gauge wall] [--match swing|trough] [--launcher "mpirun -np 2"]
         [-- extra trimps options]

One stroke has one free parameter, so it matches one number: the swing crest + trough (8.5 cm,
the default) or the trough alone (--match trough); the crest and trough reached are reported
apart. The wall gauge's crest is the flip-through jet's run-up, which answers the stroke steeply
(l0 = 8 mm, CMPS-HS: -8 % stroke took the crest from +7.9 to +4.7 cm, the trough only from -2.2
to -1.9 cm), so the trough is the better-conditioned target. Each iteration runs the case without
its fine window up to T1, measures every complete wave in [T0, T1] at the gauge (from one
down-crossing of the still water level to the next; the crest: the highest level between them; the
trough: the lowest), and rescales the stroke by target / measured (swing or trough; both grow with
the stroke; the rescaling is damped by half to stay clear of breaking on the way). The default window, 6.0-8.4 s,
holds the third wave, the one whose impact flip_through.yaml analyses: its trough near 7.1 s and
its crest near 7.5 s, between down-crossings near 6.3 and 7.9 s. Writes OUTPUT_DIR/calibration.csv
and prints the stroke to put in the case file (wavemaker/stroke).
"""
import argparse
import csv
import json
import os
import shlex
import subprocess
import sys

sys.dont_write_bytecode = True  # keep the source tree clean of __pycache__
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import impact  # noqa: E402


def wall_levels(run_dir, gauge, swl, t0, t1, band=0.005):
    """Crest and trough elevations (relative to swl) of each wave in [t0, t1] at the gauge.

    Waves are cut at down-crossings of the still water level; a down-crossing counts only once the
    level has been more than `band` above it since the last one, so that ripples do not split a wave.
    """
    cols = impact.read_columns(os.path.join(run_dir, "sensors.csv"))
    t, eta = cols["time"], [v - swl for v in cols[gauge]]
    keep = [i for i in range(len(t)) if t0 <= t[i] <= t1 and eta[i] == eta[i]]
    # Armed at the start if the level is above the still water level there: the window may open on
    # the back of a crest, and its down-crossing then starts the first wave.
    downs, armed = [], bool(keep) and eta[keep[0]] > 0.0
    for previous, i in zip(keep, keep[1:]):
        armed = armed or eta[i] > band
        if armed and eta[previous] > 0.0 >= eta[i]:
            downs.append(i)
            armed = False
    crests, troughs = [], []
    for a, b in zip(downs, downs[1:]):
        segment = [eta[i] for i in range(a, b + 1)]
        crests.append(max(segment))
        troughs.append(-min(segment))
    return crests, troughs


def main():
    argv = sys.argv[1:]
    extra = []
    if "--" in argv:
        extra = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("trimps")
    ap.add_argument("case")
    ap.add_argument("output")
    ap.add_argument("--stroke", type=float, default=0.0, help="first stroke [m] (0: first-order theory)")
    ap.add_argument("--iterations", type=int, default=3)
    ap.add_argument("--waves", nargs=2, type=float, default=[6.0, 8.4], metavar=("T0", "T1"))
    ap.add_argument("--gauge", default="wall")
    ap.add_argument("--swl", type=float, default=0.152, help="still water level [m]")
    ap.add_argument("--crest", type=float, default=0.069)
    ap.add_argument("--trough", type=float, default=0.016)
    ap.add_argument("--match", choices=["swing", "trough"], default="swing",
                    help="the number the stroke matches: crest + trough, or the trough alone")
    ap.add_argument("--launcher", default="", help="e.g. 'mpirun --allow-run-as-root -np 2'")
    args = ap.parse_args(argv)

    os.makedirs(args.output, exist_ok=True)
    target = args.crest + args.trough if args.match == "swing" else args.trough
    measure = (lambda crest, trough: crest + trough) if args.match == "swing" else (lambda crest, trough: trough)
    stroke = args.stroke
    rows = []
    for it in range(args.iterations + 1):
        run = os.path.join(args.output, f"iteration_{it}")
        cmd = shlex.split(args.launcher) + [args.trimps, args.case, "--quiet", "--output", run, "--overwrite",
                                            "--set", f"time/end={args.waves[1]}",
                                            "--set", "time/fine window/enabled=false",
                                            "--set", f"wavemaker/stroke={stroke}"] + extra
        print("calibrate:", " ".join(shlex.quote(c) for c in cmd), flush=True)
        subprocess.run(cmd, check=True)
        with open(os.path.join(run, "summary.json")) as f:
            used = json.load(f)["wavemaker"]["stroke"]
        crests, troughs = wall_levels(run, args.gauge, args.swl, *args.waves)
        if not crests:
            sys.exit(f"calibrate: no complete wave at gauge '{args.gauge}' in {args.waves} s: lengthen the window")
        crest, trough = sum(crests) / len(crests), sum(troughs) / len(troughs)
        rows.append([it, used, crest, trough, crest + trough, len(crests)])
        print(f"calibrate: iteration {it}: stroke {used:.5f} m -> crest {100 * crest:+.2f} cm, trough "
              f"{-100 * trough:+.2f} cm, swing {100 * (crest + trough):.2f} cm "
              f"({args.match} target {100 * target:.2f}) over {len(crests)} waves", flush=True)
        if it == args.iterations:
            break
        stroke = used * (1.0 + 0.5 * (target / measure(crest, trough) - 1.0))
    with open(os.path.join(args.output, "calibration.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["iteration", "stroke [m]", "crest [m]", "trough [m]", "swing [m]", "waves"])
        w.writerows(rows)
    best = min(rows, key=lambda r: abs(measure(r[2], r[3]) - target))
    print(f"calibrate: best stroke {best[1]:.5f} m (swing {100 * best[4]:.2f} cm, crest {100 * best[2]:+.2f} cm, "
          f"trough {-100 * best[3]:+.2f} cm): set wavemaker/stroke to it")


if __name__ == "__main__":
    main()
