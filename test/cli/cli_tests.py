#!/usr/bin/python3
"""End-to-end checks of the `trimps` program: its command line, its case-file errors and its
output files. Standard library only.

Every check runs the real binary in a fresh temporary directory (removed when the check passes,
kept and named when it fails) and looks at the exit code, stderr and the files left behind:

  bad input   exit 2, "trimps: error: ..." on stderr naming the file, the key path and the valid
              choices, and nothing written: the directory is left exactly as it was, so neither
              the --output directory nor the case's output/directory exists.
  valid run   exit 0, summary.json / probes.csv / particles.xdmf / snapshots/*.h5; a second run into
              the same directory is bad input unless --overwrite is given.
  failed run  exit 3, summary.json says why.

Usage:
  cli_tests.py --trimps PATH --example HYDROSTATIC.yaml --cases DIR [--mpiexec ...] NAME...
  cli_tests.py --list            the names of the checks, one a line (CTest registers one test each)
"""

import argparse
import copy
import json
import os
import re
import resource
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

# --- the tiny base case ---------------------------------------------------------------------------
# 10 x 5 fluid particles in a 10 x 10 tank, l0 = 2 cm, two steps of 5 ms: a run takes well under a
# second. The probe sits exactly on the bottom wall particle at x = 0.09 m.
SPACING = 0.02
DT = 0.005
BASE_CASE = {
    "trimps": {
        "method": "CMPS-HS",
        "particles": {"spacing": SPACING},
        "time": {"end": 2 * DT, "step control": "fixed", "dt": DT},
        "geometry": {
            "tank": {"x min": 0.0, "x max": 0.2, "y min": 0.0, "height": 0.2,
                     "wall layers": 2, "dummy layers": 2},
            "fluid": {"water": {"x min": 0.0, "x max": 0.2, "y min": 0.0, "y max": 0.1}},
        },
        "probes": {"bottom": {"x": 0.09, "y": -0.01, "kind": "wall"}},
        "output": {"directory": "case-output", "snapshot interval": 0.0},
    }
}
CASE_OUTPUT = "case-output"  # the base case's output/directory, relative to the run directory

# Every section of the schema, as --describe-case must name them.
SECTIONS = ["trimps", "trimps/physics", "trimps/particles", "trimps/kernel", "trimps/free surface",
            "trimps/collision", "trimps/pressure", "trimps/time", "trimps/geometry",
            "trimps/geometry/tank", "trimps/geometry/fluid", "trimps/geometry/walls",
            "trimps/geometry/obstacles", "trimps/geometry/fluid polygons", "trimps/probes", "trimps/output",
            "trimps/solver", "trimps/solver/Belos", "trimps/solver/MueLu"]

# The hydrostatic example shrunk to l0 = 2 cm: a 10 x 14 tank holding 10 x 10 fluid particles,
# two steps of its 1 ms time step. The probe lands on the bottom wall particle at x = 0.09 m.
HYDROSTATIC_OVERRIDES = [
    "particles/spacing=0.02",
    "geometry/tank/x max=0.2",
    "geometry/fluid/water/x max=0.2",
    "probes/bottom centre/x=0.09",
    "time/end=0.002",
]
HYDROSTATIC_OUTPUT = os.path.join("output", "hydrostatic")  # its output/directory
HYDROSTATIC_STEPS = 2
HYDROSTATIC_PROBE = "bottom centre"

# A solve that cannot converge: one CG iteration with a multilevel (hence inexact) preconditioner.
# The tiny cases have fewer unknowns than MueLu's default coarse size, where the preconditioner is
# a direct solve and CG converges in one iteration; "coarse: max size" forces a real hierarchy.
SOLVER_FAILURE_OVERRIDES = ["solver/Belos/Maximum Iterations=1", "solver/MueLu/coarse: max size=10"]

HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"

# One-rank runs start Open MPI as a singleton; probing its network transports takes ~0.5 s a run,
# most of the suite's time. Shared memory only, no orted: ~0.3 s. (Not applied to mpiexec runs,
# nor where the caller's environment sets the variable.)
SINGLETON_MPI_ENVIRONMENT = {
    "OMPI_MCA_ess_singleton_isolated": "1",
    "OMPI_MCA_pml": "ob1",
    "OMPI_MCA_btl": "self,vader",
}


class CheckFailed(Exception):
    pass


# --- helpers ----------------------------------------------------------------------------------------

def yaml_scalar(value):
    if isinstance(value, (list, tuple)):  # a flow sequence: [x0, y0, x1, y1]
        return "[" + ", ".join(yaml_scalar(v) for v in value) + "]"
    if isinstance(value, float) and value != value:
        return ".nan"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    text = str(value)
    if text == "" or re.search(r"[:#{}\[\],&*!|>'\"%@`]", text) or text != text.strip():
        return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return text


def to_yaml(mapping, indent=0):
    lines = []
    for key, value in mapping.items():
        key = yaml_scalar(key)
        if isinstance(value, dict):
            lines.append(" " * indent + f"{key}:")
            lines.append(to_yaml(value, indent + 2))
        else:
            lines.append(" " * indent + f"{key}: {yaml_scalar(value)}")
    return "\n".join(line for line in lines if line) + ("\n" if indent == 0 else "")


def base_case():
    return copy.deepcopy(BASE_CASE)


def section_of(case, path):
    """The dict at 'a/b/c' below the case's trimps key."""
    node = case["trimps"]
    for part in path.split("/"):
        if part:
            node = node[part]
    return node


def with_value(path, value):
    """The base case with trimps/<path> set to value (sections created as needed)."""
    case = base_case()
    *parents, key = path.split("/")
    node = case["trimps"]
    for part in parents:
        node = node.setdefault(part, {})
    node[key] = value
    return case


def without(path):
    case = base_case()
    *parents, key = path.split("/")
    del section_of(case, "/".join(parents))[key]
    return case


def listing(directory):
    """Every path below directory, relative to it."""
    found = set()
    for root, dirs, files in os.walk(directory):
        for name in dirs + files:
            found.add(os.path.relpath(os.path.join(root, name), directory))
    return found


def check(condition, message):
    if not condition:
        raise CheckFailed(message)


class Context:
    def __init__(self, options, workdir):
        self.options = options
        self.workdir = workdir
        self.runs = []

    def path(self, *parts):
        return os.path.join(self.workdir, *parts)

    def write_case(self, case, name="case.yaml"):
        path = self.path(name)
        with open(path, "w") as f:
            f.write(case if isinstance(case, str) else to_yaml(case))
        return path

    def fixture(self, name):
        """A copy of test/cli/cases/<name> in the run directory."""
        path = self.path(name)
        shutil.copyfile(os.path.join(self.options.cases, name), path)
        return path

    def trimps(self, args, ranks=1, timeout=120, memory_limit=None):
        command = [self.options.trimps] + [str(a) for a in args]
        if ranks > 1:
            check(self.options.mpiexec, "no --mpiexec given for a parallel run")
            command = ([self.options.mpiexec, self.options.numproc_flag, str(ranks)] +
                       shlex.split(self.options.mpiexec_flags) + command)
        environment = dict(os.environ)
        if ranks == 1:
            environment.update({k: v for k, v in SINGLETON_MPI_ENVIRONMENT.items() if k not in os.environ})
        # memory_limit: the address space allowed [bytes] (ulimit -v), to make allocations fail.
        limit = (lambda: resource.setrlimit(resource.RLIMIT_AS, (memory_limit, memory_limit))) if memory_limit else None
        result = subprocess.run(command, cwd=self.workdir, env=environment, capture_output=True, text=True,
                                timeout=timeout, preexec_fn=limit)
        self.runs.append((command, result))
        return result

    def describe_runs(self):
        out = []
        for command, result in self.runs:
            out.append("$ cd " + shlex.quote(self.workdir) + " && " + " ".join(shlex.quote(c) for c in command))
            out.append(f"exit code {result.returncode}")
            out.append("--- stdout ---\n" + result.stdout.rstrip())
            out.append("--- stderr ---\n" + result.stderr.rstrip())
        return "\n".join(out)


