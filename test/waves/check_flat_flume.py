#!/usr/bin/python3
"""The piston's waves in a flat flume against first-order wavemaker theory (issue 5).

usage: check_flat_flume.py TRIMPS CASE.yaml WORK_DIR METHOD [MPIEXEC ARGS...]

Runs examples/waves/flat_flume.yaml (h = 0.2 m, H = 2 cm, T = 0.8 s, l0 = h/20, dt = T/1600, 5 s)
with METHOD and fits the first harmonic at the gauges 0.75 to 5 depths from the paddle, each over
whole periods of its steady window (the full-height train, no reflection yet: waves.FlatFlume).
Checks (measured with MPS at dt = 0.5 ms on 1 and 2 ranks; at 1 ms in brackets):

  - generation: the mean H1 over the three gauges 0.75, 1 and 1.25 depths from the paddle is
    within 15 % of the target H the first-order stroke was designed for. Basis: the flume's damping
    (kappa ~ 0.5 /m, below) takes 10 % over one depth; the paddle's first evanescent mode is 1.5 %
    of the progressive wave at 0.75 depth and in quadrature with it (k1 h = 2.71), so it changes
    the height by 0.01 %. A wrong transfer function (deep water: 33 % low; shallow water: +6 %,
    passes) or a paddle that loses stroke misses. Three gauges, not one: the one gauge at one depth
    read 0.896 and 0.913 (1 and 2 ranks), 0.878 with the hierarchy reused and 0.818 with MueLu's
    drop tolerance 0.01: PPE solutions that agree to the 1e-8 tolerance give particle
    realisations whose local wave heights differ by that much. The three-gauge mean read 0.865
    (drop tolerance 0.01) and 0.860 (none), 2 ranks.
  - period: the median over the gauges 2 to 5 depths out of each one's dominant period (a cosine
    fitted with free frequency over two or three steady periods) within 3 % of T: a train not at the
    paddle's period (a seiche of the flume, 4.3 s; a wrong paddle frequency) misses by far. One
    gauge's fit on MPS's irregular train scatters by up to 4 % (a run with the solver's hierarchy
    reused: 0.768-0.833 s over the seven gauges, median 0.804 s), so one gauge alone is no test of
    the paddle's period. Measured two depths out: +1.5 %, +1.1 % (-0.3 %), +4.1 % (reused
    hierarchy, 2 ranks); medians: +0.5 % (reused hierarchy, 2 ranks).
  - wavenumber: the slope of the first-harmonic phase over the gauges 2 to 5 depths out within 8 %
    of linear theory's k. Measured -1.4 %, -3.5 % (-2.5 %, -8.1 %); a deep-water k is 11 % off.
  - propagation: the mean H1 over the gauges 2 to 5 depths out at least 0.6 of H. This is a bound
    on the scheme's numerical damping, not agreement: MPS at h/20 loses a third of the height
    within 5 depths (measured 0.70 and 0.71; 0.62-0.64 at dt = 1 ms). README, "Known limitation".
Prints every gauge's numbers and the fit H1 = H0 exp(-kappa x). Exit 0 when every check holds.
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # keep the source tree clean of __pycache__
sys.path.insert(0, os.path.join(HERE, "..", "..", "examples", "waves"))
import waves  # noqa: E402

FLUME = waves.FLAT_FLUME  # examples/waves/flat_flume.yaml
GENERATION_TOLERANCE = 0.15
PERIOD_TOLERANCE = 0.03
WAVE_NUMBER_TOLERANCE = 0.08
PROPAGATION_MINIMUM = 0.6


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    trimps, case, work, method, launcher = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:]
    run = waves.run_case(launcher, trimps, case, work, method)

    gauges, skipped, fit = waves.analyse_flume(run, FLUME)
    failures = [f"gauge at {x} m: only {n} whole periods in its steady window" for x, n in skipped]
    for g in gauges:
        print(f"gauge x = {g['x']:.2f} m ({g['x'] / FLUME.depth:.1f} depths): {g['start']:.2f}-{g['end']:.2f} s "
              f"({g['periods']} periods), mean level {g['mean']:.4f} m, H1 = {g['height']:.5f} m "
              f"({g['height'] / FLUME.height:.3f} of theory), period {g['period']:.4f} s")
    near = [g for g in gauges if 0.75 * FLUME.depth - 1e-9 <= g["x"] <= 1.25 * FLUME.depth + 1e-9]
    far = FLUME.far_field(gauges)
    if len(near) < 3 or len(far) < 3:
        failures.append(f"the case needs three gauges 0.75 to 1.25 depths out and three or more 2 to 5 depths out "
                        f"with steady windows (found {len(near)} and {len(far)})")
    else:
        generated = sum(g["height"] for g in near) / len(near) / FLUME.height
        print(f"mean H1 over 0.75-1.25 depths: {generated:.3f} of theory")
        if abs(generated - 1.0) > GENERATION_TOLERANCE:
            failures.append(f"the mean H1 over 0.75-1.25 depths is {generated:.3f} of theory, not within "
                            f"{GENERATION_TOLERANCE:.0%}")
        periods = sorted(g["period"] for g in far)
        middle = len(periods) // 2
        period = periods[middle] if len(periods) % 2 else 0.5 * (periods[middle - 1] + periods[middle])
        print(f"median period over 2-5 depths: {period:.4f} s ({period / FLUME.period - 1.0:+.1%})")
        if abs(period / FLUME.period - 1.0) > PERIOD_TOLERANCE:
            failures.append(f"median period over 2-5 depths {period:.4f} s, not within "
                            f"{PERIOD_TOLERANCE:.0%} of {FLUME.period} s")
        k = fit["wave_number"]
        print(f"exponential fit over 2-5 depths: H0 = {fit['paddle_height']:.5f} m ({fit['paddle_height'] / FLUME.height:.3f} "
              f"of theory {FLUME.height} m), decay kappa = {fit['decay']:.3f} /m; wavenumber {k:.3f} /m "
              f"({k / FLUME.k:.3f} of theory {FLUME.k:.3f} /m)")
        if abs(k / FLUME.k - 1.0) > WAVE_NUMBER_TOLERANCE:
            failures.append(f"wavenumber {k:.3f} /m, not within {WAVE_NUMBER_TOLERANCE:.0%} of {FLUME.k:.3f} /m")
        mean_far = sum(g["height"] for g in far) / len(far) / FLUME.height
        print(f"mean H1 over 2-5 depths: {mean_far:.3f} of theory")
        if mean_far < PROPAGATION_MINIMUM:
            failures.append(f"mean H1 over 2-5 depths is {mean_far:.3f} of theory, below {PROPAGATION_MINIMUM}")
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
