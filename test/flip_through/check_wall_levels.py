#!/usr/bin/python3
"""calibrate_stroke.wall_levels on synthetic wall records with known crests and troughs.

The stroke calibration rescales the paddle stroke by the measured swing at the wall, so a wave cut
wrongly (a ripple splitting a wave, or the first wave lost because the window opens on the back of
a crest, as it did in the first calibration run at l0 = 8 mm) would steer it. Each record is a
periodic surface elevation about the still water level swl, written as a sensors.csv:

  - a cosine, the window opening on the back of a crest less than the 5 mm ripple band above the
    still water level: every complete wave is found (the first too), crest and trough
    equal the amplitude to the sampling resolution (1e-4 m at 200 samples a period);
  - the same with 3 mm ripples at 20 times the frequency: the ripples' own crossings (inside the
    5 mm band) do not split the waves;
  - an asymmetric wave (crest 6.9 cm, trough 1.6 cm, like the CMPS-HS paper's wall level): crest and trough
    apart;
  - a window without any complete wave gives no wave.
Exit 0 when every case holds.
"""
import math
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # keep the source tree clean of __pycache__
sys.path.insert(0, os.path.join(HERE, "..", "..", "examples", "flip_through"))
import calibrate_stroke  # noqa: E402

SWL, PERIOD, SAMPLES = 0.152, 1.7, 200
TOLERANCE = 1e-4  # [m]: a crest sampled 1/200 period off its top is low by a (1 - cos(pi/100)) < 1e-4 a


def write_record(directory, elevation, t_end):
    """Writes DIRECTORY/sensors.csv with a 'wall' gauge reading swl + elevation(t); returns DIRECTORY."""
    os.makedirs(directory)
    path = os.path.join(directory, "sensors.csv")
    dt = PERIOD / SAMPLES
    with open(path, "w") as f:
        f.write("time,wall raw,wall\n")
        for n in range(int(t_end / dt) + 1):
            t = n * dt
            f.write(f"{t!r},0.0,{SWL + elevation(t)!r}\n")
    return directory


def asymmetric(crest, trough):
    """A wave with a sharp crest and a flat trough: the crest part of a cosine above 0 scaled to
    the crest, the rest to the trough (continuous, one down- and one up-crossing a period)."""
    def elevation(t):
        c = math.cos(2.0 * math.pi * t / PERIOD)
        return crest * c if c > 0.0 else trough * c
    return elevation


def main():
    failures = []

    def expect(label, got, crests, troughs):
        ok = (len(got[0]) == len(crests) and len(got[1]) == len(troughs)
              and all(abs(a - b) <= TOLERANCE for a, b in zip(got[0], crests))
              and all(abs(a - b) <= TOLERANCE for a, b in zip(got[1], troughs)))
        print(f"{label}: crests {[round(c, 5) for c in got[0]]}, troughs {[round(c, 5) for c in got[1]]}"
              f" (expected {len(crests)} waves of {crests[:1]}, {troughs[:1]}): {'ok' if ok else 'FAIL'}")
        if not ok:
            failures.append(label)

    with tempfile.TemporaryDirectory() as work:
        a = 0.04
        # Crests at t = k T; the window opens on the back of the crest at 5 T, 3.8 mm above the still
        # water level (inside the 5 mm band, as the first calibration run at 8 mm did: +4.8 mm), and
        # ends at 8.4 T: down-crossings at 5.25, 6.25, 7.25, 8.25 T, three complete waves.
        run = write_record(os.path.join(work, "cosine"), lambda t: a * math.cos(2.0 * math.pi * t / PERIOD),
                           t_end=10 * PERIOD)
        expect("cosine, window opening on a crest's back",
               calibrate_stroke.wall_levels(run, "wall", SWL, 5.235 * PERIOD, 8.4 * PERIOD), [a] * 3, [a] * 3)

        run = write_record(os.path.join(work, "ripples"),
                           lambda t: a * math.cos(2.0 * math.pi * t / PERIOD)
                           + 0.003 * math.sin(40.0 * math.pi * t / PERIOD), t_end=10 * PERIOD)
        got = calibrate_stroke.wall_levels(run, "wall", SWL, 5.1 * PERIOD, 8.4 * PERIOD)
        # The ripples add up to 3 mm to crest and trough: the count must hold, the heights within 3 mm.
        ok = len(got[0]) == 3 and all(abs(c - a) <= 0.003 + TOLERANCE for c in got[0] + got[1])
        print(f"cosine with ripples: {len(got[0])} waves, crests {[round(c, 4) for c in got[0]]}: "
              f"{'ok' if ok else 'FAIL'}")
        if not ok:
            failures.append("ripples")

        run = write_record(os.path.join(work, "asymmetric"), asymmetric(0.069, 0.016), t_end=10 * PERIOD)
        expect("asymmetric wave (seed's wall level)",
               calibrate_stroke.wall_levels(run, "wall", SWL, 3.5 * PERIOD, 6.4 * PERIOD), [0.069] * 2, [0.016] * 2)

        expect("window without a complete wave",
               calibrate_stroke.wall_levels(run, "wall", SWL, 3.5 * PERIOD, 4.2 * PERIOD), [], [])
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