def load_summary(ctx, directory):
    path = ctx.path(directory, "summary.json")
    check(os.path.isfile(path), f"{path} was not written")
    with open(path) as f:
        try:
            return json.load(f)
        except json.JSONDecodeError as e:
            raise CheckFailed(f"{path} is not valid JSON: {e}")


def expected_counts(nx_fluid, ny_fluid, nx_tank, ny_tank, wall_layers=2, dummy_layers=2):
    """Particle counts of one fluid block in a tank (CaseSetup.hpp: layers continue the lattice
    outwards, corners filled, side walls as high as the tank)."""
    layers = wall_layers + dummy_layers
    wall = (nx_tank + 2 * wall_layers) * (ny_tank + wall_layers) - nx_tank * ny_tank
    boundary = (nx_tank + 2 * layers) * (ny_tank + layers) - nx_tank * ny_tank
    fluid = nx_fluid * ny_fluid
    return {"fluid": fluid, "wall": wall, "dummy": boundary - wall, "total": fluid + boundary}


# --- the checks ------------------------------------------------------------------------------------

CHECKS = {}


def register(name, function, labels=()):
    assert name not in CHECKS, name
    CHECKS[name] = (function, tuple(labels))


def bad_input(ctx, case=None, args=(), contains=(), any_of=(), names_file=True, use_output_option=True,
              case_name="case.yaml", ranks=1):
    """Runs trimps on case (dict, YAML text, or None for no case file written) and checks the
    bad-input contract. contains: substrings stderr must hold; any_of: lists of alternatives, one of
    each must be in stderr."""
    case_path = ctx.path(case_name)
    if case is not None:
        ctx.write_case(case, case_name)
    before = listing(ctx.workdir)
    output_option = ["--output", ctx.path("cli-output")] if use_output_option else []
    result = ctx.trimps([case_path] + output_option + list(args), ranks=ranks)
    check(result.returncode == 2, f"exit code {result.returncode}, expected 2 (bad input)")
    err = result.stderr
    check("trimps: error:" in err, "stderr has no 'trimps: error:' line")
    if names_file:
        check(case_path in err, f"the message does not name the case file {case_path}")
    for text in contains:
        check(text in err, f"the message does not contain {text!r}")
    for alternatives in any_of:
        check(any(a in err for a in alternatives), f"the message contains none of {alternatives!r}")
    check(err.count("trimps: error:") == 1, "expected exactly one error message (one rank reports)")
    check("Throw number" not in err, "the message is a raw Teuchos exception, not the program's own")
    check(result.stdout.strip() == "", f"unexpected stdout: {result.stdout.strip()[:300]!r}")
    after = listing(ctx.workdir)
    check(not os.path.exists(ctx.path("cli-output")), "the --output directory was created")
    check(not os.path.exists(ctx.path(CASE_OUTPUT)), "the case's output/directory was created")
    check(after == before, f"files were written: {sorted(after - before)}")
    return result


def bad_case(name, case_factory, contains=(), any_of=(), both_ways=False, **kw):
    """A case-file error; with both_ways also run without --output, so that the case's own
    output/directory is the one that must not appear."""
    def run(ctx):
        bad_input(ctx, case_factory(), contains=contains, any_of=any_of, **kw)
        if both_ways:
            bad_input(ctx, case_factory(), contains=contains, any_of=any_of, use_output_option=False, **kw)
    register(name, run)


# Unknown keys.
bad_case("unknown_top_level_section", lambda: with_value("physcs", {"density": 1000.0}),
         contains=["trimps/physcs", "unknown key", "'physics' (section)"], both_ways=True)
bad_case("unknown_nested_key", lambda: with_value("physics/densty", 1000.0),
         contains=["trimps/physics/densty", "unknown key", "'density'"])
bad_case("unknown_key_in_fluid_block", lambda: with_value("geometry/fluid/water/x maxx", 0.2),
         contains=["trimps/geometry/fluid/water/x maxx", "unknown key", "'x max'"])

# Wrong types.
bad_case("string_for_real", lambda: with_value("physics/density", "heavy"),
         contains=["trimps/physics/density", "expected a real", "heavy"])
bad_case("real_for_integer", lambda: with_value("geometry/tank/wall layers", 2.5),
         contains=["trimps/geometry/tank/wall layers", "expected an integer", "2.5"])
bad_case("section_for_value", lambda: with_value("time/dt", {"value": DT}),
         contains=["trimps/time/dt", "got a section"])
bad_case("value_for_section", lambda: with_value("physics", 5),
         contains=["trimps/physics", "expected a section"])
bad_case("string_for_boolean", lambda: with_value("collision/enabled", "maybe"),
         contains=["trimps/collision/enabled", "true or false"])

# Impossible values (the message gives the valid range or choices).
bad_case("spacing_zero", lambda: with_value("particles/spacing", 0.0),
         contains=["trimps/particles/spacing", "out of range", "> 0"], both_ways=True)
bad_case("spacing_negative", lambda: with_value("particles/spacing", -0.02),
         contains=["trimps/particles/spacing", "out of range", "> 0"])
bad_case("dt_zero", lambda: with_value("time/dt", 0.0),
         contains=["trimps/time/dt", "out of range", "> 0"])
bad_case("end_negative", lambda: with_value("time/end", -1.0),
         contains=["trimps/time/end", "out of range", "> 0"])
bad_case("threshold_above_one", lambda: with_value("free surface/threshold", 1.5),
         contains=["trimps/free surface/threshold", "out of range", "<= 1"])
bad_case("unknown_method", lambda: with_value("method", "SPH"),
         contains=["trimps/method", "SPH", "MPS, CMPS, CMPS-HS"])
bad_case("wall_layers_zero", lambda: with_value("geometry/tank/wall layers", 0),
         contains=["trimps/geometry/tank/wall layers", "out of range", ">= 1"])

# Missing keys and sections.
bad_case("missing_spacing", lambda: without("particles/spacing"),
         contains=["trimps/particles/spacing", "required key is missing"])
bad_case("missing_geometry", lambda: without("geometry"),
         contains=["trimps/geometry", "required section is missing"])
bad_case("missing_time", lambda: without("time"),
         contains=["trimps/time", "required section is missing"])

# Inconsistent geometry.
bad_case("fluid_outside_tank", lambda: with_value("geometry/fluid/water/x max", 0.3),
         contains=["trimps/geometry/fluid/water", "outside the tank"], both_ways=True)
bad_case("fluid_off_lattice", lambda: with_value("geometry/fluid/water/x max", 0.11),
         contains=["trimps/geometry/fluid/water/x max", "not a whole number of spacings"])
bad_case("fluid_bottom_off_lattice", lambda: with_value("geometry/fluid/water/y min", 0.01),
         contains=["trimps/geometry/fluid/water/y min", "not a whole number of spacings"])
bad_case("tank_off_lattice", lambda: with_value("geometry/tank/x max", 0.21),
         contains=["trimps/geometry/tank/x max", "not a whole number of spacings"])


# The fine window: an empty window and a missing key are refused before anything is written.
bad_case("fine_window_empty",
         lambda: with_value("time/fine window", {"enabled": True, "start": 0.02, "end": 0.01, "dt": 0.001}),
         contains=["trimps/time/fine window", "end (0.01 s) must come after start (0.02 s)"])
bad_case("fine_window_without_dt",
         lambda: with_value("time/fine window", {"enabled": True, "start": 0.01, "end": 0.02}),
         contains=["trimps/time/fine window/dt", "required"])


def overlapping_blocks():
    case = base_case()
    section_of(case, "geometry/fluid")["drop"] = {"x min": 0.1, "x max": 0.16, "y min": 0.06, "y max": 0.14}
    return case


