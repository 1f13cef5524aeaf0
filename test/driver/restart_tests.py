#!/usr/bin/env python3
"""Checkpoints, restarts and signals of the `trimps` program, end to end.

Each check runs the small dam break (test/driver/small_dam_break.yaml: 200 steps, a surge that
crosses the rank boundary and hits the right wall, every kind of sensor) and compares a run that was
stopped and restarted with one that never stopped:

  kill_and_restart     SIGKILL (a crash: nothing is written on the way out) once the first checkpoint
                       exists and the run has gone on past it, then --restart: the CSV files must be
                       cut back to the checkpoint and continued, so probes.csv, sensors.csv,
                       steps.csv, particles.xdmf and every snapshot are byte-identical to the
                       uninterrupted run's.
  sigterm_and_restart  SIGTERM to trimps (on 2 ranks: to each rank): exit code 4, summary.json with
                       status interrupted and the restart command, every CSV row up to the stop on
                       disk; then --restart: byte-identical as above.
  other_rank_count     a checkpoint of a 1-rank run restarted on 2 ranks: the same answer within
                       the solver tolerance (as 1 and 2 ranks agree from the start: compare_ranks.py's
                       tolerances for this case, 1e-5 of the largest pressure).
  extend               a completed run restarted with a later time/end: one row per step, no
                       duplicate, the time increasing, the whole run's step count in summary.json.
  wall_clock           checkpoints by the wall clock leave the run byte-identical to one without.
  second_signal        a second SIGINT ends the run at once (exit 130), without a checkpoint.
  bad_restart          --restart of a directory without checkpoints, or with --output: exit 2.

Bit-identity needs the restart to repeat what the uninterrupted run's pressure solver does: a
checkpoint is written only after a step after which the next solve builds a new MueLu hierarchy
(at most solver/preconditioner rebuild interval steps after it is due), so the checkpoint interval used
here (0.033 s, due at steps 33, 66, ...; measured: written at steps 33 and 72) also checks that deferral.

usage: restart_tests.py TRIMPS CASE WORKDIR CHECK [MPIEXEC [FLAGS...]]
"""
import csv
import filecmp
import json
import os
import shutil
import signal
import subprocess
import sys
import time

COMPARED = ["probes.csv", "sensors.csv", "steps.csv", "particles.xdmf"]


def written(directory, names):
    """The files of names that the run in directory wrote (a case without sensors has no sensors.csv)."""
    return [name for name in names if os.path.exists(os.path.join(directory, name))]
CHECKPOINT_ARGS = ["--set", "output/checkpoint interval=0.033", "--quiet"]


class Runner:
    def __init__(self, trimps, case, work, mpiexec):
        self.trimps, self.case, self.work, self.mpiexec = trimps, case, work, mpiexec

    def command(self, args, ranks):
        launcher = []
        if ranks > 1:
            if not self.mpiexec:
                raise SystemExit("no mpiexec given for a run on %d ranks" % ranks)
            launcher = [self.mpiexec[0], "-np", str(ranks)] + self.mpiexec[1:]
        return launcher + [self.trimps] + args

    def run(self, args, ranks=1, timeout=600):
        result = subprocess.run(self.command(args, ranks), cwd=self.work, capture_output=True, text=True,
                                timeout=timeout)
        return result

    def start(self, args, ranks=1):
        # A session of its own, so that the whole job (mpirun and its ranks) can be signalled.
        return subprocess.Popen(self.command(args, ranks), cwd=self.work, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, start_new_session=True)

    def path(self, *parts):
        return os.path.join(self.work, *parts)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


def checkpoints(directory):
    folder = os.path.join(directory, "checkpoints")
    if not os.path.isdir(folder):
        return []
    return sorted(f for f in os.listdir(folder) if f.startswith("checkpoint_") and f.endswith(".h5"))


def steps_in_log(directory):
    try:
        with open(os.path.join(directory, "steps.csv")) as f:
            return max(0, sum(1 for _ in f) - 1)
    except OSError:
        return 0


