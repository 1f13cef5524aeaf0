#!/usr/bin/python3
"""Strong scaling of trimps_benchmark: runs `trimps_benchmark --scaling` on 1 and on 2 ranks (or
--ranks N,M,...) one after the other, then prints, per spacing, the time per step by phase (maximum
over ranks), speed-up = t_base / t_n and parallel efficiency = (base t_base) / (n t_n) overall and per
phase (base: the smallest rank count, normally 1, so efficiency = t1 / (n t_n)), and the
communication figures of every run: owned and ghost particles per rank, bytes sent per step per rank
for migration, ghost construction, ghost refreshes and the ESTIMATED pressure-solve traffic.

The CMake target benchmark_scaling runs this script; by hand:
  /usr/bin/python3 test/benchmark/scaling.py --benchmark <build>/test/benchmark/trimps_benchmark \\
      --mpiexec mpirun --mpiexec-flags "--allow-run-as-root --oversubscribe" \\
      --csv /tmp/benchmark_scaling.csv -- --steps 20 --warmup 3
Arguments after `--` go to trimps_benchmark (e.g. --spacings, --steps, --warmup, --method).
--repeat N runs the rank counts N times, interleaved (1, 2, 1, 2, ...), and keeps each count's
fastest run: on a shared machine other processes only ever add time.
Writes CSV (one row per run: the run's summary plus speedup_* and efficiency_* columns), and beside
it CSV-stem_np<n>.csv and CSV-stem_np<n>_ranks.csv (the runs' own summary and per-rank CSVs).
Only the standard library is used. Time on an otherwise idle machine: before each run the script
waits (--idle-patience) for the machine's CPU use to fall below --idle-limit, and afterwards reports
how much CPU other processes took during the run (column foreign_cpu_during_run).
"""
import argparse
import csv
import os
import resource
import shlex
import subprocess
import sys
import time

PHASES = [  # (CSV column suffix, label)
    ("total", "step (all)"),
    ("distribution", "distribution"),
    ("neighbor_search", "neighbour search"),
    ("operators", "operators"),
    ("matrix_assembly", "matrix assembly"),
    ("preconditioner_setup", "AMG set-up"),
    ("cg_solve", "CG solve"),
    ("other", "other"),
]

BYTES = [  # (CSV column infix, label)
    ("migration", "migration"),
    ("ghost_build", "ghost build"),
    ("halo_refresh", "ghost refreshes"),
    ("ppe_estimate", "PPE est. (CG matvec imports only)"),
]


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    parser.add_argument("--benchmark", required=True, help="the trimps_benchmark executable")
    parser.add_argument("--mpiexec", default="mpiexec", help="MPI launcher (default mpiexec)")
    parser.add_argument("--numproc-flag", default="-n", help="the launcher's rank-count flag (default -n)")
    parser.add_argument("--mpiexec-flags", default="", help="further launcher flags, one string")
    parser.add_argument("--ranks", default="1,2", help="rank counts, comma-separated (default 1,2)")
    parser.add_argument("--csv", default="benchmark_scaling.csv", help="the combined CSV (default %(default)s)")
    parser.add_argument("--repeat", type=int, default=1,
                        help="run every rank count this many times, interleaved, and keep each count's fastest "
                             "run (noise from other processes only ever adds time; default %(default)s)")
    parser.add_argument("--idle-limit", type=float, default=0.1,
                        help="CPU use of the machine (0..1) above which it counts as busy (default %(default)s)")
    parser.add_argument("--idle-patience", type=float, default=600.0,
                        help="seconds to wait for an idle machine before each run (default %(default)s)")
    parser.add_argument("benchmark_args", nargs=argparse.REMAINDER,
                        help="after --: arguments of trimps_benchmark --scaling")
    args = parser.parse_args()
    if args.benchmark_args and args.benchmark_args[0] == "--":
        args.benchmark_args = args.benchmark_args[1:]
    try:
        args.ranks = sorted({int(r) for r in args.ranks.split(",")})
    except ValueError:
        parser.error("--ranks: give integers such as 1,2")
    if not args.ranks or args.ranks[0] < 1:
        parser.error("--ranks: rank counts must be positive")
    return args


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def cpu_seconds():
    """(busy, total) CPU seconds of the whole machine so far, from /proc/stat; None elsewhere."""
    try:
        with open("/proc/stat") as f:
            fields = [float(v) for v in f.readline().split()[1:]]
    except (OSError, ValueError):
        return None
    tick = os.sysconf("SC_CLK_TCK")
    idle = fields[3] + (fields[4] if len(fields) > 4 else 0.0)  # idle + iowait
    return (sum(fields) - idle) / tick, sum(fields) / tick


