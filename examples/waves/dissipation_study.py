#!/usr/bin/python3
"""What damps the standing wave: one switch at a time, at several resolutions.

usage: dissipation_study.py TRIMPS OUTPUT_ROOT [--spacings L0 ...] [--variants NAME ...] [--jobs N]
                            [--reuse] [--report] [--list]

Runs examples/waves/standing_wave.yaml (a = 2 cm in h = 0.2 m; a/l0 = 2, 5, 10 at l0 = 10, 4, 2 mm)
once per variant and spacing, each on one rank, N at a time (default 2), and prints one table row per
run: the period against linear theory, the fraction of the amplitude lost per period (both from
waves.analyse_standing_wave: the first mode's amplitude fitted over four periods), the rise of the
fluid's centre of mass over the run (from the potential energy in steps.csv: a column that dilates
rises, one that settles sinks) and the wall time. Writes OUTPUT_ROOT/dissipation.csv and
OUTPUT_ROOT/dissipation.png (loss per period and period error against a/l0, one line per variant run
at two or more spacings). A variant is a
method and a list of --set overrides (VARIANTS below); --list prints them. A run that fails is
reported with its summary's failure and the table goes on. --reuse keeps any run directory that
already holds a finished run's summary.json (an interrupted study resumes where it stopped);
--report runs nothing and tabulates the runs OUTPUT_ROOT already holds.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True
sys.path.insert(0, HERE)
import waves  # noqa: E402

CASE = os.path.join(HERE, "standing_wave.yaml")

# name: (method, [overrides]). The CMPS-HS paper's methods with one of their switches changed, then enhanced
# with one of its components reverted to what the CMPS-HS paper's methods use.
VARIANTS = {
    "MPS": ("MPS", []),
    "CMPS": ("CMPS", []),
    "CMPS-HS": ("CMPS-HS", []),
    "MPS no collisions": ("MPS", ["collision/enabled=false"]),
    "CMPS-HS no collisions": ("CMPS-HS", ["collision/enabled=false"]),
    "MPS beta 0.90": ("MPS", ["free surface/threshold=0.90"]),
    "CMPS-HS beta 0.90": ("CMPS-HS", ["free surface/threshold=0.90"]),
    "MPS Laplacian 2.1 l0": ("MPS", ["kernel/laplacian radius=2.1"]),
    "MPS Laplacian 4.0 l0": ("MPS", ["kernel/laplacian radius=4.0"]),
    "CMPS-HS Laplacian 4.0 l0": ("CMPS-HS", ["kernel/laplacian radius=4.0"]),
    "MPS gradient 2.1 l0": ("MPS", ["kernel/gradient radius=2.1"]),
    "MPS no clamp": ("MPS", ["pressure/clamp negative=false"]),
    "CMPS-HS no clamp": ("CMPS-HS", ["pressure/clamp negative=false"]),
    "MPS dt / 2": ("MPS", ["time/dt=0.0005"]),
    "CMPS-HS dt / 2": ("CMPS-HS", ["time/dt=0.0005"]),
    "CMPS-HS gradient MPS": ("CMPS-HS", ["scheme/gradient=MPS"]),
    "CMPS-HS + GC": ("CMPS-HS", ["scheme/gradient correction=GC"]),
    "CMPS-HS + shifting": ("CMPS-HS", ["scheme/shifting=optimized"]),
    "enhanced": ("enhanced", []),
    "enhanced dt / 2": ("enhanced", ["time/dt=0.0005"]),
    "enhanced gradient CMPS": ("enhanced", ["scheme/gradient=CMPS"]),
    "enhanced gradient difference": ("enhanced", ["scheme/gradient=difference"]),
    "enhanced no GC": ("enhanced", ["scheme/gradient correction=none"]),
    "enhanced standard Laplacian": ("enhanced", ["scheme/laplacian=standard"]),
    "enhanced HL c = 3": ("enhanced", ["pressure/higher-order laplacian coefficient=3"]),
    "enhanced no ECS": ("enhanced", ["scheme/error compensation=none"]),
    "enhanced no mixed source": ("enhanced", ["pressure/mixed source coefficient=0"]),
    "enhanced collisions": ("enhanced", ["scheme/stabilizer=collision"]),
    "enhanced no stabilizer": ("enhanced", ["scheme/stabilizer=none"]),
    "enhanced no shifting": ("enhanced", ["scheme/shifting=none"]),
    "enhanced number-density surface": ("enhanced", ["scheme/surface detection=number density"]),
    "enhanced no SPP": ("enhanced", ["scheme/space potential=none"]),
    "enhanced gradient 2.1 l0": ("enhanced", ["kernel/gradient radius=2.1"]),
    "enhanced literature radii": ("enhanced", ["kernel/number density radius=2.1", "kernel/gradient radius=2.1",
                                               "kernel/laplacian radius=4.0"]),
}
DEFAULT_VARIANTS = ["MPS", "CMPS", "CMPS-HS", "enhanced"]


def centre_of_mass_rise(run):
    """Rise of the fluid's centre of mass from the first to the last step [m]."""
    with open(os.path.join(run, "steps.csv"), newline="") as f:
        rows = list(csv.reader(f))
    column = rows[0].index("potential energy")
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    spacing, fluid = summary["options"]["spacing"], summary["particles"]["fluid"]
    weight = waves.GRAVITY * summary["options"]["density"] * spacing * spacing * fluid  # per unit width
    return (float(rows[-1][column]) - float(rows[1][column])) / weight


