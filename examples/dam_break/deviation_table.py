#!/usr/bin/python3
"""Merges the per-run deviation files that plot_front.py --stats writes into one table of the
surge front's deviation from Martin & Moyce (1952) by spacing and method, printed as Markdown
(for docs/validation.md) and written as CSV.

usage: deviation_table.py STATS.csv [STATS.csv ...] --csv OUT.csv
Rows are sorted by method (MPS, CMPS, CMPS-HS) and then from the coarsest spacing to the finest, so
each method's resolution trend reads top to bottom.
"""
import argparse
import csv
import sys

ORDER = {"MPS": 0, "CMPS": 1, "CMPS-HS": 2, "enhanced": 3}
COLUMNS = ["method", "a/l0", "fluid particles", "steps", "wall time [s]", "points", "mean rel dev", "max rel dev",
           "rms rel dev", "best time shift", "rms rel dev shifted"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("stats", nargs="+", metavar="STATS.csv")
    parser.add_argument("--csv", required=True, help="the merged table")
    args = parser.parse_args()

    rows = []
    for path in args.stats:
        with open(path) as f:
            rows += list(csv.DictReader(f))
    if not rows:
        sys.exit("no rows in " + " ".join(args.stats))
    rows.sort(key=lambda r: (ORDER.get(r["method"], 9), r["method"], float(r["a/l0"])))

    with open(args.csv, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS + ["run"], extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)

    points = {r["points"] for r in rows}
    print(f"Surge front against Martin & Moyce (1952), relative deviation (Z_sim - Z_exp)/Z_exp over the "
          f"{'/'.join(sorted(points))} data points with T <= 3; shift: the delay dT that best aligns the run with the data")
    print()
    print("| method | l0 | fluid particles | steps | wall [s] | mean dev | max dev | RMS dev | shift dT | RMS after shift |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['method']} | a/{float(r['a/l0']):.0f} | {int(r['fluid particles']):,} | {r['steps']} | "
              f"{float(r['wall time [s]']):.1f} | {100 * float(r['mean rel dev']):+.1f} % | "
              f"{100 * float(r['max rel dev']):+.1f} % | {100 * float(r['rms rel dev']):.1f} % | "
              f"{float(r['best time shift']):.3f} | {100 * float(r['rms rel dev shifted']):.1f} % |".replace(",", " "))
    print()
    print(f"wrote {args.csv}")


if __name__ == "__main__":
    main()