def wait_until(condition, process, timeout, what):
    deadline = time.time() + timeout
    while not condition():
        if process.poll() is not None:
            out, err = process.communicate()
            fail("the run ended (exit %s) before %s\n%s\n%s" % (process.returncode, what, out, err))
        if time.time() > deadline:
            kill_job(process)
            fail("timed out waiting for " + what)
        time.sleep(0.05)


def children_of(pid):
    listing = subprocess.run(["pgrep", "-P", str(pid)], capture_output=True, text=True).stdout.split()
    return [int(child) for child in listing]


def kill_job(process):
    """SIGKILL to the run and every rank. Open MPI's mpirun puts its ranks in process groups of their
    own, so killing its group would leave them running (and writing) beside the restarted run."""
    ranks = children_of(process.pid)
    for child in ranks:
        os.kill(child, signal.SIGKILL)
    os.killpg(process.pid, signal.SIGKILL)
    process.communicate()
    deadline = time.time() + 30
    while any(alive(child) for child in ranks):
        check(time.time() < deadline, "the ranks outlived SIGKILL")
        time.sleep(0.05)


def alive(pid):
    try:
        with open("/proc/%d/status" % pid) as f:
            state = [line.split()[1] for line in f if line.startswith("State:")]
    except OSError:
        return False
    return bool(state) and state[0] != "Z"


def summary(directory):
    with open(os.path.join(directory, "summary.json")) as f:
        return json.load(f)


def uninterrupted(runner, ranks):
    name = "uninterrupted_np%d" % ranks
    result = runner.run([runner.case, "--output", name] + CHECKPOINT_ARGS, ranks)
    check(result.returncode == 0, "%s: exit %d\n%s" % (name, result.returncode, result.stderr))
    return runner.path(name)


def compare_byte_for_byte(reference, restarted):
    compared = written(reference, COMPARED)
    check("probes.csv" in compared and "particles.xdmf" in compared, "the reference run wrote no probes or index")
    for name in compared:
        check(filecmp.cmp(os.path.join(reference, name), os.path.join(restarted, name), shallow=False),
              "%s differs between the uninterrupted and the restarted run" % name)
    ours, theirs = sorted(os.listdir(os.path.join(reference, "snapshots"))), sorted(
        os.listdir(os.path.join(restarted, "snapshots")))
    check(ours == theirs, "the snapshot files differ: %s against %s" % (ours, theirs))
    for name in ours:
        check(filecmp.cmp(os.path.join(reference, "snapshots", name), os.path.join(restarted, "snapshots", name),
                          shallow=False), "snapshots/%s differs" % name)
    a, b = summary(reference), summary(restarted)
    for key in ["steps", "simulated time", "status"]:
        check(a[key] == b[key], "summary.json %s: %r against %r" % (key, a[key], b[key]))
    check(a["ppe"] == b["ppe"] or all(a["ppe"][k] == b["ppe"][k] for k in a["ppe"] if "seconds" not in k),
          "summary.json ppe differs: %r against %r" % (a["ppe"], b["ppe"]))
    print("byte-identical: %s and %d snapshots" % (", ".join(compared), len(ours)))


def restart(runner, name, ranks, extra=()):
    result = runner.run(["--restart", name, "--quiet"] + list(extra), ranks)
    check(result.returncode == 0, "--restart %s: exit %d\n%s\n%s" % (name, result.returncode, result.stdout,
                                                                     result.stderr))
    return result