bad_case("overlapping_fluid_blocks", overlapping_blocks,
         contains=["trimps/geometry/fluid/drop", "overlaps", "'water'"])
bad_case("probe_far_from_particles", lambda: with_value("probes/far", {"x": 5.0, "y": 5.0}),
         contains=["trimps/probes/far", "within one spacing"], both_ways=True)
bad_case("probe_far_from_wall_particles", lambda: with_value("probes/bottom/y", 0.05),
         contains=["trimps/probes/bottom", "no wall particle within one spacing"])

# A probe's name becomes a probes.csv column: 'time' is that file's first column.
bad_case("probe_named_time", lambda: with_value("probes/time", {"x": 0.09, "y": 0.01}),
         contains=["trimps/probes/time"], both_ways=True)

def alias_bomb():
    # Nine aliases a level, nine levels: 9^9 copies of a list if each alias were read as a copy.
    lines = ["  a0: &a0 [x, x, x, x, x, x, x, x, x]"]
    lines += [f"  a{k}: &a{k} {{" + ", ".join(f"k{j}: *a{k - 1}" for j in range(9)) + "}" for k in range(1, 10)]
    return to_yaml(base_case()).replace("trimps:\n", "trimps:\n" + "\n".join(lines) + "\n", 1)


bad_case("alias_bomb", alias_bomb, contains=["more than 1000000 keys and list entries"])

# A wave far too long for its depth: first-order theory's H/S underflows to 0, an infinite stroke.
bad_case("wavemaker_infinite_stroke",
         lambda: with_value("wavemaker", {"enabled": True, "height": 0.01, "period": 2147483647, "depth": 0.1}),
         contains=["trimps/wavemaker", "stroke must be positive and finite"])

# Solver parameter lists: checked by name against Belos CG and MueLu.
bad_case("unknown_belos_key", lambda: with_value("solver/Belos/Maximum Iteration", 50),
         contains=["trimps/solver/Belos/Maximum Iteration:", "unknown Belos parameter", "Maximum Iterations"])
bad_case("unknown_muelu_key", lambda: with_value("solver/MueLu/smoother: typ", "CHEBYSHEV"),
         contains=["trimps/solver/MueLu/smoother: typ:", "unknown MueLu parameter"])
# A MueLu key of the wrong type is bad input too: it must stop the run before it starts.
bad_case("muelu_key_wrong_type", lambda: with_value("solver/MueLu/coarse: max size", 10.5),
         contains=["trimps/solver/MueLu/coarse: max size:", "expected a value of type int"])


# General geometry (geometry/walls, obstacles, fluid polygons): degenerate or overlapping shapes.
WALLS = "trimps/geometry/walls/w/points"
bad_case("wall_too_few_points", lambda: with_value("geometry/walls/w", {"points": [0.05, 0.05]}),
         contains=[WALLS, "at least 2 points"], both_ways=True)
bad_case("wall_odd_coordinates", lambda: with_value("geometry/walls/w", {"points": [0.05, 0.05, 0.1]}),
         contains=[WALLS, "odd number of coordinates"])
bad_case("wall_zero_length_segment",
         lambda: with_value("geometry/walls/w", {"points": [0.05, 0.15, 0.1, 0.15, 0.1, 0.15]}),
         contains=[WALLS, "zero-length segment", "(0.1, 0.15)"])
bad_case("wall_self_intersecting",
         lambda: with_value("geometry/walls/w", {"points": [0.05, 0.12, 0.15, 0.18, 0.15, 0.12, 0.05, 0.18],
                                                 "closed": True}),
         contains=[WALLS, "intersects itself"])
bad_case("wall_folds_back", lambda: with_value("geometry/walls/w", {"points": [0.05, 0.15, 0.15, 0.15, 0.1, 0.15]}),
         contains=[WALLS, "folds back", "(0.15, 0.15)"])
bad_case("wall_points_not_a_list", lambda: with_value("geometry/walls/w", {"points": "left wall"}),
         contains=[WALLS, "expected a list of real numbers"])
bad_case("wall_non_finite_coordinate",
         lambda: with_value("geometry/walls/w", {"points": [0.05, float("nan"), 0.1, 0.1]}),
         contains=[WALLS], any_of=[["must be finite", "expected a list of real numbers"]])
bad_case("obstacle_zero_area",
         lambda: with_value("geometry/obstacles/rock", {"points": [0.05, 0.15, 0.1, 0.15, 0.15, 0.15]}),
         contains=["trimps/geometry/obstacles/rock/points"], any_of=[["zero area", "folds back"]])


def overlapping_obstacles():
    case = base_case()
    section_of(case, "geometry")["obstacles"] = {
        "a": {"points": [0.04, 0.12, 0.12, 0.12, 0.12, 0.18]},
        "b": {"points": [0.1, 0.11, 0.16, 0.11, 0.16, 0.17, 0.1, 0.17]}}
    return case


bad_case("obstacles_overlapping", overlapping_obstacles,
         contains=["trimps/geometry/obstacles/b", "overlaps obstacle 'a'"])
bad_case("fluid_polygon_overlaps_block",
         lambda: with_value("geometry/fluid polygons/p", {"points": [0.05, 0.05, 0.15, 0.05, 0.15, 0.15]}),
         contains=["trimps/geometry/fluid polygons/p", "overlaps fluid block 'water'"])


def fluid_behind_wall():
    case = base_case()
    geometry = section_of(case, "geometry")
    # Upwards at x = 0.1 with the fluid on its left: everything right of it is behind the wall.
    geometry["walls"] = {"dam": {"points": [0.1, 0.1, 0.1, 0.2]}}
    geometry["fluid polygons"] = {"pool": {"points": [0.12, 0.12, 0.2, 0.12, 0.2, 0.2, 0.12, 0.2]}}
    return case


bad_case("fluid_polygon_behind_wall", fluid_behind_wall,
         contains=["trimps/geometry/fluid polygons/pool", "holds no fluid particle"])
bad_case("geometry_without_walls", lambda: with_value("geometry/tank/enabled", False),
         contains=["trimps/geometry", "has no wall"])


def set_bad_list(ctx):
    bad_input(ctx, base_case(), args=["--set", "geometry/walls/w/points=0.1, 0.2"], names_file=False,
              contains=["--set geometry/walls/w/points=0.1, 0.2", "expected a list of real numbers"])


register("set_bad_list", set_bad_list)


def geometry_run(ctx):
    """A slope, an obstacle and a fluid polygon below a still-water level: a valid two-step run whose
    particle counts add up, with a pressure sensor on the slope."""
    case = base_case()
    geometry = section_of(case, "geometry")
    geometry["walls"] = {"beach": {"points": [0.1, 0.0, 0.2, 0.05]}}
    geometry["obstacles"] = {"rock": {"points": [0.02, 0.0, 0.06, 0.0, 0.04, 0.02]}}
    geometry["fluid polygons"] = {"sea": {"points": [0.0, 0.1, 0.2, 0.1, 0.2, 0.2, 0.0, 0.2],
                                          "still water level": 0.14}}
    geometry["fluid"]["water"] = {"x min": 0.06, "x max": 0.2, "y min": 0.0, "y max": 0.1}
    case["trimps"]["pressure sensors"] = {"slope": {"x": 0.16, "y": 0.03, "radius": 0.04}}
    ctx.write_case(case)
    result = ctx.trimps([ctx.path("case.yaml"), "--output", ctx.path("run")])
    check(result.returncode == 0, f"exit code {result.returncode}: {result.stderr[-500:]}")
    summary = load_summary(ctx, "run")
    counts = summary.get("particles", {})
    check(counts.get("fluid", 0) > 0 and counts.get("wall", 0) > 0 and counts.get("dummy", 0) > 0,
          f"particle counts {counts}")
    check(counts.get("total") == counts["fluid"] + counts["wall"] + counts["dummy"], f"particle counts {counts}")


