"""Linear wave theory and the analysis of wave-gauge records: the flat flume and the standing wave.

Used by examples/waves/plot_waves.py and test/waves/. Needs numpy only. The theory is written
out here again, independently of the C++ wavemaker (packages/driver/src/Wavemaker.cpp), so the
checks compare the solver against theory rather than against its own input.
"""
import csv
import math
import os
import shlex
import subprocess

import numpy as np

GRAVITY = 9.81


def wave_number(omega, depth, gravity=GRAVITY):
    """k of omega^2 = g k tanh(k h), by Newton's method from the deep-water value."""
    k = max(omega * omega / gravity, omega / math.sqrt(gravity * depth))
    for _ in range(100):
        f = gravity * k * math.tanh(k * depth) - omega * omega
        df = gravity * (math.tanh(k * depth) + k * depth / math.cosh(k * depth) ** 2)
        step = f / df
        k -= step
        if abs(step) < 1e-14 * k:
            break
    return k


def piston_height_over_stroke(kh):
    """Biesel's first-order transfer function of a piston paddle, H/S."""
    return 2.0 * (math.cosh(2.0 * kh) - 1.0) / (math.sinh(2.0 * kh) + 2.0 * kh)


def group_velocity(omega, depth, gravity=GRAVITY):
    k = wave_number(omega, depth, gravity)
    return 0.5 * (1.0 + 2.0 * k * depth / math.sinh(2.0 * k * depth)) * omega / k


def standing_wave_period(length, depth, gravity=GRAVITY):
    """The first sloshing mode of a closed tank of this length: k = pi / L."""
    k = math.pi / length
    return 2.0 * math.pi / math.sqrt(gravity * k * math.tanh(k * depth))


def split_launcher(argv):
    """(options, launcher): a test script's arguments before "--" and the MPI launcher after it.
    argparse gives a trailing nargs="*" positional nothing once the fixed positionals are filled, so
    the launcher is split off before parsing."""
    if "--" not in argv:
        return argv, []
    cut = argv.index("--")
    return argv[:cut], argv[cut + 1:]


def run_case(launcher, trimps, case, work, method, extra=()):
    """Runs trimps on CASE with METHOD and the extra options into WORK/METHOD (launcher: an mpiexec
    prefix, or []) and returns that run directory; raises on a failed run."""
    run = os.path.join(work, method)
    command = list(launcher) + [trimps, case, "--quiet", "--output", run, "--overwrite", "--set", f"method={method}"]
    command += list(extra)
    print("running:", " ".join(shlex.quote(c) for c in command), flush=True)
    subprocess.run(command, check=True)
    return run