def kill_and_restart(runner, ranks):
    reference = uninterrupted(runner, ranks)
    name = "killed_np%d" % ranks
    process = runner.start([runner.case, "--output", name] + CHECKPOINT_ARGS, ranks)
    directory = runner.path(name)
    wait_until(lambda: checkpoints(directory), process, 300, "the first checkpoint")
    first = int(checkpoints(directory)[0][len("checkpoint_"):-3])
    # Past the checkpoint, so that rows and snapshots written after it have to go again.
    wait_until(lambda: steps_in_log(directory) > first + 20, process, 300, "rows past the checkpoint")
    kill_job(process)
    newest = int(checkpoints(directory)[-1][len("checkpoint_"):-3])
    print("killed at %d logged steps; newest checkpoint at step %d" % (steps_in_log(directory), newest))
    check(first >= 33, "first checkpoint at step %d, before it was due (step 33)" % first)
    restart(runner, name, ranks)
    compare_byte_for_byte(reference, directory)
    restarts = summary(directory)["checkpoints"]["restarts"]
    check(len(restarts) == 1 and restarts[0]["step"] == newest, "summary.json restarts: %r" % restarts)
    # The newest two are kept (the last one at the end of the run), and no temporary file is left.
    left = os.listdir(os.path.join(directory, "checkpoints"))
    check(len(checkpoints(directory)) == 2 and len(left) == 2, "checkpoints left: %s" % left)


def sigterm_and_restart(runner, ranks):
    reference = uninterrupted(runner, ranks)
    name = "terminated_np%d" % ranks
    process = runner.start([runner.case, "--output", name, "--quiet"], ranks)
    directory = runner.path(name)
    wait_until(lambda: steps_in_log(directory) >= 30, process, 300, "30 logged steps")
    # To trimps itself, as a user's kill does, or on 2 ranks to every rank, as a batch system does (a
    # signal to mpirun is forwarded, but Open MPI kills the ranks a second later).
    if ranks == 1:
        process.send_signal(signal.SIGTERM)
    else:
        children = children_of(process.pid)
        check(len(children) == ranks, "mpirun's children: %s" % children)
        for child in children:
            os.kill(child, signal.SIGTERM)
    out, err = process.communicate(timeout=120)
    check(process.returncode == 4, "exit %d after SIGTERM, expected 4\n%s\n%s" % (process.returncode, out, err))
    s = summary(directory)
    check(s["status"] == "interrupted", "summary.json status %r" % s["status"])
    command = s["checkpoints"].get("restart command", "")
    check(command.endswith("trimps --restart " + os.path.abspath(directory)), "restart command %r" % command)
    check(steps_in_log(directory) == s["steps"], "steps.csv holds %d rows for %d steps" % (steps_in_log(directory),
                                                                                        s["steps"]))
    check(len(checkpoints(directory)) == 1, "checkpoints: %s" % checkpoints(directory))
    print("stopped after %d steps: %s" % (s["steps"], out.strip().splitlines()[-1]))
    restart(runner, name, ranks)
    compare_byte_for_byte(reference, directory)


def other_rank_count(runner):
    reference = uninterrupted(runner, 2)
    name = "one_then_two"
    process = runner.start([runner.case, "--output", name] + CHECKPOINT_ARGS, 1)
    wait_until(lambda: checkpoints(runner.path(name)), process, 300, "the first checkpoint")
    kill_job(process)
    restart(runner, name, 2)

    def rows(directory, file):
        with open(os.path.join(directory, file)) as f:
            return list(csv.reader(f))

    for file in written(reference, ["probes.csv", "sensors.csv"]):
        tolerance = 1e-5
        a, b = rows(reference, file), rows(runner.path(name), file)
        check(len(a) == len(b) and a[0] == b[0], "%s: %d against %d rows" % (file, len(a), len(b)))
        columns = list(zip(*[[float(v) for v in row] for row in a[1:]]))
        other = list(zip(*[[float(v) for v in row] for row in b[1:]]))
        for c, (x, y) in enumerate(zip(columns, other)):
            scale = max(1e-300, max(abs(v) for v in x if v == v) if any(v == v for v in x) else 1.0)
            worst = max((abs(p - q) for p, q in zip(x, y) if p == p and q == q), default=0.0)
            check(worst <= tolerance * scale, "%s column %s: differs by %g of %g" % (file, a[0][c], worst, scale))
    print("1 rank restarted on 2 agrees with 2 ranks throughout within 1e-5 of each column's largest value")