register("geometry_run", geometry_run)

# Files that cannot be read as a case.
def syntax_error(ctx):
    ctx.fixture("syntax_error.yaml")
    bad_input(ctx, None, case_name="syntax_error.yaml", contains=["cannot parse", "line 5"])


def missing_file(ctx):
    bad_input(ctx, None, case_name="no_such_case.yaml", contains=["cannot open the case file"])


def wrong_top_level_key(ctx):
    ctx.fixture("wrong_top_level.yaml")
    bad_input(ctx, None, case_name="wrong_top_level.yaml", contains=["top-level key must be 'trimps'", "'mps'"])


register("yaml_syntax_error", syntax_error)
register("missing_file", missing_file)
register("wrong_top_level_key", wrong_top_level_key)


# The command line.
def unknown_option(ctx):
    bad_input(ctx, base_case(), args=["--frobnicate"], names_file=False, contains=["unknown option --frobnicate"])


def no_case_file(ctx):
    before = listing(ctx.workdir)
    result = ctx.trimps([])
    check(result.returncode == 2, f"exit code {result.returncode}, expected 2")
    check("no case file given" in result.stderr, "stderr does not say 'no case file given'")
    check("usage: trimps" in result.stderr, "stderr does not show the usage")
    check(listing(ctx.workdir) == before, "files were written")


def set_unknown_key(ctx):
    bad_input(ctx, base_case(), args=["--set", "time/stop=1"], names_file=False,
              contains=["--set time/stop=1", "unknown key 'stop'", "'end'", "'dt'"])


def set_unknown_section(ctx):
    bad_input(ctx, base_case(), args=["--set", "tiem/end=1"], names_file=False,
              contains=["--set tiem/end=1", "unknown section 'tiem'", "'time' (section)"])


def set_bad_value(ctx):
    bad_input(ctx, base_case(), args=["--set", "time/dt=fast"], names_file=False,
              contains=["--set time/dt=fast", "expected a real number"])


def set_real_for_integer(ctx):
    bad_input(ctx, base_case(), args=["--set", "geometry/tank/wall layers=2.5"], names_file=False,
              contains=["--set geometry/tank/wall layers=2.5", "expected an integer"])


def set_missing_equals(ctx):
    bad_input(ctx, base_case(), args=["--set", "time/dt"], names_file=False,
              contains=["--set time/dt", "expected key=value"])


def set_missing_value(ctx):
    bad_input(ctx, base_case(), args=["--set"], names_file=False, contains=["--set needs a value"])


def set_out_of_range(ctx):
    # --set values are validated like the file's, and the message names the file they were applied to.
    bad_input(ctx, base_case(), args=["--set", "free surface/threshold=1.5"],
              contains=["trimps/free surface/threshold", "out of range", "<= 1"])


def set_unknown_belos_key(ctx):
    bad_input(ctx, base_case(), args=["--set", "solver/Belos/Maximum Iteration=5"],
              contains=["trimps/solver/Belos/Maximum Iteration:", "unknown Belos parameter"])


for _name, _function in [("unknown_option", unknown_option), ("no_case_file", no_case_file),
                         ("set_unknown_key", set_unknown_key), ("set_unknown_section", set_unknown_section),
                         ("set_bad_value", set_bad_value), ("set_real_for_integer", set_real_for_integer),
                         ("set_missing_equals", set_missing_equals), ("set_missing_value", set_missing_value),
                         ("set_out_of_range", set_out_of_range), ("set_unknown_belos_key", set_unknown_belos_key)]:
    register(_name, _function)


# --- help and reference ---------------------------------------------------------------------------

def help_option(ctx):
    for option in ["--help", "-h"]:
        result = ctx.trimps([option])
        check(result.returncode == 0, f"{option}: exit code {result.returncode}, expected 0")
        check("usage: trimps CASE.yaml" in result.stdout, f"{option}: stdout has no usage line")
        for text in ["--output", "--set", "--describe-case", "Exit codes"]:
            check(text in result.stdout, f"{option}: the usage does not mention {text!r}")
    check(listing(ctx.workdir) == set(), "files were written")


def describe_case(ctx):
    result = ctx.trimps(["--describe-case"])
    check(result.returncode == 0, f"exit code {result.returncode}, expected 0")
    out = result.stdout
    check("| key | type | default | meaning |" in out, "no Markdown key table")
    headings = set(re.findall(r"^### `([^`]+)`", out, re.MULTILINE))
    for section in SECTIONS:
        check(section in headings, f"no '### `{section}`' heading")
    for key in ["spacing", "dt", "end", "x max", "wall layers", "threshold", "failure policy", "snapshot interval"]:
        check(f"| `{key}` |" in out, f"no table row for key {key!r}")
    check("**required**" in out, "required keys are not marked")
    check("MPS, CMPS, CMPS-HS" in out, "the method's choices are not listed")
    check(listing(ctx.workdir) == set(), "files were written")


register("help", help_option)
register("describe_case", describe_case)


# --- valid runs -------------------------------------------------------------------------------------

def check_run_directory(ctx, directory, steps, probe):
    """The files of a completed run; returns the parsed summary."""
    summary = load_summary(ctx, directory)
    check(summary.get("status") == "completed", f"summary status {summary.get('status')!r}, expected 'completed'")
    check(summary.get("steps") == steps, f"summary steps {summary.get('steps')!r}, expected {steps}")
    with open(ctx.path(directory, "probes.csv")) as f:
        rows = f.read().splitlines()
    check(rows and rows[0] == f"time,{probe}", f"probes.csv header {rows[:1]!r}, expected 'time,{probe}'")
    check(len(rows) == 1 + steps, f"probes.csv has {len(rows) - 1} rows, expected one per step ({steps})")
    for row in rows[1:]:
        fields = row.split(",")
        check(len(fields) == 2, f"probes.csv row {row!r} does not have 2 columns")
        try:
            [float(v) for v in fields]
        except ValueError:
            raise CheckFailed(f"probes.csv row {row!r} is not numeric")
    xdmf_path = ctx.path(directory, "particles.xdmf")
    check(os.path.isfile(xdmf_path), "particles.xdmf was not written")
    with open(xdmf_path) as f:
        xdmf = f.read()
    check("<Xdmf" in xdmf, "particles.xdmf is not XDMF")
    snapshots = sorted(n for n in os.listdir(ctx.path(directory, "snapshots")) if n.endswith(".h5"))
    check(len(snapshots) >= 2, f"expected at least the first and last snapshot, found {snapshots}")
    for name in snapshots:
        with open(ctx.path(directory, "snapshots", name), "rb") as f:
            check(f.read(8) == HDF5_SIGNATURE, f"snapshots/{name} is not an HDF5 file")
        check(f"snapshots/{name}" in xdmf, f"particles.xdmf does not reference snapshots/{name}")
    return summary


def hydrostatic_args(ctx, *extra):
    args = [ctx.options.example]
    for assignment in HYDROSTATIC_OVERRIDES + list(extra):
        args += ["--set", assignment]
    return args


def valid_run(ctx):
    # No --output: the example's own output/directory, relative to the working directory.
    result = ctx.trimps(hydrostatic_args(ctx))
    check(result.returncode == 0, f"exit code {result.returncode}, expected 0")
    summary = check_run_directory(ctx, HYDROSTATIC_OUTPUT, HYDROSTATIC_STEPS, HYDROSTATIC_PROBE)
    check(summary.get("method") == "CMPS-HS", f"summary method {summary.get('method')!r}, expected 'CMPS-HS'")
    expected = expected_counts(10, 10, 10, 14)
    check(summary.get("particles") == expected, f"summary particles {summary.get('particles')}, expected {expected}")
    check(summary["ppe"]["failures"] == 0, "PPE failures in a valid run")
    check(abs(summary["simulated time"] - 0.002) < 1e-12, f"simulated time {summary['simulated time']}")
    check(summary.get("ranks") == 1, "summary ranks != 1")
    check(result.stderr.strip() == "", f"unexpected stderr: {result.stderr.strip()!r}")


