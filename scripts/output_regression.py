#!/usr/bin/python3
"""Checks that a change leaves the results alone: runs short versions of every example with a
trimps binary, and compares two such sets of outputs.

  scripts/output_regression.py run BINARY DIR     # about 1.5 min on 2 cores
  scripts/output_regression.py compare BEFORE AFTER

`compare` requires every snapshot (.h5), XDMF and CSV file to be byte-identical, summary.json to
hold the same keys in the same order with equal values (its timings, "wall time" and "phase
seconds", and the case path aside) and preview.png to have the same pixels (the PNG bytes depend
on the encoder). Use it around a refactoring: build the old tree, `run` it into one directory,
build the new one, `run` it into another, `compare`. The runs are bit-identical for the same
binary, input and rank count, so any difference is the change's."""
import filecmp
import json
import os
import shutil
import subprocess
import sys

EXAMPLES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples")
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2"]

# name: (case file under examples/, trimps options, ranks). Every method, the wavemaker with its
# fine window, the sensors, a geometry case, the preview, and two ranks.
RUNS = {
    "hydrostatic_MPS": ("hydrostatic/hydrostatic.yaml", ["--set", "method=MPS", "--set", "time/end=0.2"], 1),
    "hydrostatic_CMPS-HS": ("hydrostatic/hydrostatic.yaml", ["--set", "method=CMPS-HS", "--set", "time/end=0.2"], 1),
    "hydrostatic_enhanced": ("hydrostatic/hydrostatic.yaml", ["--set", "method=enhanced", "--set", "time/end=0.2"], 1),
    "koshizuka_oka_CMPS": ("dam_break/koshizuka_oka.yaml", ["--set", "method=CMPS", "--set", "time/end=0.1"], 1),
    "buchner_enhanced": ("dam_break/buchner.yaml", ["--set", "method=enhanced", "--set", "time/end=0.15"], 1),
    "martin_moyce_MPS": ("dam_break/martin_moyce.yaml", ["--set", "method=MPS", "--set", "time/end=0.05"], 1),
    "flip_through_enhanced": ("flip_through/flip_through.yaml",
                              ["--set", "method=enhanced", "--set", "particles/spacing=0.008", "--set",
                               "time/end=0.25", "--set", "time/fine window/start=0.15", "--set",
                               "time/fine window/end=0.2"], 1),
    "standing_wave_enhanced": ("waves/standing_wave.yaml", ["--set", "method=enhanced", "--set", "time/end=0.3"], 1),
    "flat_flume_CMPS-HS": ("waves/flat_flume.yaml", ["--set", "method=CMPS-HS", "--set", "time/end=0.4"], 1),
    "beach_and_mound": ("geometry/beach_and_mound.yaml", ["--set", "time/end=0.1"], 1),
    "beach_and_mound_preview": ("geometry/beach_and_mound.yaml", ["--preview"], 1),
    "koshizuka_oka_enhanced_np2": ("dam_break/koshizuka_oka.yaml",
                                   ["--set", "method=enhanced", "--set", "time/end=0.1"], 2),
}
IGNORED_SUMMARY_KEYS = ("wall time", "phase seconds", "case")


def run(binary, directory):
    failed = []
    os.makedirs(directory, exist_ok=True)
    for name, (case, options, ranks) in RUNS.items():
        command = (MPIRUN if ranks > 1 else []) + [os.path.abspath(binary), os.path.join(EXAMPLES, case)]
        # A fresh folder per run instead of --overwrite, which a binary from before that option refuses.
        shutil.rmtree(os.path.join(directory, name), ignore_errors=True)
        command += options + ["--output", os.path.join(directory, name), "--quiet"]
        with open(os.path.join(directory, name + ".log"), "w") as log:
            code = subprocess.call(command, stdout=log, stderr=subprocess.STDOUT)
        print(f"{name}: exit {code}")
        if code != 0:
            failed.append(name)
    return 1 if failed else 0


def comparable(summary):
    if isinstance(summary, dict):
        return [(k, comparable(v)) for k, v in summary.items() if k not in IGNORED_SUMMARY_KEYS]
    if isinstance(summary, list):
        return [comparable(v) for v in summary]
    return summary


def compare(before, after):
    import matplotlib.image
    import numpy
    compared, differ = 0, []
    for root, _, files in os.walk(before):
        for f in files:
            if f.endswith(".log"):
                continue
            a = os.path.join(root, f)
            b = os.path.join(after, os.path.relpath(a, before))
            compared += 1
            if not os.path.exists(b):
                differ.append(f"missing: {b}")
            elif f == "summary.json":
                if comparable(json.load(open(a))) != comparable(json.load(open(b))):
                    differ.append(f"values differ: {b}")
            elif f.endswith(".png"):
                if not numpy.array_equal(matplotlib.image.imread(a), matplotlib.image.imread(b)):
                    differ.append(f"pixels differ: {b}")
            elif not filecmp.cmp(a, b, shallow=False):
                differ.append(f"bytes differ: {b}")
    for line in differ:
        print(line)
    print(f"{compared} files compared, {len(differ)} differ")
    return 1 if differ or compared == 0 else 0


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "run":
        sys.exit(run(sys.argv[2], sys.argv[3]))
    if len(sys.argv) == 4 and sys.argv[1] == "compare":
        sys.exit(compare(sys.argv[2], sys.argv[3]))
    sys.exit(__doc__)
