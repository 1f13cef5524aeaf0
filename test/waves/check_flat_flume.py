#!/usr/bin/python3
"""The piston's waves in a flat flume against first-order wavemaker theory.

usage: check_flat_flume.py TRIMPS CASE.yaml WORK_DIR METHOD [--flume first-order|resolved]
                           [--generation F] [--period F] [--wavenumber F] [--propagation F] [--decay F]
                           [--set KEY=VALUE ...] [-- MPIEXEC ARGS...]

Runs the flume case (first-order: examples/waves/flat_flume.yaml, h = 0.2 m, H = 2 cm, T = 0.8 s;
resolved: flat_flume_resolved.yaml, H = 5 cm) with METHOD and the --set overrides, and fits the first
harmonic at the gauges 0.75 to 5 depths from the paddle, each over whole periods of its steady window
(the full-height train, no reflection yet: waves.FlatFlume). Checks, each with its tolerance:

  - generation: the mean H1 over the three gauges 0.75, 1 and 1.25 depths from the paddle within
    --generation (a fraction) of the target H the first-order stroke was designed for;
  - period: the median over the gauges 2 to 5 depths out of each one's dominant period within
    --period of T;
  - wavenumber: the slope of the first-harmonic phase over the gauges 2 to 5 depths out within
    --wavenumber of linear theory's k;
  - propagation: the mean H1 over the gauges 2 to 5 depths out at least --propagation x H;
  - with --decay: the mean H1 over the gauges 4 to 5 depths out at least --decay x the mean over 2 to
    3 depths (a bound on the damping along the flume, independent of the generated height).
The CTest commands give each tolerance's basis (test/waves/CMakeLists.txt). Prints every gauge's
numbers and the fit H1 = H0 exp(-kappa x). Exit 0 when every check holds.
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # keep the source tree clean of __pycache__
sys.path.insert(0, os.path.join(HERE, "..", "..", "examples", "waves"))
import waves  # noqa: E402

FLUMES = {"first-order": waves.FLAT_FLUME, "resolved": waves.RESOLVED_FLUME}


def mean_height(gauges, low, high, depth):
    chosen = [g["height"] for g in gauges if low * depth - 1e-9 <= g["x"] <= high * depth + 1e-9]
    return sum(chosen) / len(chosen) if chosen else float("nan"), len(chosen)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("trimps")
    parser.add_argument("case")
    parser.add_argument("work")
    parser.add_argument("method")
    parser.add_argument("--flume", choices=sorted(FLUMES), default="first-order")
    parser.add_argument("--generation", type=float, default=0.15)
    parser.add_argument("--period", type=float, default=0.03)
    parser.add_argument("--wavenumber", type=float, default=0.08)
    parser.add_argument("--propagation", type=float, default=0.6)
    parser.add_argument("--decay", type=float)
    parser.add_argument("--set", action="append", default=[], dest="overrides")
    options, launcher = waves.split_launcher(sys.argv[1:])
    args = parser.parse_args(options)
    args.launcher = launcher
    flume = FLUMES[args.flume]
    extra = [option for o in args.overrides for option in ("--set", o)]
    run = waves.run_case(args.launcher, args.trimps, args.case, args.work, args.method, extra)

    gauges, skipped, fit = waves.analyse_flume(run, flume)
    failures = [f"gauge at {x} m: only {n} whole periods in its steady window" for x, n in skipped]
    for g in gauges:
        print(f"gauge x = {g['x']:.2f} m ({g['x'] / flume.depth:.1f} depths): {g['start']:.2f}-{g['end']:.2f} s "
              f"({g['periods']} periods), mean level {g['mean']:.4f} m, H1 = {g['height']:.5f} m "
              f"({g['height'] / flume.height:.3f} of theory), period {g['period']:.4f} s")
    near_mean, near = mean_height(gauges, 0.75, 1.25, flume.depth)
    far = flume.far_field(gauges)
    if near < 3 or len(far) < 3:
        failures.append(f"the case needs three gauges 0.75 to 1.25 depths out and three or more 2 to 5 depths out "
                        f"with steady windows (found {near} and {len(far)})")
    else:
        generated = near_mean / flume.height
        print(f"mean H1 over 0.75-1.25 depths: {generated:.3f} of theory")
        if abs(generated - 1.0) > args.generation:
            failures.append(f"the mean H1 over 0.75-1.25 depths is {generated:.3f} of theory, not within "
                            f"{args.generation:.0%}")
        periods = sorted(g["period"] for g in far)
        middle = len(periods) // 2
        period = periods[middle] if len(periods) % 2 else 0.5 * (periods[middle - 1] + periods[middle])
        print(f"median period over 2-5 depths: {period:.4f} s ({period / flume.period - 1.0:+.1%})")
        if abs(period / flume.period - 1.0) > args.period:
            failures.append(f"median period over 2-5 depths {period:.4f} s, not within "
                            f"{args.period:.0%} of {flume.period} s")
        k = fit["wave_number"]
        print(f"exponential fit over 2-5 depths: H0 = {fit['paddle_height']:.5f} m "
              f"({fit['paddle_height'] / flume.height:.3f} "
              f"of theory {flume.height} m), decay kappa = {fit['decay']:.3f} /m; wavenumber {k:.3f} /m "
              f"({k / flume.k:.3f} of theory {flume.k:.3f} /m)")
        if abs(k / flume.k - 1.0) > args.wavenumber:
            failures.append(f"wavenumber {k:.3f} /m, not within {args.wavenumber:.0%} of {flume.k:.3f} /m")
        mean_far = sum(g["height"] for g in far) / len(far) / flume.height
        print(f"mean H1 over 2-5 depths: {mean_far:.3f} of theory")
        if mean_far < args.propagation:
            failures.append(f"mean H1 over 2-5 depths is {mean_far:.3f} of theory, below {args.propagation}")
        if args.decay is not None:
            early, _ = mean_height(gauges, 2.0, 3.0, flume.depth)
            late, _ = mean_height(gauges, 4.0, 5.0, flume.depth)
            print(f"mean H1 over 4-5 depths / mean over 2-3 depths: {late / early:.3f}")
            if not late / early >= args.decay:
                failures.append(f"the waves lose more than {1 - args.decay:.0%} of their height from 2-3 to 4-5 depths "
                                f"({late / early:.3f})")
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