def method_override(ctx):
    for method in ["MPS", "CMPS"]:
        out = f"run-{method}"
        result = ctx.trimps(hydrostatic_args(ctx, f"method={method}") + ["--output", out, "--quiet"])
        check(result.returncode == 0, f"method {method}: exit code {result.returncode}, expected 0")
        summary = check_run_directory(ctx, out, HYDROSTATIC_STEPS, HYDROSTATIC_PROBE)
        check(summary.get("method") == method, f"summary method {summary.get('method')!r}, expected {method!r}")


def fine_window_run(ctx):
    # Steps of at most 5 ms, landing on the window [0.02, 0.03), at most 1 ms inside it, and tapering
    # by about 5 % a step into and out of it; probe rows every 10 ms outside the window and every step
    # inside; snapshots every 5 ms inside only.
    case = with_value("time/end", 0.04)
    section_of(case, "time")["fine window"] = {"enabled": True, "start": 0.02, "end": 0.03, "dt": 0.001,
                                               "snapshot interval": 0.005}
    section_of(case, "output")["probe interval"] = 0.01
    result = ctx.trimps([ctx.write_case(case), "--output", "run", "--quiet"])
    check(result.returncode == 0, f"exit code {result.returncode}, expected 0")
    with open(ctx.path("run", "steps.csv")) as f:
        rows = [line.split(",") for line in f.read().splitlines()[1:]]
    times = [float(r[0]) for r in rows]
    dts = [float(r[2]) for r in rows]
    check(max(dts) <= DT + 1e-15, f"a step above the case's dt: {max(dts)}")
    check(any(abs(t - 0.02) < 1e-12 for t in times), f"no step landed on the window's start 0.02 s: {times}")
    inside = [dt for t, dt in zip(times, dts) if 0.02 + 1e-9 < t <= 0.03 + 1e-9]
    check(len(inside) == 10 and all(abs(dt - 0.001) < 1e-12 for dt in inside),
          f"steps ending in (0.02, 0.03]: {inside}, expected ten of 1 ms")
    # successive steps change by about 5 % (not the two landing steps on the window's start and the end,
    # which split what is left into two even steps of at least half the step)
    start = next(k for k, t in enumerate(times) if abs(t - 0.02) < 1e-12)
    landing = {start - 1, start, len(times) - 2, len(times) - 1}
    check(all(dts[k] >= 0.5 * dts[k - 1] * (1 - 1e-9) for k in landing if k > 0),
          f"a landing step below half the step before it: {dts}")
    ratios = [dts[k] / dts[k - 1] for k in range(1, len(dts)) if k not in landing and k - 1 not in landing]
    check(all(0.9 <= r <= 1.1 for r in ratios), f"the step jumps near the window: ratios {ratios}")
    with open(ctx.path("run", "probes.csv")) as f:
        probe_times = [float(line.split(",")[0]) for line in f.read().splitlines()[1:]]
    window_steps = [t for t in times if 0.02 - 1e-12 <= t <= 0.03 + 1e-9]
    outside = [t for t in probe_times if not (0.02 - 1e-12 <= t <= 0.03 + 1e-9)]
    check(all(any(abs(p - t) < 1e-12 for p in probe_times) for t in window_steps),
          f"probe rows {probe_times} miss steps of the window {window_steps}")
    # outside, a row at the first step at or past each multiple of 10 ms: 0.01 (or just after) and the end
    first_past = min(t for t in times if t >= 0.01 - 1e-12)
    check(len(outside) == 2 and abs(outside[0] - first_past) < 1e-12 and abs(outside[1] - 0.04) < 1e-12,
          f"probe rows outside the window at {outside}, expected {first_past} and 0.04 s")
    snapshots = sorted(n for n in os.listdir(ctx.path("run", "snapshots")) if n.endswith(".h5"))
    # t = 0, the window's 0.02, 0.025 and 0.03, and the last: the case's own interval is 0 (first and last)
    check(len(snapshots) == 5, f"expected 5 snapshots (0, 0.02, 0.025, 0.03, 0.04 s), found {snapshots}")


def landing_on_the_end(ctx):
    # The end 10.1 steps away: the last 1.1 steps are split into two of 0.55 dt, not a full step and
    # a tenth of one (the MPS source scales with 1/dt^2: a tenth of the step is a hundred-fold
    # pressure; docs/dam_break.md, "What was wrong, and what changed").
    case = with_value("time/end", 10.1 * DT)
    result = ctx.trimps([ctx.write_case(case), "--output", "run", "--quiet"])
    check(result.returncode == 0, f"exit code {result.returncode}, expected 0")
    with open(ctx.path("run", "steps.csv")) as f:
        rows = [line.split(",") for line in f.read().splitlines()[1:]]
    dts = [float(r[2]) for r in rows]
    check(abs(float(rows[-1][0]) - 10.1 * DT) < 1e-12, f"the run ended at {rows[-1][0]}, not {10.1 * DT}")
    check(min(dts) >= 0.5 * DT * (1 - 1e-9), f"a step shorter than half the case's dt: {dts}")
    check(len(dts) == 11 and abs(dts[-1] - 0.55 * DT) < 1e-12 and abs(dts[-2] - 0.55 * DT) < 1e-12,
          f"steps {dts}: expected nine of dt and two of 0.55 dt")


def wavemaker_stroke(ctx):
    # A stroke in the case replaces first-order theory's; summary.json keeps both.
    case = with_value("wavemaker", {"enabled": True, "height": 0.01, "period": 0.5, "depth": 0.1, "stroke": 0.004})
    result = ctx.trimps([ctx.write_case(case), "--output", "run"])
    check(result.returncode == 0, f"exit code {result.returncode}, expected 0")
    w = load_summary(ctx, "run")["wavemaker"]
    check(w["stroke"] == 0.004, f"summary stroke {w['stroke']}, expected the case's 0.004")
    check(abs(w["first-order stroke"] - w["height"] / w["height over stroke"]) < 1e-12,
          f"first-order stroke {w['first-order stroke']} is not H / (H/S)")
    check("stroke set in the case: S = 0.004 m" in result.stdout, "the run does not say the stroke is the case's")


def output_option(ctx):
    # --output overrides the case's output/directory, which is then not created.
    result = ctx.trimps(hydrostatic_args(ctx) + ["--output", "elsewhere/run", "--quiet"])
    check(result.returncode == 0, f"exit code {result.returncode}, expected 0")
    check_run_directory(ctx, os.path.join("elsewhere", "run"), HYDROSTATIC_STEPS, HYDROSTATIC_PROBE)
    check(not os.path.exists(ctx.path("output")), "the case's output/directory was created despite --output")
    check(result.stdout.count("\n") <= 2, "--quiet still printed progress lines")


def determinism(ctx):
    def files(directory):
        root = ctx.path(directory)
        names = ["probes.csv", "particles.xdmf"] + sorted(
            os.path.join("snapshots", n) for n in os.listdir(os.path.join(root, "snapshots")))
        contents = {}
        for name in names:
            with open(os.path.join(root, name), "rb") as f:
                contents[name] = f.read()
        return contents

    runs = []
    for k in range(2):
        out = f"run{k}"
        result = ctx.trimps(hydrostatic_args(ctx) + ["--output", out, "--quiet"])
        check(result.returncode == 0, f"run {k}: exit code {result.returncode}, expected 0")
        runs.append(files(out))
    check(sorted(runs[0]) == sorted(runs[1]), f"different files: {sorted(runs[0])} vs {sorted(runs[1])}")
    different = [name for name in runs[0] if runs[0][name] != runs[1][name]]
    check(not different, f"the two runs differ in {different}")