def read_columns(path):
    """A CSV with a header line (sensors.csv) as {column name: numpy array}."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array([[float(v) for v in row] for row in rows[1:]])
    return {name: values[:, j] for j, name in enumerate(header)}


def first_harmonic(time, eta, period, start, end):
    """Least-squares fit over start <= t <= end of
        eta = c0 + c1 (t - tm) + a cos(wt) + b sin(wt) + (second harmonic),
    returning (mean level, first-harmonic height 2 sqrt(a^2 + b^2), phase atan2(b, a)).
    The trend absorbs a slowly drifting level, the second harmonic the bound Stokes wave; neither
    leaks into the first harmonic when the window holds whole periods."""
    mask = (time >= start) & (time <= end)
    t = time[mask]
    if len(t) < 10:
        raise ValueError(f"only {len(t)} samples between t = {start} and {end} s")
    w = 2.0 * math.pi / period
    basis = np.column_stack([np.ones_like(t), t - t.mean(), np.cos(w * t), np.sin(w * t),
                             np.cos(2 * w * t), np.sin(2 * w * t)])
    c, *_ = np.linalg.lstsq(basis, eta[mask], rcond=None)
    return c[0], 2.0 * math.hypot(c[2], c[3]), math.atan2(c[3], c[2])


def wave_number_from_phases(positions, phases):
    """Slope of the first-harmonic phase along the flume, eta ~ cos(wt - kx): the phase grows by
    k dx from one gauge to the next. The gauges must be closer than half a wavelength so the
    unwrapped phase is unambiguous."""
    return float(np.polyfit(np.asarray(positions), np.unwrap(np.asarray(phases)), 1)[0])


def exponential_decay_fit(positions, heights):
    """H(x) = H0 exp(-kappa x) by least squares on log H: returns (H0, kappa)."""
    slope, intercept = np.polyfit(np.asarray(positions), np.log(np.asarray(heights)), 1)
    return float(math.exp(intercept)), float(-slope)


def damped_oscillation_fit(time, signal, start, end, period_guess):
    """Fit s(t) = e^(-gamma (t - start)) (a cos wt + b sin wt) + c over start..end by a grid search
    over (w, gamma) with linear least squares for (a, b, c) at each node, refined once around the
    best node. Returns (period, gamma, initial amplitude, rms residual)."""
    mask = (time >= start) & (time <= end)
    t, s = time[mask], signal[mask]

    def residual(w, g):
        e = np.exp(-g * (t - start))
        basis = np.column_stack([e * np.cos(w * t), e * np.sin(w * t), np.ones_like(t)])
        c, *_ = np.linalg.lstsq(basis, s, rcond=None)
        r = s - basis @ c
        return float(r @ r), math.hypot(c[0], c[1])

    w0 = 2.0 * math.pi / period_guess
    ws, gs = np.linspace(0.7 * w0, 1.3 * w0, 241), np.linspace(0.0, 3.0, 121)
    for _ in range(2):
        best = min(((residual(w, g)[0], w, g) for w in ws for g in gs))
        dw, dg = ws[1] - ws[0], gs[1] - gs[0]
        ws = np.linspace(best[1] - 2 * dw, best[1] + 2 * dw, 41)
        gs = np.linspace(max(0.0, best[2] - 2 * dg), best[2] + 2 * dg, 41)
    sse, w, g = best
    return 2.0 * math.pi / w, g, residual(w, g)[1], math.sqrt(sse / len(t))


class FlatFlume:
    """The flat flume of examples/waves/flat_flume.yaml: still water depth h, regular waves (H, T)
    from a piston at x = 0, gauges named gXXX at x = XXX cm."""

    def __init__(self, height, period, depth, length, ramp_periods, gravity=GRAVITY):
        self.height, self.period, self.depth, self.length = height, period, depth, length
        self.ramp_time = ramp_periods * period
        self.omega = 2.0 * math.pi / period
        self.k = wave_number(self.omega, depth, gravity)
        self.group_velocity = group_velocity(self.omega, depth, gravity)

    def far_field(self, gauges):
        """The gauges 2 or more depths from the paddle, outside its evanescent near field."""
        return [g for g in gauges if g["x"] >= 2.0 * self.depth - 1e-9]

    def steady_window(self, x, end_time):
        """Where the gauge at x sees the full-height wave train and no reflection yet: from the
        ramp's end carried to x at the group velocity, plus one period for the front's spread, to
        half a period before the reflection from the far wall (x = length) returns at the group
        velocity; cut at end_time. The start is rounded up and the end down to whole periods
        after it, so the harmonic fit holds whole periods."""
        start = self.ramp_time + x / self.group_velocity + self.period
        end = min(end_time, (2.0 * self.length - x) / self.group_velocity - 0.5 * self.period)
        periods = math.floor((end - start) / self.period)
        return start, start + periods * self.period, periods


# The cases' parameters, as in flat_flume.yaml and standing_wave.yaml.
FLAT_FLUME = FlatFlume(height=0.02, period=0.8, depth=0.2, length=3.0, ramp_periods=1.0)
RESOLVED_FLUME = FlatFlume(height=0.05, period=0.8, depth=0.2, length=4.0, ramp_periods=1.0)  # flat_flume_resolved.yaml
TANK_LENGTH, TANK_DEPTH, TANK_AMPLITUDE = 0.44, 0.2, 0.02
# The standing wave is fitted over its first four periods: long enough that a loss of 1 % per
# period changes the amplitude by 4 %, well above the fit's noise (the mode amplitude from nine
# volume gauges scatters by 1-3 % of a at a/l0 = 5), and short enough that the strongly damped
# seed methods (a quarter to a third lost per period) still stand above the particle noise.
TANK_FIT_START, TANK_FIT_PERIODS = 0.05, 4  # [s], periods of linear theory
def analyse_flume(run_dir, flume=FLAT_FLUME):
    """The first harmonic at each gauge over whole periods of its steady window, and the fits over
    the gauges 2 or more depths out (outside the paddle's evanescent near field).
    Returns (gauges, skipped, fit): gauges a list of dicts (x, start, end, periods, mean, height,
    period, phase) in x order; skipped the (x, periods) of gauges with fewer than 2 whole periods;
    fit {paddle_height, decay, wave_number} of H1 = H0 exp(-kappa x) and the phase slope over the
    gauges 2 or more depths out, empty when fewer than 2 of them."""
    columns = read_columns(os.path.join(run_dir, "sensors.csv"))
    time = columns["time"]
    gauges, skipped = [], []
    for x, name in sorted(gauge_positions(columns).items()):
        start, end, periods = flume.steady_window(x, time[-1])
        if periods < 2:
            skipped.append((x, periods))
            continue
        mean, height, phase = first_harmonic(time, columns[name], flume.period, start, end)
        period = damped_oscillation_fit(time, columns[name], start, end, flume.period)[0]
        gauges.append(dict(x=x, start=start, end=end, periods=periods, mean=mean, height=height,
                           period=period, phase=phase))
    far = flume.far_field(gauges)
    fit = {}
    if len(far) >= 2:
        h0, kappa = exponential_decay_fit([g["x"] for g in far], [g["height"] for g in far])
        k = wave_number_from_phases([g["x"] for g in far], [g["phase"] for g in far])
        fit = dict(paddle_height=h0, decay=kappa, wave_number=k)
    return gauges, skipped, fit


def standing_mode_amplitude(columns, length=TANK_LENGTH):
    """The first sloshing mode's amplitude at every sample: a least-squares fit of
    eta(x) = c0 + A cos(pi x / L) + B cos(2 pi x / L) to the gauges gXXX (c0 absorbs a drift of the
    level, B the second mode). Returns (time, A, c0)."""
    positions = gauge_positions(columns)
    xs = np.array(sorted(positions))
    if len(xs) < 4:
        raise ValueError(f"the mode fit needs 4 or more gauges, found {len(xs)}")
    eta = np.column_stack([columns[positions[x]] for x in xs])
    basis = np.column_stack([np.ones_like(xs), np.cos(math.pi * xs / length), np.cos(2.0 * math.pi * xs / length)])
    coefficients, *_ = np.linalg.lstsq(basis, eta.T, rcond=None)
    return columns["time"], coefficients[1], coefficients[0]


def analyse_standing_wave(run_dir):
    """The first mode's amplitude (standing_mode_amplitude) and its damped-cosine fit over
    TANK_FIT_PERIODS periods of linear theory from TANK_FIT_START. Returns (time, amplitude, fit) with
    fit {period, decay, amplitude, rms, theory, loss per period}: theory is linear theory's period,
    loss per period 1 - exp(-decay x period), the fraction of the amplitude lost in one period."""
    columns = read_columns(os.path.join(run_dir, "sensors.csv"))
    time, amplitude, _ = standing_mode_amplitude(columns)
    theory = standing_wave_period(TANK_LENGTH, TANK_DEPTH)
    end = TANK_FIT_START + TANK_FIT_PERIODS * theory
    if time[-1] < end - 0.01:
        raise ValueError(f"the run ends at {time[-1]:.3f} s, before the fit window's end {end:.3f} s")
    period, decay, fitted, rms = damped_oscillation_fit(time, amplitude, TANK_FIT_START, end, theory)
    return time, amplitude, {"period": period, "decay": decay, "amplitude": fitted, "rms": rms, "theory": theory,
                             "loss per period": 1.0 - math.exp(-decay * period)}


def gauge_positions(columns):
    """{x [m]: column name} of the wave gauges gXXX (x in cm) in a sensors.csv."""
    return {int(name[1:]) / 100.0: name for name in columns if name.startswith("g") and name[1:].isdigit()}
