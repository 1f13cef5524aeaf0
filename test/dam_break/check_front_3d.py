#!/usr/bin/python3
"""The 3D dam break in a narrow tank against the 2D one: runs examples/dam_break/koshizuka_oka.yaml
(2D) and koshizuka_oka_3d.yaml (four particle layers wide, walls on both sides) at l0 = a/10 to
t = 0.26 s, and checks with compare_fronts.py that their surge fronts agree within 0.15 a at every
Martin & Moyce time up to T = 2.9.

Basis, measured: the fronts differ by at most 0.060 a at a/10 and 0.034 a at a/20 (the example's
spacing), and both lead the data by 0.15-0.26 a. 0.15 a, one and a half spacings at a/10, is 2.5
times the coarse difference and still fails a 3D front that lags or leads by a particle and a half.
About 35 s on one core.

usage: check_front_3d.py TRIMPS EXAMPLES_DAM_BREAK_DIR WORKDIR"""
import os
import shutil
import subprocess
import sys

trimps, examples, work = sys.argv[1:4]
spacing = "0.0146"  # a/10
common = ["--set", "particles/spacing=" + spacing, "--set", "time/end=0.26", "--set", "output/snapshot interval=0.01",
          "--quiet"]
runs = {"2d": [os.path.join(examples, "koshizuka_oka.yaml")],
        # four layers of the coarser spacing, and the tank's height on its lattice
        "3d": [os.path.join(examples, "koshizuka_oka_3d.yaml"), "--set", "geometry/tank/y max=0.0584", "--set",
               "geometry/fluid/column/y max=0.0584"]}
if os.path.exists(work):
    shutil.rmtree(work)
os.makedirs(work)
for name, command in runs.items():
    result = subprocess.run([trimps] + command + ["--output", os.path.join(work, name)] + common, capture_output=True,
                            text=True)
    if result.returncode != 0:
        sys.exit(f"FAILED: the {name} run exited {result.returncode}\n{result.stdout}\n{result.stderr}")
check = subprocess.run([sys.executable, os.path.join(examples, "compare_fronts.py"), os.path.join(work, "2d"),
                        os.path.join(work, "3d"), "--a", "0.146", "--spacing", spacing, "--check", "0.15"])
sys.exit(check.returncode)