def run_one(trimps, root, name, spacing, reuse, report=False):
    method, overrides = VARIANTS[name]
    directory = os.path.join(root, f"{name.replace(' ', '_').replace('/', '')}_{spacing * 1000:g}mm")
    command = [trimps, CASE, "--quiet", "--output", directory, "--overwrite", "--set", f"method={method}",
               "--set", f"particles/spacing={spacing}"]
    for o in overrides:
        command += ["--set", o]
    if report and not os.path.exists(os.path.join(directory, "summary.json")):
        return None
    if (reuse or report) and os.path.exists(os.path.join(directory, "summary.json")):
        result = subprocess.CompletedProcess(command, 0, "", "")
    else:
        result = subprocess.run(command, capture_output=True, text=True)
    row = {"variant": name, "l0 [mm]": spacing * 1000, "a/l0": waves.TANK_AMPLITUDE / spacing}
    try:
        with open(os.path.join(directory, "summary.json")) as f:
            summary = json.load(f)
        row["wall [s]"] = summary["wall time"]
        if summary["status"] != "completed":
            row["failure"] = summary["failure"]
            return row
        _, _, fit = waves.analyse_standing_wave(directory)
        row["period error"] = fit["period"] / fit["theory"] - 1.0
        row["loss per period"] = fit["loss per period"]
        row["rise [mm]"] = 1000.0 * centre_of_mass_rise(directory)
    except (OSError, ValueError, KeyError) as e:
        row["failure"] = f"{e} (exit {result.returncode}: {result.stderr.strip()[-200:]})"
    return row


def plot(rows, path):
    """Loss per period and period error against a/l0, one line per variant with two or more spacings."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker
    fig, (loss_axis, period_axis) = plt.subplots(1, 2, figsize=(11, 4.2))
    drawn = 0
    colours = plt.get_cmap("tab20").colors
    for name in dict.fromkeys(r["variant"] for r in rows):
        done = sorted((r["a/l0"], r) for r in rows if r["variant"] == name and "failure" not in r)
        if len(done) < 2:
            continue
        x = [a for a, _ in done]
        style = dict(color=colours[drawn % len(colours)], marker="o", label=name)
        loss_axis.plot(x, [100 * r["loss per period"] for _, r in done], **style)
        period_axis.plot(x, [100 * r["period error"] for _, r in done], **style)
        drawn += 1
    if not drawn:
        plt.close(fig)
        return False
    loss_axis.set_ylabel("amplitude lost per period [%]")
    period_axis.set_ylabel("period error against linear theory [%]")
    period_axis.axhline(0.0, color="k", lw=0.8)
    for axis in (loss_axis, period_axis):
        axis.set_xlabel("a / l0")
        axis.set_xscale("log")
        spacings = sorted({r["a/l0"] for r in rows})
        axis.set_xticks(spacings)
        axis.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        axis.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
        axis.grid(alpha=0.3)
    loss_axis.set_ylim(bottom=0.0)
    period_axis.legend(fontsize=7)
    fig.suptitle(f"Standing wave, a = {waves.TANK_AMPLITUDE} m, h = {waves.TANK_DEPTH} m: what each variant does "
                 "with resolution", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("trimps")
    parser.add_argument("root")
    parser.add_argument("--spacings", type=float, nargs="+", default=[0.01, 0.004])
    parser.add_argument("--variants", nargs="+", default=DEFAULT_VARIANTS)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--reuse", action="store_true", help="keep finished runs already in OUTPUT_ROOT")
    parser.add_argument("--report", action="store_true", help="run nothing: tabulate the runs in OUTPUT_ROOT")
    parser.add_argument("--list", action="store_true")
    args = parser.parse_args()
    if args.list:
        for name, (method, overrides) in VARIANTS.items():
            print(f"{name}: method {method} {' '.join('--set ' + o for o in overrides)}")
        return
    unknown = [v for v in args.variants if v not in VARIANTS]
    if unknown:
        sys.exit(f"dissipation_study.py: unknown variants {unknown} (--list shows them)")
    os.makedirs(args.root, exist_ok=True)
    work = [(name, spacing) for spacing in args.spacings for name in args.variants]
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        rows = [r for r in pool.map(lambda job: run_one(args.trimps, args.root, *job, args.reuse, args.report), work)
                if r is not None]
    print(f"standing wave, a = {waves.TANK_AMPLITUDE} m, linear theory T = "
          f"{waves.standing_wave_period(waves.TANK_LENGTH, waves.TANK_DEPTH):.4f} s")
    print(f"{'variant':34s} {'l0':>5s} {'a/l0':>5s} {'period':>8s} {'loss/T':>7s} {'rise':>8s} {'wall':>6s}")
    for r in rows:
        head = f"{r['variant']:34s} {r['l0 [mm]']:5.1f} {r['a/l0']:5.1f}"
        if "failure" in r:
            print(f"{head}  failed: {r['failure'][:100]}")
        else:
            print(f"{head} {r['period error']:+8.1%} {r['loss per period']:7.1%} {r['rise [mm]']:+7.2f}mm "
                  f"{r['wall [s]']:5.0f}s")
    columns = ["variant", "l0 [mm]", "a/l0", "period error", "loss per period", "rise [mm]", "wall [s]", "failure"]
    with open(os.path.join(args.root, "dissipation.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)
    if plot(rows, os.path.join(args.root, "dissipation.png")):
        print(f"wrote {os.path.join(args.root, 'dissipation.png')}")


if __name__ == "__main__":
    main()