def busy_fraction(seconds=2.0):
    a = cpu_seconds()
    time.sleep(seconds)
    b = cpu_seconds()
    if a is None or b is None or b[1] <= a[1]:
        return None
    return (b[0] - a[0]) / (b[1] - a[1])


def wait_until_idle(label, limit, patience, quiet_samples=3):
    """Waits up to patience seconds until the machine's CPU use stayed below limit for quiet_samples
    consecutive 2-second samples; warns if it does not. Returns the last sample."""
    deadline = time.monotonic() + patience
    quiet, busy, told = 0, None, False
    while quiet < quiet_samples:
        busy = busy_fraction()
        if busy is None:
            return None
        quiet = quiet + 1 if busy <= limit else 0
        if quiet == 0:
            if time.monotonic() > deadline:
                print(f"scaling.py: warning: the machine is {busy:.0%} busy before the {label} run: timings may be "
                      "disturbed", flush=True)
                return busy
            if not told:
                print(f"scaling.py: the machine is {busy:.0%} busy before the {label} run; waiting (up to "
                      f"{patience:.0f} s) for it to be idle", flush=True)
                told = True
            time.sleep(3.0)
    return busy


def reference_ms():
    """A fixed single-core Python loop, timed (best of 3): a virtual machine's CPU speed can drift
    with its host's load, which no idle check inside the machine sees; runs whose reference times
    differ much were made on a differently fast CPU."""
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        total = 0
        for k in range(1_000_000):
            total += k * k % 7
        best = min(best, time.perf_counter() - start)
    return 1000.0 * best


def child_cpu_seconds():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run(args, ranks, stem):
    summary = f"{stem}_np{ranks}.csv"
    per_rank = f"{stem}_np{ranks}_ranks.csv"
    for path in (summary, per_rank):
        if os.path.exists(path):
            os.remove(path)
    command = ([args.mpiexec, args.numproc_flag, str(ranks)] + shlex.split(args.mpiexec_flags) +
               [args.benchmark, "--scaling"] + args.benchmark_args + ["--csv", summary, "--rank-csv", per_rank])
    busy_before = wait_until_idle(f"{ranks}-rank", args.idle_limit, args.idle_patience)
    reference = reference_ms()
    print("$ " + " ".join(shlex.quote(c) for c in command), flush=True)
    machine_before, child_before, wall_before = cpu_seconds(), child_cpu_seconds(), time.monotonic()
    code = subprocess.call(command)
    machine_after, child_after, wall = cpu_seconds(), child_cpu_seconds(), time.monotonic() - wall_before
    # CPU time the machine spent on anything but this run, as a fraction of all cores during it.
    foreign = None
    if machine_before and machine_after and machine_after[1] > machine_before[1]:
        busy = machine_after[0] - machine_before[0]
        foreign = max(0.0, busy - (child_after - child_before)) / (machine_after[1] - machine_before[1])
        print(f"scaling.py: {ranks}-rank run: {wall:.1f} s; other processes used {foreign:.0%} of the machine's "
              f"CPU meanwhile; CPU reference loop before it {reference:.0f} ms"
              + ("  <-- WARNING: not idle, timings disturbed" if foreign > args.idle_limit else ""), flush=True)
    if code != 0:
        print(f"scaling.py: the {ranks}-rank run exited with {code}", file=sys.stderr)
    if not os.path.exists(summary):
        return code, [], []
    rows = read_csv(summary)
    for row in rows:
        row["machine_busy_before"] = "" if busy_before is None else f"{busy_before:.3f}"
        row["foreign_cpu_during_run"] = "" if foreign is None else f"{foreign:.3f}"
        row["cpu_reference_ms"] = f"{reference:.1f}"
    return code, rows, read_csv(per_rank) if os.path.exists(per_rank) else []


