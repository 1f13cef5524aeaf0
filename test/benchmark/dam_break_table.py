#!/usr/bin/python3
"""The dam-break benchmark of docs/performance.md in one command: runs trimps_benchmark on N ranks
(default 2) at l0 = 3.65, 2, 1 and 0.5 mm, each for 0.1 s of physics (at most --max-steps steps,
default 1200: the finest spacing's fixed step count, 0.05 s), once with the case defaults (the MueLu hierarchy reused,
rebuilt every 10 steps or on iteration growth) and once with a fresh set-up every step, plus the
STREAM-like triad for the machine's memory bandwidth; then prints one Markdown table per setting
with the peers' figures quoted, the ratio of the two settings per spacing, the surge-front check
(the two settings must agree to 1 %), and a roofline estimate of the PPE solve.

The CMake target benchmark_dam_break runs this script; by hand:
  /usr/bin/python3 test/benchmark/dam_break_table.py --benchmark <build>/test/benchmark/trimps_benchmark \\
      --mpiexec "mpirun --allow-run-as-root --oversubscribe" --output <dir>
Keep the machine otherwise idle: its speed drifts by up to 1.4x over minutes, so the two settings
run interleaved per spacing and only rows of one run compare.

Roofline (an estimate, stated as such): per CG iteration the fine level is read 6 times (the CG
matrix-vector product, the V-cycle's residual, and the forward and backward sweeps of the pre- and
post-smoothing symmetric Gauss-Seidel), each pass 12 bytes per stored entry (value + column index)
plus 24 bytes per row (row pointer, the vector read and written), plus about 15 vector sweeps of
8 bytes per row for CG's own updates and dot products; the coarser levels add about 15 %. Bytes per
iteration / measured ms per iteration gives the bandwidth the solve attains, compared with the
triad's.
"""
import argparse
import csv
import os
import shlex
import subprocess
import sys

SPACINGS = [0.00365, 0.002, 0.001, 0.0005]
PEERS = "0.12-0.22 M particle-steps/s (two open-source MPS codes, diagonal-preconditioned Krylov, OpenMP on both cores)"
SETTINGS = [("reuse", []), ("fresh", ["--set", "solver/preconditioner rebuild interval=1"])]


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    parser.add_argument("--benchmark", required=True, help="the trimps_benchmark executable")
    parser.add_argument("--mpiexec", default="mpiexec", help="MPI launcher and its flags, one string")
    parser.add_argument("--numproc-flag", default="-n", help="the launcher's rank-count flag (default -n)")
    parser.add_argument("--ranks", type=int, default=2, help="MPI ranks (default 2)")
    parser.add_argument("--output", default=".", help="directory for the CSVs (default .)")
    parser.add_argument("--physics-time", type=float, default=0.1, help="seconds of physics per spacing (0.1)")
    parser.add_argument("--max-steps", type=int, default=1200, help="at most this many steps per spacing (1200)")
    parser.add_argument("--spacings", default=",".join(str(s) for s in SPACINGS), help="comma-separated l0 [m]")
    return parser.parse_args()


def run(command):
    print("+", " ".join(shlex.quote(c) for c in command), flush=True)
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"dam_break_table: {command[0]} failed ({result.returncode}):\n{result.stdout}\n{result.stderr}")
    return result.stdout