def integers_for_reals(ctx):
    path = ctx.fixture("integers.yaml")
    result = ctx.trimps([path, "--set", f"time/end={2 * DT}", "--quiet"])
    check(result.returncode == 0, f"exit code {result.returncode}, expected 0")
    summary = load_summary(ctx, CASE_OUTPUT)
    check(summary.get("status") == "completed", f"summary status {summary.get('status')!r}")
    check(summary.get("steps") == 2, f"summary steps {summary.get('steps')!r}, expected 2")
    expected = expected_counts(10, 5, 10, 10)
    check(summary.get("particles") == expected, f"summary particles {summary.get('particles')}, expected {expected}")
    check(summary["options"]["spacing"] == 0.1, f"spacing {summary['options']['spacing']}")


def integer_for_real_solver_key(ctx):
    # The PPE tolerance and MueLu's drop tolerance are reals; an integer is accepted there as in
    # the rest of the case (CaseSchema.hpp: "Integers are accepted where reals are expected").
    ctx.write_case(with_value("solver/MueLu/aggregation: drop tol", 0))
    result = ctx.trimps([ctx.path("case.yaml"), "--quiet"])
    check(result.returncode == 0, f"MueLu 'aggregation: drop tol: 0': exit code {result.returncode}, expected 0")
    check(load_summary(ctx, CASE_OUTPUT).get("status") == "completed", "status is not 'completed'")


# --- run directories -------------------------------------------------------------------------------

PREVIEW_FILES = ("preview.png", "preview.h5", "preview.xdmf")


def file_contents(directory):
    """Every file below directory (relative path -> bytes)."""
    contents = {}
    for name in listing(directory):
        path = os.path.join(directory, name)
        if os.path.isfile(path):
            with open(path, "rb") as f:
                contents[name] = f.read()
    return contents


def run_into_used_directory(ctx):
    # A run into a directory holding only a preview and a user's file is a fresh run; a second run
    # there is refused before it writes anything, naming the directory and the ways out.
    ctx.trimps(hydrostatic_args(ctx) + ["--output", "run", "--preview"])
    with open(ctx.path("run", "notes.txt"), "w") as f:
        f.write("my notes\n")
    first = ctx.trimps(hydrostatic_args(ctx) + ["--output", "run", "--quiet"])
    check(first.returncode == 0, f"the first run: exit code {first.returncode}, expected 0")
    before = file_contents(ctx.path("run"))
    second = ctx.trimps(hydrostatic_args(ctx, "time/end=0.001") + ["--output", "run", "--quiet"])
    check(second.returncode == 2, f"the second run: exit code {second.returncode}, expected 2 (bad input)")
    check("trimps: error:" in second.stderr, "stderr has no 'trimps: error:' line")
    check("'run'" in second.stderr, "the message does not name the directory 'run'")
    for option in ("--overwrite", "--restart", "--output"):
        check(option in second.stderr, f"the message does not mention {option}")
    check(second.stdout.strip() == "", f"unexpected stdout: {second.stdout.strip()[:300]!r}")
    after = file_contents(ctx.path("run"))
    check(sorted(after) == sorted(before), f"files changed: {sorted(set(after) ^ set(before))}")
    check(all(after[name] == before[name] for name in before), "the first run's files were rewritten")


def overwrite_run_directory(ctx):
    # The old run has a snapshot every step (3), the new one only the first and the last (2): the third is
    # removed, and so are the other runs' files; the user's files (also one among the snapshots) stay.
    old = ctx.trimps(hydrostatic_args(ctx, "output/snapshot interval=0.001") + ["--output", "run", "--quiet"])
    check(old.returncode == 0, f"the first run: exit code {old.returncode}, expected 0")
    check(len(os.listdir(ctx.path("run", "snapshots"))) == 3, "the first run did not write 3 snapshots")
    user_files = {"notes.txt": b"my notes\n", os.path.join("snapshots", "README"): b"mine\n"}
    for name, data in user_files.items():
        with open(ctx.path("run", name), "wb") as f:
            f.write(data)
    result = ctx.trimps(hydrostatic_args(ctx, "output/snapshot interval=0") + ["--output", "run", "--overwrite"])
    check(result.returncode == 0, f"the --overwrite run: exit code {result.returncode}, expected 0")
    check_run_directory(ctx, "run", HYDROSTATIC_STEPS, HYDROSTATIC_PROBE)
    snapshots = sorted(n for n in os.listdir(ctx.path("run", "snapshots")) if n.endswith(".h5"))
    check(snapshots == ["snapshot_000000.h5", "snapshot_000001.h5"],
          f"snapshots after --overwrite: {snapshots}, expected the new run's two")
    with open(ctx.path("run", "particles.xdmf")) as f:
        check(f.read().count("<Grid Name=\"snapshot_") == 2, "particles.xdmf does not list the new run's 2 snapshots")
    for name, data in user_files.items():
        path = ctx.path("run", name)
        check(os.path.isfile(path), f"the user's {name} was removed")
        with open(path, "rb") as f:
            check(f.read() == data, f"the user's {name} was changed")


def preview_into_finished_run(ctx):
    # A preview writes only its own files: the run's index and snapshots stay byte for byte.
    run = ctx.trimps(hydrostatic_args(ctx) + ["--output", "run", "--quiet"])
    check(run.returncode == 0, f"the run: exit code {run.returncode}, expected 0")
    before = file_contents(ctx.path("run"))
    result = ctx.trimps(hydrostatic_args(ctx) + ["--output", "run", "--preview", "--quiet"])
    check(result.returncode == 0, f"the preview: exit code {result.returncode}, expected 0")
    after = file_contents(ctx.path("run"))
    changed = [name for name in before if after.get(name) != before[name]]
    check(not changed, f"the preview changed the run's {changed}")
    added = sorted(set(after) - set(before))
    check(added == sorted(PREVIEW_FILES), f"the preview added {added}, expected {sorted(PREVIEW_FILES)}")


register("run_into_used_directory", run_into_used_directory)
register("overwrite_run_directory", overwrite_run_directory)
register("preview_into_finished_run", preview_into_finished_run)
register("valid_run", valid_run)
register("method_override", method_override)
register("output_option", output_option)
register("determinism", determinism)
register("integers_for_reals", integers_for_reals)
register("integer_for_real_solver_key", integer_for_real_solver_key)


# --- failed runs ------------------------------------------------------------------------------------

def solver_failure_abort(ctx):
    result = ctx.trimps(hydrostatic_args(ctx, *SOLVER_FAILURE_OVERRIDES) + ["--output", "run"])
    check(result.returncode == 3, f"exit code {result.returncode}, expected 3 (failed run)")
    summary = load_summary(ctx, "run")
    check(summary.get("status") == "solver failed",
          f"summary status {summary.get('status')!r}, expected 'solver failed'")
    failure = summary.get("failure", "")
    check(re.search(r"\bstep 1\b", failure), f"the failure message does not name the step: {failure!r}")
    check(re.search(r"\b1 iterations?\b", failure), f"the failure message does not give the iterations: {failure!r}")
    check(re.search(r"residual [0-9.eE+-]+", failure), f"the failure message does not give the residual: {failure!r}")
    check(summary.get("steps") == 1, f"summary steps {summary.get('steps')!r}, expected 1 (abort at step 1)")
    check(summary["ppe"]["failures"] == 1, f"ppe failures {summary['ppe']['failures']}, expected 1")
    check(summary["ppe"]["failure policy"] == "abort", "failure policy is not 'abort'")
    check("did not converge" in result.stderr, "stderr does not report the failed solve")
    check(os.path.isfile(ctx.path("run", "particles.xdmf")), "no particles.xdmf after the failure")
    # The state the run failed in is kept: the initial snapshot plus one of the failed step.
    snapshots = sorted(os.listdir(ctx.path("run", "snapshots")))
    check(len(snapshots) == 2, f"expected the initial and the failure snapshot, found {snapshots}")