def number(row, key):
    return float(row[key])


def ratio(a, b):
    return a / b if b > 0.0 else float("nan")


def main():
    args = parse_arguments()
    stem = os.path.splitext(args.csv)[0]
    if os.path.dirname(args.csv):
        os.makedirs(os.path.dirname(args.csv), exist_ok=True)
    runs = {}  # ranks -> (summary rows, per-rank rows) of the fastest repetition
    attempts = {n: [] for n in args.ranks}
    worst = 0
    for repetition in range(max(1, args.repeat)):
        for ranks in args.ranks:
            code, summary, per_rank = run(args, ranks, stem)
            worst = max(worst, code)
            if summary:
                total = sum(number(row, "ms_per_step_total") for row in summary)
                attempts[ranks].append(total)
                if ranks not in runs or total < sum(number(row, "ms_per_step_total") for row in runs[ranks][0]):
                    runs[ranks] = (summary, per_rank)
            print(flush=True)
    if args.repeat > 1:
        for n in args.ranks:
            print(f"scaling.py: {n} rank(s): ms/step of the repetitions " +
                  ", ".join(f"{t:.1f}" for t in attempts[n]) + " -> the fastest is reported")
        print(flush=True)
    for n in args.ranks:
        runs.setdefault(n, ([], []))
        for row in runs[n][0]:
            row["repetitions"] = len(attempts[n])
    # The per-run CSVs on disk are those of the last repetition; rewrite them with the kept ones.
    for n in args.ranks:
        for rows, path in ((runs[n][0], f"{stem}_np{n}.csv"), (runs[n][1], f"{stem}_np{n}_ranks.csv")):
            if rows:
                with open(path, "w", newline="") as f:
                    writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
                    writer.writeheader()
                    writer.writerows(rows)
    base = args.ranks[0]
    if not runs[base][0]:
        print("scaling.py: no result of the base run", file=sys.stderr)
        return worst or 3

    combined = []
    for index, base_row in enumerate(runs[base][0]):
        spacing = number(base_row, "spacing")
        print("=" * 100)
        print(f"Strong scaling, 2D dam break, l0 = {spacing:.6g} m: {base_row['fluid']} fluid + {base_row['wall']} "
              f"wall + {base_row['dummy']} dummy = {base_row['total']} particles; {base_row['warmup_steps']} warm-up + "
              f"{base_row['steps']} measured steps; times = ms per measured step, maximum over ranks")
        rows = {n: runs[n][0][index] for n in args.ranks if len(runs[n][0]) > index}
        others = [n for n in args.ranks if n != base and n in rows]
        header = f"{'phase':<18} {f'{base} rank(s)':>11}"
        for n in others:
            header += f" | {f'{n} ranks':>9} {'speed-up':>8} {'effic.':>7}"
        print(header)
        for key, label in PHASES:
            t_base = number(base_row, f"ms_per_step_{key}")
            line = f"{label:<18} {t_base:11.1f}"
            for n in others:
                t_n = number(rows[n], f"ms_per_step_{key}")
                speedup = ratio(t_base, t_n)
                efficiency = ratio(base * t_base, n * t_n)
                line += f" | {t_n:9.1f} {speedup:8.2f} {efficiency:6.0%} "
            print(line)
        print("(speed-up = t_base / t_n, efficiency = base t_base / (n t_n); a phase's maximum over ranks;")
        print(" other = step wall time minus the phases: the driver's Courant reduction, the displacement check)")
        print(f"{'':<18} " + " ".join(f"{f'{n} rank(s)':>11}" for n in [base] + others))
        def info(label, fmt, key):
            print(f"{label:<18} " + " ".join(f"{fmt.format(number(rows[n], key)):>11}" for n in [base] + others))
        info("set-up [s]", "{:.2f}", "setup_seconds")
        info("first step [ms]", "{:.0f}", "first_step_ms")
        info("warm-up 2.. [ms]", "{:.0f}", "later_warmup_ms_per_step")
        info("PPE it. mean", "{:.1f}", "ppe_iterations_mean")
        info("PPE it. max", "{:.0f}", "ppe_iterations_max")
        info("imbalance mean", "{:.3f}", "imbalance_mean")
        info("imbalance max", "{:.3f}", "imbalance_max")
        info("rebalances", "{:.0f}", "rebalances")
        info("migrated/step", "{:.1f}", "migrated_per_step")
        print(f"{'foreign CPU':<18} " + " ".join(f"{rows[n].get('foreign_cpu_during_run', ''):>11}"
                                                   for n in [base] + others)
              + "   (other processes' share of the machine during the run; 0 = idle)")
        print(f"{'CPU ref. [ms]':<18} " + " ".join(f"{rows[n].get('cpu_reference_ms', ''):>11}"
                                                   for n in [base] + others)
              + "   (a fixed Python loop just before the run: equal values = equally fast CPU)")

        print("\nCommunication per step per rank (bytes sent; the PPE figure is an ESTIMATE: one import of the")
        print("ghost unknowns per CG iteration = exported fluid+wall particles x 8 B x iterations; the symmetric")
        print("Gauss-Seidel smoother, the AMG levels, the AMG set-up and the residual check send more):")
        print(f"{'ranks':>5} {'rank':>4} {'owned':>8} {'ghosts':>7} {'g/owned':>7} {'p-ghosts':>8} {'p-export':>8} | "
              + " ".join(f"{label.split(' (')[0]:>15}" for _, label in BYTES) + f" {'sum':>11}")
        for n in [base] + others:
            for r in runs[n][1]:
                if abs(number(r, "spacing") - spacing) > 1e-12 * spacing:
                    continue
                values = [number(r, f"bytes_per_step_{key}") for key, _ in BYTES]
                print(f"{n:5d} {r['rank']:>4} {number(r, 'owned_mean'):8.0f} {number(r, 'ghosts_mean'):7.0f} "
                      f"{number(r, 'ghost_to_owned'):7.4f} {number(r, 'pressure_ghosts_mean'):8.0f} "
                      f"{number(r, 'pressure_exports_mean'):8.0f} | "
                      + " ".join(f"{v:15.0f}" for v in values) + f" {sum(values):11.0f}")
        print("(p-ghosts: ghosts received that carry a PPE unknown; p-export: such particles sent to other ranks)")

        for n in [base] + others:
            out = dict(rows[n])
            out["base_ranks"] = base
            for key, _ in PHASES:
                t_base = number(base_row, f"ms_per_step_{key}")
                t_n = number(rows[n], f"ms_per_step_{key}")
                out[f"speedup_{key}"] = ratio(t_base, t_n)
                out[f"efficiency_{key}"] = ratio(base * t_base, n * t_n)
            combined.append(out)

    if combined:
        fields = list(combined[0].keys())
        with open(args.csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=fields)
            writer.writeheader()
            writer.writerows(combined)
        print(f"\nCSV: {args.csv} (per run: {stem}_np<n>.csv, per rank: {stem}_np<n>_ranks.csv)")
    return worst


if __name__ == "__main__":
    sys.exit(main())