def read_row(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if len(rows) != 1:
        sys.exit(f"dam_break_table: {path}: expected one row, found {len(rows)}")
    return {k: (v if k == "status" else float(v)) for k, v in rows[0].items()}


def bytes_per_iteration(row):
    rows = row["fluid"] + row["wall"]  # pressure unknowns
    fine = 6 * (12 * row["ppe_nonzeros_mean"] + 24 * rows) + 15 * 8 * rows
    return 1.15 * fine


def main():
    a = parse_arguments()
    os.makedirs(a.output, exist_ok=True)
    launcher = shlex.split(a.mpiexec) + [a.numproc_flag, str(a.ranks)]
    stream = run(launcher + [a.benchmark, "--stream"]).strip()
    bandwidth = float(stream.split("rank(s), ")[1].split(" GB/s")[0])
    results = {name: [] for name, _ in SETTINGS}
    for spacing in [float(s) for s in a.spacings.split(",")]:
        for name, extra in SETTINGS:
            path = os.path.join(a.output, f"dam_break_{name}_{spacing:g}.csv")
            run(launcher + [a.benchmark, "--spacings", repr(spacing), "--physics-time", repr(a.physics_time),
                            "--max-steps", str(a.max_steps), "--csv", path] + extra)
            results[name].append(read_row(path))

    print(f"\n{stream}\nPeers on this machine: {PEERS}.\n")
    for name, _ in SETTINGS:
        print(f"**{name}** ({'hierarchy reused: case defaults' if name == 'reuse' else 'MueLu set-up every step'}), "
              f"{a.ranks} ranks, 0.1 s of physics or {a.max_steps} steps:\n")
        print("| l0 [mm] | particles | steps | ms/step | neighbours | operators | assembly | AMG set-up | CG | "
              "PPE it mean/max | set-ups | M particle-steps/s | peak KB/particle | front x [m] | tolerance |")
        print("|" + "---|" * 15)
        for r in results[name]:
            print(f"| {1000 * r['spacing']:.2f} | {int(r['total'])} | {int(r['steps'])} | "
                  f"{r['ms_per_step_total']:.1f} | "
                  f"{r['ms_per_step_neighbor_search']:.1f} | {r['ms_per_step_operators']:.1f} | "
                  f"{r['ms_per_step_matrix_assembly']:.1f} | {r['ms_per_step_preconditioner_setup']:.1f} | "
                  f"{r['ms_per_step_cg_solve']:.1f} | "
                  f"{r['ppe_iterations_mean']:.1f} / {int(r['ppe_iterations_max'])} | "
                  f"{int(r['preconditioner_setups'])} | {r['million_particle_steps_per_s']:.3f} | "
                  f"{r['peak_bytes_per_particle'] / 1024:.2f} | {r['surge_front_m']:.5f} | {r['ppe_tolerance']:.0e} |")
        print()

    print("| l0 [mm] | reuse / fresh, time per step | front difference | cost per particle-step vs 2 mm (reuse) | "
          "PPE iterations vs 2 mm (reuse) | CG ms/iteration | roofline MB/iteration | attained GB/s (triad "
          f"{bandwidth:.1f}) |")
    print("|" + "---|" * 8)
    reference = next((r for r in results["reuse"] if abs(r["spacing"] - 0.002) < 1e-12), results["reuse"][0])
    per_particle_step = lambda r: r["ms_per_step_total"] / r["total"]
    worst_front = 0.0
    for reuse, fresh in zip(results["reuse"], results["fresh"]):
        front = abs(reuse["surge_front_m"] - fresh["surge_front_m"]) / fresh["surge_front_m"]
        worst_front = max(worst_front, front)
        ms_per_iteration = reuse["ms_per_step_cg_solve"] / max(reuse["ppe_iterations_mean"], 1e-30)
        megabytes = bytes_per_iteration(reuse) / 1e6
        print(f"| {1000 * reuse['spacing']:.2f} | {reuse['ms_per_step_total'] / fresh['ms_per_step_total']:.2f} | "
              f"{100 * front:.3f} % | {per_particle_step(reuse) / per_particle_step(reference):.2f} | "
              f"{reuse['ppe_iterations_mean'] / reference['ppe_iterations_mean']:.2f} | {ms_per_iteration:.2f} | "
              f"{megabytes:.1f} | {megabytes / ms_per_iteration:.1f} |")
    print(f"\nsurge front: the settings agree to {100 * worst_front:.3f} % (the limit is 1 %)")
    return 0 if worst_front <= 0.01 else 1


if __name__ == "__main__":
    sys.exit(main())