def solver_failure_continue(ctx):
    result = ctx.trimps(hydrostatic_args(ctx, *SOLVER_FAILURE_OVERRIDES, "solver/failure policy=continue") +
                        ["--output", "run", "--quiet"])
    check(result.returncode == 0, f"exit code {result.returncode}, expected 0 (policy continue)")
    warnings = [line for line in result.stderr.splitlines() if "warning" in line and "did not converge" in line]
    check(len(warnings) == HYDROSTATIC_STEPS, f"expected one warning per step on stderr, got {len(warnings)}")
    summary = check_run_directory(ctx, "run", HYDROSTATIC_STEPS, HYDROSTATIC_PROBE)
    check(summary["ppe"]["failures"] == HYDROSTATIC_STEPS,
          f"ppe failures {summary['ppe']['failures']}, expected {HYDROSTATIC_STEPS}")
    check(summary["ppe"]["failure policy"] == "continue", "failure policy is not 'continue'")


register("solver_failure_abort", solver_failure_abort)
register("solver_failure_continue", solver_failure_continue)


# --- two ranks --------------------------------------------------------------------------------------

def np2_valid_run(ctx):
    result = ctx.trimps(hydrostatic_args(ctx) + ["--output", "run", "--quiet"], ranks=2)
    check(result.returncode == 0, f"exit code {result.returncode}, expected 0")
    summary = check_run_directory(ctx, "run", HYDROSTATIC_STEPS, HYDROSTATIC_PROBE)
    check(summary.get("ranks") == 2, f"summary ranks {summary.get('ranks')!r}, expected 2")
    check(summary.get("particles") == expected_counts(10, 10, 10, 14), "particle counts differ from 1 rank")
    check(result.stdout.count("trimps: completed") == 1, "the final line is not printed exactly once")


def np2_bad_input(ctx):
    bad_input(ctx, with_value("time/dt", 0.0), contains=["trimps/time/dt", "> 0"], ranks=2)


def preview(ctx):
    """--preview writes the initial particles (preview.h5 with its index preview.xdmf) and a PNG of them,
    runs no step, and the picture and the particles do not depend on the rank count."""
    outputs = {}
    for ranks in (1, 2):
        out = f"preview-np{ranks}"
        result = ctx.trimps(hydrostatic_args(ctx) + ["--output", out, "--preview"], ranks=ranks)
        check(result.returncode == 0, f"{ranks} rank(s): exit code {result.returncode}, expected 0")
        png = ctx.path(out, "preview.png")
        check(f"preview written: {png}" in result.stdout, f"no 'preview written' line naming {png}")
        found = listing(ctx.path(out))
        expected = set(PREVIEW_FILES)
        check(found == expected,
              f"{ranks} rank(s): wrote {sorted(found)}, expected {sorted(expected)} (no step, no run files)")
        with open(png, "rb") as f:
            data = f.read()
        check(data[:8] == b"\x89PNG\r\n\x1a\n", "preview.png is not a PNG")
        width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
        check(100 <= width <= 1600 and 100 <= height <= 1200, f"preview.png is {width} x {height} pixels")
        with open(ctx.path(out, "preview.xdmf")) as f:
            check("preview.h5:/coordinates" in f.read(), "preview.xdmf does not point to preview.h5")
        with open(ctx.path(out, "preview.h5"), "rb") as f:
            outputs[ranks] = (data, f.read())
    check(outputs[1][0] == outputs[2][0], "preview.png differs between 1 and 2 ranks")
    check(outputs[1][1] == outputs[2][1], "the preview's particles differ between 1 and 2 ranks")


def preview_bad_input(ctx):
    bad_input(ctx, with_value("time/dt", 0.0), args=["--preview"], contains=["trimps/time/dt", "> 0"])


register("fine_window_run", fine_window_run)
register("landing_on_the_end", landing_on_the_end)
register("wavemaker_stroke", wavemaker_stroke)
register("preview", preview, labels=["mpi"])
register("preview_bad_input", preview_bad_input)
register("np2_valid_run", np2_valid_run, labels=["mpi"])
register("np2_bad_input", np2_bad_input, labels=["mpi"])


# --- limits: refused before any particle is made ---------------------------------------------------------
# Each of these once ran out of memory or looped for ever; the estimate from the geometry now refuses
# them within a second (TIMEOUT 60 s in CMakeLists.txt; the check allows 10 s).

def quick_bad_input(ctx, case, args=(), contains=(), any_of=()):
    start = time.monotonic()
    bad_input(ctx, case, args=args, contains=contains, any_of=any_of)
    elapsed = time.monotonic() - start
    check(elapsed < 10.0, f"refused after {elapsed:.1f} s: the estimate must come before the lattice")


def hydrostatic_case(ctx):
    with open(ctx.options.example) as f:
        return f.read()


ESTIMATE = re.compile(r"needs about [0-9.e+]+ particles, more than trimps/particles/maximum count = [0-9]+")


def limit_fine_spacing(ctx):
    # l0 = 1 nm: 8e16 particles. It used to take all the memory of the machine, printing nothing.
    quick_bad_input(ctx, hydrostatic_case(ctx), args=["--set", "particles/spacing=1e-9"],
                    contains=["trimps/particles/spacing", "l0 = 1e-09 m", "this machine's default"])
    result = ctx.runs[-1][1]
    check(ESTIMATE.search(result.stderr), f"the message gives no estimate and limit: {result.stderr!r}")


def limit_maximum_count(ctx):
    quick_bad_input(ctx, hydrostatic_case(ctx), args=["--set", "particles/maximum count=100"],
                    contains=["trimps/particles/spacing", "trimps/particles/maximum count = 100"])
    check(ESTIMATE.search(ctx.runs[-1][1].stderr), "the message gives no estimate")
    # The limit is an integer count, not negative.
    bad_input(ctx, base_case(), args=["--set", "particles/maximum count=-1"],
              contains=["trimps/particles/maximum count", "out of range"])


def limit_tall_tank(ctx):
    # 2^31 m: it ended in std::bad_alloc, exit 3, no summary.json.
    quick_bad_input(ctx, with_value("geometry/tank/height", 2147483648.0),
                    contains=["trimps/particles/spacing", "maximum count"])


def far_polygon():
    case = base_case()
    section_of(case, "geometry")["fluid polygons"] = {
        "far": {"points": [0.02, 0.12, 0.18, 0.12, -2.0e9, 0.18]}}
    return case


def limit_far_polygon_vertex(ctx):
    # A fluid polygon's vertex at x = -2e9 m: its lattice loop never ended.
    quick_bad_input(ctx, far_polygon(),
                    contains=["trimps/geometry/fluid polygons/far/points", "vertex 2 (-2e+09, 0.18)",
                              "outside the tank"])
    # Without a tank the walls make the domain.
    case = far_polygon()
    geometry = section_of(case, "geometry")
    geometry["tank"] = {"enabled": False}
    geometry["walls"] = {"floor": {"points": [0.0, 0.2, 0.0, 0.0, 0.2, 0.0, 0.2, 0.2]}}
    del case["trimps"]["probes"]
    quick_bad_input(ctx, case,
                    contains=["trimps/geometry/fluid polygons/far/points", "outside the box around the walls"])
    # A coordinate beyond any lattice, or not finite, is refused the same way.
    for value in [1.0e300, float("nan"), float("inf")]:
        case = far_polygon()
        section_of(case, "geometry/fluid polygons/far")["points"][4] = value
        quick_bad_input(ctx, case, contains=["trimps/geometry/fluid polygons/far/points"])


