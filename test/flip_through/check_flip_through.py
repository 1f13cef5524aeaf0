#!/usr/bin/python3
"""CI check of the coarse flip-through run (examples/flip_through/, l0 = 8 mm) on 2 MPI ranks.

usage: check_flip_through.py TRIMPS CASE.yaml SIZES.sh WORK_DIR [MPIEXEC ARGS...]

Runs MPS, CMPS-HS and enhanced with the coarse options of examples/flip_through/sizes.sh and checks:
  - every run completes (no blow-up, no failed pressure solve);
  - the wall sensor sees the wave hit: around the fastest rise of the water at the wall (t~ = 0),
    its smoothed pressure rises above twice its still-water value rho g d_s, and the fine window
    covers t~ = -500..2000. Whether the pressure also exceeds the quasi-static bound
    rho g (d_s + eta_max), a dynamic impact (impact.py), is printed, not required: at l0 = 8 mm the
    CMPS-HS run (window step 5e-4 s) peaked at 600 Pa against the bound's 873 Pa;
  - CMPS-HS has fewer zero-pressure dropouts after t~ = 500 than MPS: the CMPS-HS paper's finding (Fig. 6)
    that the higher-order source removes the zero-pressure spikes MPS shows on the wall. This is a
    comparison of two runs of the same case, not a tolerance on a number.
  - enhanced shows a dynamic impact (its 1 ms mean above rho g (d_s + eta_max) = 873 Pa) and no
    zero-pressure dropout after t~ = 500. Measured with these options (1 rank): t~ = 0 at 7.246 s, peak
    1803 Pa at t~ = 80 (raw 2668 Pa), 0 dropouts in 94 samples; with the window from 7.12 s, 1638 Pa
    at t~ = -64. examples/flip_through/README.md gives the full-size figures. The margin, about
    1700 against 873 Pa, is the wave's: a scheme that damps the waves as CMPS-HS's does (600 Pa at
    this size) fails it.
Prints every run's impact figures. Exit 0 when every check holds.
"""
import json
import os
import shlex
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # keep the source tree clean of __pycache__
sys.path.insert(0, os.path.join(HERE, "..", "..", "examples", "flip_through"))
import impact  # noqa: E402


def sizes(path, name):
    """The bash array `name` of sizes.sh, as a list."""
    out = subprocess.run(["bash", "-c", f'source "{path}"; printf "%s\\n" "${{{name}[@]}}"'],
                         check=True, capture_output=True, text=True).stdout
    return [line for line in out.splitlines() if line]


def main():
    trimps, case, sizes_file, work = sys.argv[1:5]
    launcher = sys.argv[5:]
    options = sizes(sizes_file, "coarse_options")
    window = [float(v) for v in sizes(sizes_file, "coarse_window")]
    failures = []
    results = {}
    for method in ["MPS", "CMPS-HS", "enhanced"]:
        run = os.path.join(work, method)
        cmd = launcher + [trimps, case, "--quiet", "--output", run, "--overwrite", "--set", f"method={method}"]
        cmd += options
        print(" ".join(shlex.quote(c) for c in cmd), flush=True)
        done = subprocess.run(cmd)
        if done.returncode != 0:
            failures.append(f"{method}: trimps exited with {done.returncode}")
            continue
        with open(os.path.join(run, "summary.json")) as f:
            summary = json.load(f)
        if summary["status"] != "completed":
            failures.append(f"{method}: status {summary['status']}: {summary['failure']}")
        if summary["ranks"] < 2:
            failures.append(f"{method}: ran on {summary['ranks']} rank(s); the check is for 2 or more")
        result, _ = impact.analyse(run, "wall", 0.047, 0.02, 0.069, window)
        impact.record_in_summary(run, result)
        results[method] = result
        if "impact time [s]" not in result:
            failures.append(f"{method}: {result['why']}")
            continue
        if not result["wave reached the wall"]:
            failures.append(f"{method}: the wave did not reach the wall sensor around the fastest rise at "
                            f"t = {result['impact time [s]']:.4f} s: its smoothed pressure peaks at "
                            f"{result['peak pressure [Pa]']:.0f} Pa, below twice the still-water "
                            f"{1000.0 * 9.81 * 0.02:.0f} Pa")
        if not result["span covered"]:
            failures.append(f"{method}: the fine window {window} s does not cover t~ = {result['t~ span']} around "
                            f"the impact at t = {result['impact time [s]']:.4f} s")
        kind = "a dynamic impact" if result["impact detected"] else "no dynamic impact (below the quasi-static bound)"
        print(f"{method}: {kind}; t~ = 0 at t = {result['impact time [s]']:.4f} s, "
              f"peak {result['peak pressure [Pa]']:.0f} Pa at "
              f"t~ = {result['peak t~']:.0f}, {result['dropouts after t~ 500']} zero-pressure dropouts after t~ = 500 "
              f"({result['dropout samples']} of {result['samples after t~ 500']} samples)", flush=True)
    if all(m in results and "impact time [s]" in results[m] for m in ["MPS", "CMPS-HS"]):
        mps, hs = results["MPS"]["dropouts after t~ 500"], results["CMPS-HS"]["dropouts after t~ 500"]
        if not hs < mps:
            failures.append(f"CMPS-HS has {hs} zero-pressure dropouts after t~ = 500, MPS {mps}: expected fewer")
    enhanced = results.get("enhanced", {})
    if "impact time [s]" in enhanced:
        if not enhanced["impact detected"]:
            failures.append(f"enhanced: no dynamic impact: peak {enhanced['peak pressure [Pa]']:.0f} Pa, not above "
                            f"{enhanced['threshold [Pa]']:.0f} Pa")
        if enhanced["dropouts after t~ 500"] != 0:
            failures.append(f"enhanced: {enhanced['dropouts after t~ 500']} zero-pressure dropouts after t~ = 500, "
                            "expected none")
    for f in failures:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