def extend(runner):
    name = "extended"
    result = runner.run([runner.case, "--output", name, "--set", "time/end=0.1"] + CHECKPOINT_ARGS)
    check(result.returncode == 0, "first part: exit %d\n%s" % (result.returncode, result.stderr))
    restart(runner, name, 1, ["--set", "time/end=0.15"])
    s = summary(runner.path(name))
    check(abs(s["simulated time"] - 0.15) < 1e-12, "simulated time %r" % s["simulated time"])
    with open(runner.path(name, "steps.csv")) as f:
        rows = list(csv.reader(f))[1:]
    steps = [int(float(r[1])) for r in rows]
    times = [float(r[0]) for r in rows]
    check(steps == list(range(1, len(steps) + 1)), "steps.csv step numbers are not 1..N")
    check(all(b > a for a, b in zip(times, times[1:])), "steps.csv times do not increase")
    check(s["steps"] == len(steps), "summary steps %d, steps.csv rows %d" % (s["steps"], len(steps)))
    print("extended from 0.1 to 0.15 s: %d steps, one row each" % len(steps))


def wall_clock(runner):
    # Checkpoints by wall clock (every 0.12 s here) fall due at steps that depend on the machine's
    # speed; deferred to rebuild steps, they must not change the run at all.
    reference = uninterrupted(runner, 1)
    name = "by_wall_clock"
    result = runner.run([runner.case, "--output", name, "--quiet", "--set", "output/checkpoint wall minutes=0.002"])
    check(result.returncode == 0, "exit %d\n%s" % (result.returncode, result.stderr))
    written = summary(runner.path(name))["checkpoints"]["written"]
    check(written >= 2, "%d checkpoints written by the wall clock" % written)
    compare_byte_for_byte(reference, runner.path(name))
    print("%d checkpoints by the wall clock, the run unchanged" % written)


def second_signal(runner):
    # One hierarchy for the whole run: the first signal's checkpoint then waits, and the second one
    # arrives while it does.
    process = runner.start([runner.case, "--output", "twice", "--quiet", "--set", "time/end=10", "--set",
                            "solver/preconditioner rebuild interval=100000", "--set",
                            "solver/preconditioner rebuild growth=1000"])
    wait_until(lambda: steps_in_log(runner.path("twice")) >= 5, process, 300, "5 logged steps")
    process.send_signal(signal.SIGINT)
    time.sleep(0.3)  # two signals sent at once would merge into one pending signal
    process.send_signal(signal.SIGINT)
    process.communicate(timeout=60)
    check(process.returncode == 130, "exit %d after two SIGINTs, expected 130" % process.returncode)
    check(not checkpoints(runner.path("twice")), "a checkpoint was written after the second signal")
    print("two SIGINTs: exit 130 at once")


def bad_restart(runner):
    os.makedirs(runner.path("empty"), exist_ok=True)
    result = runner.run(["--restart", "empty"])
    check(result.returncode == 2 and "no checkpoint" in result.stderr, "restart of an empty directory: exit %d %s" %
          (result.returncode, result.stderr))
    result = runner.run(["--restart", "empty", "--output", "elsewhere"])
    check(result.returncode == 2 and "--output" in result.stderr, "--restart with --output: exit %d %s" %
          (result.returncode, result.stderr))
    print("bad restarts: exit 2 with a message")


def main():
    trimps, case, work, name = sys.argv[1:5]
    mpiexec = sys.argv[5:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    runner = Runner(os.path.abspath(trimps), os.path.abspath(case), work, mpiexec)
    checks = {
        "kill_and_restart_np1": lambda: kill_and_restart(runner, 1),
        "kill_and_restart_np2": lambda: kill_and_restart(runner, 2),
        "sigterm_and_restart_np2": lambda: sigterm_and_restart(runner, 2),
        "sigterm_and_restart_np1": lambda: sigterm_and_restart(runner, 1),
        "other_rank_count": lambda: other_rank_count(runner),
        "extend": lambda: extend(runner),
        "second_signal": lambda: second_signal(runner),
        "wall_clock": lambda: wall_clock(runner),
        "bad_restart": lambda: bad_restart(runner),
    }
    if name not in checks:
        fail("unknown check %s (known: %s)" % (name, ", ".join(checks)))
    checks[name]()
    shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