def limit_far_obstacle(ctx):
    # An obstacle 4.5 km outside a 1 m tank was accepted and made 2.4 million wall particles.
    case = base_case()
    section_of(case, "geometry/tank").update({"x max": 1.0, "height": 1.0})
    section_of(case, "geometry")["obstacles"] = {"rock": {"points": [4500.5, 0.1, 4500.7, 0.1, 4500.6, 0.3]}}
    quick_bad_input(ctx, case, contains=["trimps/geometry/obstacles/rock/points", "vertex 0 (4500.5, 0.1)",
                                         "lies 4499.5 m outside the tank's interior", "more than its size (1 m)"])


def out_of_memory(ctx):
    """A run whose memory is capped (RLIMIT_AS, ulimit -v) below its needs: exit 3 and summary.json's status
    'out of memory', whether the set-up or the first step is where an allocation fails. 125 000 fluid
    particles need about 300 MB (1650 bytes a particle, README.md "Limits", plus the libraries); the
    caps bracket that, so at least one run fails for want of memory (measured: 200 and 300 MB fail in
    the set-up, 400 and 500 MB in the first step, 800 MB completes)."""
    case = with_value("particles/spacing", 0.0004)
    # The default limit would refuse the case under these caps (it allows for RLIMIT_AS): a limit
    # given in the case lets the allocation itself fail.
    case["trimps"]["particles"]["maximum count"] = 10000000
    case["trimps"]["time"].update({"dt": 0.0002, "end": 0.0002})  # one step, stable at this spacing
    del case["trimps"]["probes"]
    path = ctx.write_case(case)
    out_of_memory_runs = 0
    for megabytes in [200, 300, 400, 500]:
        out = f"run-{megabytes}"
        result = ctx.trimps([path, "--output", out, "--quiet"], memory_limit=megabytes << 20)
        if result.returncode == 0:
            continue
        check(result.returncode == 3, f"{megabytes} MB: exit code {result.returncode}, expected 3 (or 0)")
        check("out of memory" in result.stderr, f"{megabytes} MB: stderr does not say 'out of memory'")
        check("Traceback" not in result.stderr, f"{megabytes} MB: a traceback on stderr")
        summary = load_summary(ctx, out)
        check(summary.get("status") == "out of memory", f"{megabytes} MB: summary status {summary.get('status')!r}")
        check("out of memory" in summary.get("failure", ""), f"{megabytes} MB: failure {summary.get('failure')!r}")
        out_of_memory_runs += 1
    check(out_of_memory_runs > 0, "no run ran out of memory: the caps no longer bracket the case's needs")


for _name, _function in [("limit_fine_spacing", limit_fine_spacing), ("limit_maximum_count", limit_maximum_count),
                         ("limit_tall_tank", limit_tall_tank), ("limit_far_polygon_vertex", limit_far_polygon_vertex),
                         ("limit_far_obstacle", limit_far_obstacle), ("out_of_memory", out_of_memory)]:
    register(_name, _function)


# --- output that cannot be written ---------------------------------------------------------------------
# Before the first step it is bad input: exit 2, one plain line naming the path and the reason, no step.

def unwritable_output_checks(ctx, output, contains, ranks=1):
    result = ctx.trimps(hydrostatic_args(ctx) + ["--output", output], ranks=ranks)
    check(result.returncode == 2, f"--output {output}: exit code {result.returncode}, expected 2")
    err = result.stderr
    check(err.count("trimps: error:") == 1, f"--output {output}: expected one error line, got {err!r}")
    for text in contains:
        check(text in err, f"--output {output}: the message does not contain {text!r}: {err!r}")
    for raw in ["filesystem error", "Traceback", "HDF5-DIAG", "terminate called"]:
        check(raw not in err, f"--output {output}: {raw!r} on stderr")
    check("step " not in result.stdout, f"--output {output}: a step ran")


def unwritable_output(ctx, ranks=1):
    unwritable_output_checks(ctx, "/proc/trimps-run",
                             ["cannot create the output directory '/proc/trimps-run'"], ranks=ranks)
    with open(ctx.path("plain-file"), "w") as f:
        f.write("not a directory\n")
    unwritable_output_checks(ctx, ctx.path("plain-file", "run"),
                             [f"cannot create the output directory '{ctx.path('plain-file', 'run')}'",
                              "Not a directory"],
                             ranks=ranks)
    if os.geteuid() != 0:  # root writes into a read-only directory
        os.mkdir(ctx.path("read-only"), 0o555)
        unwritable_output_checks(ctx, ctx.path("read-only", "run"), ["read-only/run", "Permission denied"], ranks=ranks)


def np2_unwritable_output(ctx):
    unwritable_output(ctx, ranks=2)


def full_disk_first_snapshot(ctx):
    """The first snapshot on a full disk (a 150 kB tmpfs; the test passes without checking where it cannot
    mount one): exit 2 naming the snapshot, no partial snapshot, no HDF5 error stack."""
    disk = ctx.path("disk")
    os.mkdir(disk)
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=150k", "tmpfs", disk], capture_output=True).returncode:
        print("full_disk_first_snapshot: cannot mount a tmpfs here; not checked")
        return
    try:
        # The example at l0 = 4 mm: a 400 kB snapshot.
        result = ctx.trimps([ctx.options.example, "--set", "time/end=0.002", "--output", os.path.join(disk, "run")])
        check(result.returncode == 2, f"exit code {result.returncode}, expected 2")
        check("snapshot_000000.h5" in result.stderr, "the message does not name the snapshot")
        check("bytes free on its file system" in result.stderr, "the message does not give the free space")
        check("HDF5-DIAG" not in result.stderr and "#000:" not in result.stderr, "HDF5's error stack on stderr")
        snapshots = os.listdir(os.path.join(disk, "run", "snapshots"))
        check(snapshots == [], f"a partial snapshot was left: {snapshots}")
    finally:
        subprocess.run(["umount", "-l", disk], capture_output=True)


register("unwritable_output", unwritable_output)
register("np2_unwritable_output", np2_unwritable_output, labels=["mpi"])
register("full_disk_first_snapshot", full_disk_first_snapshot, labels=["io"])


# --- driver -----------------------------------------------------------------------------------------

def run_check(name, options):
    function, _ = CHECKS[name]
    workdir = tempfile.mkdtemp(prefix=f"trimps-cli-{name}-")
    ctx = Context(options, workdir)
    try:
        function(ctx)
    except CheckFailed as e:
        print(f"FAIL {name}: {e}\n{ctx.describe_runs()}\n(run directory kept: {workdir})")
        return False
    except subprocess.TimeoutExpired as e:
        print(f"FAIL {name}: timed out: {e}\n(run directory kept: {workdir})")
        return False
    shutil.rmtree(workdir, ignore_errors=True)
    print(f"ok   {name} ({len(ctx.runs)} run(s))")
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--trimps", help="the trimps executable")
    parser.add_argument("--example", help="examples/hydrostatic/hydrostatic.yaml")
    parser.add_argument("--cases", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "cases"))
    parser.add_argument("--mpiexec", default="")
    parser.add_argument("--numproc-flag", default="-np")
    parser.add_argument("--mpiexec-flags", default="", help="extra mpiexec flags, one string")
    parser.add_argument("--list", action="store_true", help="print 'name;labels' for each check")
    parser.add_argument("names", nargs="*", help="checks to run (default: all that need one rank)")
    options = parser.parse_args()
    if options.list:
        for name, (_, labels) in CHECKS.items():
            print(name + ("|" + ",".join(labels) if labels else ""))
        return 0
    if not options.trimps or not options.example:
        parser.error("--trimps and --example are required")
    options.trimps = os.path.abspath(options.trimps)
    options.example = os.path.abspath(options.example)
    options.cases = os.path.abspath(options.cases)
    names = options.names or [n for n, (_, labels) in CHECKS.items() if "mpi" not in labels]
    unknown = [n for n in names if n not in CHECKS]
    if unknown:
        parser.error(f"unknown checks {unknown} (see --list)")
    failed = [n for n in names if not run_check(n, options)]
    if failed:
        print(f"{len(failed)} of {len(names)} check(s) failed: {' '.join(failed)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
