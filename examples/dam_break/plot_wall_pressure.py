#!/usr/bin/python3
"""Compares the wall pressure of dam-break runs (buchner.yaml) with Buchner's (2002) transducers P1
and P2: p/(rho g H) against t sqrt(g/H), the measured curves drawn behind, and a table of what a
coastal engineer reads off such a record.

Each run's sensor column (default '<P> average', the transducer-like reading; see docs/sensors.md,
"Wall pressure sensors") is resampled to 1 ms by linear interpolation (the runs write a row every
millisecond, at the step that reaches it), then, in dimensionless time t~ = t sqrt(g/H):
- rise: the first sample at or above 0.1 (five times the experiment's noise before the surge
  arrives); for the experiment's P1 this rule gives 2.48;
- plateau mean, std: over 3.2 <= t~ <= 5.2 (P1), where the experiment holds about 0.54;
- noise: the standard deviation of the first difference of the 1 ms samples over the plateau
  (a smooth record has ~0, white noise of std s has s sqrt 2); the experiment's own, from its
  irregularly sampled digitization, is not comparable and is not quoted;
- second peak: the largest sample over 5.2 <= t~ <= 6.6 (P1; the experiment: 0.88 at 5.83);
- P2 peak: the largest sample over 4.5 <= t~ <= 6.6 (the experiment: 0.236 at 5.59);
- negatives: the samples below 0, and below -0.05, from the start to the end of the run.

usage: plot_wall_pressure.py RUN_DIR [RUN_DIR ...] [--column average|raw] [--png OUT.png]
                             [--table OUT.csv] [--height 0.6] [--title TEXT]
Each RUN_DIR is a trimps run directory of buchner.yaml (sensors.csv with P1 and P2, summary.json).
Uses Debian's python3-matplotlib and numpy only.
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
COLOURS = {"MPS": "tab:gray", "CMPS": "tab:blue", "CMPS-HS": "tab:red", "enhanced": "tab:green"}
GRAVITY = 9.81
RISE_LEVEL = 0.1
PLATEAU = (3.2, 5.2)
SECOND_PEAK = (5.2, 6.6)
P2_PEAK = (4.5, 6.6)
FIELDS = ["run", "method", "H/l0", "fluid particles", "steps", "wall time [s]", "column",
          "P1 rise", "P1 plateau mean", "P1 plateau std", "P1 noise", "P1 second peak", "P1 second peak time",
          "P1 negative samples", "P1 samples below -0.05", "P1 lowest",
          "P2 rise", "P2 peak", "P2 peak time", "P2 negative samples", "P2 samples below -0.05", "P2 lowest"]


def read_experiment(probe):
    path = os.path.join(HERE, f"buchner2002_{probe}.csv")
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#")) if r]
    return np.array([[float(v) for v in r] for r in rows[1:]])


def read_run(directory, column_kind, height):
    with open(os.path.join(directory, "summary.json")) as f:
        summary = json.load(f)
    path = os.path.join(directory, "sensors.csv")
    with open(path) as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = np.array([[float(v) if v not in ("", "nan") else np.nan for v in r] for r in rows[1:] if r])
    density = summary["options"]["density"]
    scale = density * GRAVITY * height
    t = data[:, 0]
    # 1 ms samples from the first full millisecond to the last row
    grid = np.arange(np.ceil(t[0] * 1000.0), np.floor(t[-1] * 1000.0 + 1e-9) + 1) / 1000.0
    series = {}
    for probe in ("P1", "P2"):
        name = f"{probe} {column_kind}"
        if name not in header:
            sys.exit(f"{path}: no column '{name}' (columns: {header})")
        series[probe] = np.interp(grid, t, data[:, header.index(name)]) / scale
    return summary, grid * np.sqrt(GRAVITY / height), series


def rise(t, p):
    above = np.nonzero(p >= RISE_LEVEL)[0]
    return float(t[above[0]]) if above.size else float("nan")


def within(t, p, window):
    mask = (t >= window[0]) & (t <= window[1])
    return t[mask], p[mask]


def peak(t, p, window):
    tw, pw = within(t, p, window)
    if pw.size == 0:
        return float("nan"), float("nan")
    k = int(np.argmax(pw))
    return float(pw[k]), float(tw[k])


def statistics(t, series):
    p1, p2 = series["P1"], series["P2"]
    _, plateau = within(t, p1, PLATEAU)
    s = {"P1 rise": rise(t, p1)}
    s["P1 plateau mean"] = float(np.mean(plateau)) if plateau.size else float("nan")
    s["P1 plateau std"] = float(np.std(plateau)) if plateau.size else float("nan")
    s["P1 noise"] = float(np.std(np.diff(plateau))) if plateau.size > 2 else float("nan")
    s["P1 second peak"], s["P1 second peak time"] = peak(t, p1, SECOND_PEAK)
    s["P2 rise"] = rise(t, p2)
    s["P2 peak"], s["P2 peak time"] = peak(t, p2, P2_PEAK)
    for probe, p in (("P1", p1), ("P2", p2)):
        s[f"{probe} negative samples"] = int(np.count_nonzero(p < 0.0))
        s[f"{probe} samples below -0.05"] = int(np.count_nonzero(p < -0.05))
        s[f"{probe} lowest"] = float(np.min(p))
    return s


def experiment_statistics():
    s = {}
    for probe in ("P1", "P2"):
        e = read_experiment(probe)
        s[f"{probe} rise"] = float(e[np.nonzero(e[:, 1] >= RISE_LEVEL)[0][0], 0])
    e1, e2 = read_experiment("P1"), read_experiment("P2")
    _, plateau = within(e1[:, 0], e1[:, 1], PLATEAU)
    s["P1 plateau mean"] = float(np.mean(plateau))
    s["P1 second peak"], s["P1 second peak time"] = peak(e1[:, 0], e1[:, 1], SECOND_PEAK)
    s["P2 peak"], s["P2 peak time"] = peak(e2[:, 0], e2[:, 1], P2_PEAK)
    return s


def label(summary, height):
    return f"{summary['method']}, H/{height / summary['options']['spacing']:.0f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--column", choices=["average", "raw"], default="average")
    parser.add_argument("--png")
    parser.add_argument("--table")
    parser.add_argument("--height", type=float, default=0.6, help="column height H [m]")
    parser.add_argument("--title", default="Dam break (Buchner 2002): wall pressure")
    args = parser.parse_args()

    results = []
    for directory in args.runs:
        summary, t, series = read_run(directory, args.column, args.height)
        s = statistics(t, series)
        s.update({"run": directory, "method": summary["method"],
                  "H/l0": round(args.height / summary["options"]["spacing"], 3),
                  "fluid particles": summary["particles"]["fluid"], "steps": summary["steps"],
                  "wall time [s]": round(summary["wall time"], 1), "column": args.column})
        results.append((summary, t, series, s))

    reference = experiment_statistics()
    print(f"{'run':34s} {'rise':>6s} {'plateau':>8s} {'std':>6s} {'noise':>6s} {'2nd peak':>9s} {'at':>6s} "
          f"{'neg':>5s} {'<-.05':>5s} {'lowest':>8s} {'P2 peak':>8s} {'at':>6s}")
    print(f"{'experiment (Buchner 2002)':34s} {reference['P1 rise']:6.2f} {reference['P1 plateau mean']:8.3f} "
          f"{'':>6s} {'':>6s} {reference['P1 second peak']:9.3f} {reference['P1 second peak time']:6.2f} "
          f"{'':>5s} {'':>5s} {'':>8s} {reference['P2 peak']:8.3f} {reference['P2 peak time']:6.2f}")
    for summary, _, _, s in results:
        print(f"{label(summary, args.height):34s} {s['P1 rise']:6.2f} {s['P1 plateau mean']:8.3f} "
              f"{s['P1 plateau std']:6.3f} {s['P1 noise']:6.3f} {s['P1 second peak']:9.3f} "
              f"{s['P1 second peak time']:6.2f} {s['P1 negative samples']:5d} {s['P1 samples below -0.05']:5d} "
              f"{s['P1 lowest']:8.3f} {s['P2 peak']:8.3f} {s['P2 peak time']:6.2f}")
    if args.table:
        with open(args.table, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=FIELDS)
            writer.writeheader()
            experiment = {k: reference.get(k, "") for k in FIELDS}
            experiment.update({"run": "experiment", "method": "Buchner (2002)", "H/l0": "", "fluid particles": "",
                               "steps": "", "wall time [s]": "", "column": ""})
            writer.writerow(experiment)
            for _, _, _, s in results:
                writer.writerow({k: (round(v, 4) if isinstance(v, float) else v) for k, v in s.items()})
    if args.png:
        spacings = sorted({summary["options"]["spacing"] for summary, *_ in results})
        styles = ["-", "--", ":", "-."]
        fig, axes = plt.subplots(2, 1, figsize=(10, 8.5), sharex=True)
        for ax, probe, top in ((axes[0], "P1", 1.6), (axes[1], "P2", 0.6)):
            e = read_experiment(probe)
            ax.plot(e[:, 0], e[:, 1], "ko", ms=3.5, label="experiment (Buchner 2002)", zorder=5)
            for summary, t, series, _ in results:
                style = styles[spacings.index(summary["options"]["spacing"]) % len(styles)]
                # MPS and CMPS swing by several rho g H: drawn faint, so the others stay readable
                faint = summary["method"] in ("MPS", "CMPS")
                ax.plot(t, series[probe], style, lw=0.7 if faint else 0.9, alpha=0.45 if faint else 1.0,
                        color=COLOURS.get(summary["method"], None), label=label(summary, args.height))
            ax.axhline(0.0, color="k", lw=0.5)
            ax.set_ylim(-0.3, top)
            ax.set_ylabel(f"{probe}: p / (rho g H)")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7.5, ncol=2, loc="upper left")
        axes[0].axvspan(*PLATEAU, color="0.9", zorder=0)
        axes[1].set_xlabel("t sqrt(g/H)")
        axes[1].set_xlim(1.5, 7.5)
        axes[0].set_title(f"{args.title} ({args.column} sensor column)")
        fig.tight_layout()
        fig.savefig(args.png, dpi=120)


if __name__ == "__main__":
    main()
