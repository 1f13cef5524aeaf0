#!/usr/bin/python3
"""A deterministic fuzz test of the case reader and the case checks: mutants of every case file of
the repository (examples/*/*.yaml, test/**/*.yaml) are run as `trimps CASE --preview --quiet --output
DIR`, and every outcome must be one of

  ok          exit 0
  bad input   exit 2, one "trimps: error:" message naming a key (a path such as particles/spacing)
              or a line (FILE:LINE), and nothing written: DIR and the case's output/directory absent

Anything else is a failure: a signal, exit 3 or 1 (an uncaught exception, "terminate called"),
sanitizer output, a run over the time limit (a hang) or over the memory limit (ulimit -v: a failed
allocation ends as exit 3 with bad_alloc, or a signal).

The mutants come from a fixed random state, so every run tries the same cases: numbers of every
sign and magnitude, NaN and infinities, deleted and duplicated keys, wrong types, unicode in keys,
names, strings and comments, empty files, binary garbage and truncated files, one to three changes
a case. A share of them changes particles/spacing.

Some mutants make a case too large to build (a spacing far below the case's, a coordinate or a
layer count of thousands): the particle-count limits before allocation will turn them into bad
input. Until then they hang or run out of memory; --pending-limits reports such cases as "pending"
instead of failing (any other failure of theirs still fails).

Usage:
  fuzz_cases.py --trimps PATH [--root REPO] [--count N] [--jobs J] [--timeout S] [--memory-mb M]
                [--pending-limits] [--list-failures] [--verbose] [--keep DIR] [--only N...]
"""

import argparse
import concurrent.futures
import glob
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import yaml  # PyYAML: only to read the original case files into a tree (BaseLoader: every scalar as text)

RANDOM_STATE = 20261218

# One-rank runs without Open MPI's network probing (as cli_tests.py does).
SINGLETON_MPI_ENVIRONMENT = {
    "OMPI_MCA_ess_singleton_isolated": "1",
    "OMPI_MCA_pml": "ob1",
    "OMPI_MCA_btl": "self,vader",
}

NUMBERS = ["0", "-0.0", "-1", "1", "2", "0.5", "3", "1e-300", "1e300", "-1e300", "-2e9", "2e9", "2147483647",
           "2147483648", "-2147483649", "9223372036854775807", "9223372036854775808", "123456789012345678901234567890",
           "1e-9", "-1e-12", "1e400", "4.9e-324", "0x10", "1_000", "+1", "1.", ".5", "1e3", "-1e3"]
NON_FINITE = [".nan", ".NaN", ".inf", "-.inf", "+.inf", "nan", "inf", "-inf", "NaN", "Infinity"]
WRONG_TYPES = ['"text"', "text", "[1, 2]", "[]", "{}", "{a: 1}", "true", "no", "~", "null", '""', "'0.1'",
               "[[1, 2], [3]]", "[.nan, 1]", "[a, 1]", "!!binary aGVsbG8=", "&anchor 1", "*missing"]
UNICODE = ["wässer", "水", "😀 emoji", "Ω/π", "e\u0301", "\u200b", "naïve name", "CMPS\u2010HS", "\u202eevil",
           "Åström", "ŝpacing", "x\u00a0max", "a/b", "a,b", "time", "", "x" * 5000, "tab\there", "line\\nbreak"]
SPACINGS = ["0", "-0.01", "1e-300", "1e-6", "1e-4", "0.0101", "1e300", ".nan", ".inf", "-.inf", "text",
            "[0.01]", "{value: 0.01}", "1", "100", "2147483648"]

# A mutant whose changed number makes a case this large waits for the particle-count limits.
PENDING_KEYS = re.compile(r"(^|/)(particles/spacing|geometry/.*|wall layers|dummy layers)$")


class Raw(str):
    """A YAML snippet emitted as is (a mutant's value: '.nan', '[1, 2]', '"text"')."""


def tree(node):
    """The loaded YAML as nested lists of [key, value] pairs (keys may then repeat), lists and text."""
    if isinstance(node, dict):
        return [[k, tree(v)] for k, v in node.items()]
    if isinstance(node, list):
        return ("list", [tree(v) for v in node])
    return node


def scalar(text):
    """A scalar of the original file: written back plainly where YAML reads it back unchanged."""
    if isinstance(text, Raw):
        return str(text)
    if text == "" or re.search(r"^([\s,\[\]{}#&*!|>'\"%@`]|[-?:]( |$))|: | #|:$|\s$|[\x00-\x1f]", text):
        return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    return text


def emit(node, indent=0):
    lines = []
    pad = " " * indent
    for key, value in node:
        k = scalar(key)
        if isinstance(value, list):
            if value:
                lines.append(f"{pad}{k}:")
                lines.extend(emit(value, indent + 2))
            else:
                lines.append(f"{pad}{k}: {{}}")
        elif isinstance(value, tuple):
            items = value[1]
            if all(isinstance(v, str) for v in items):
                lines.append(f"{pad}{k}: [" + ", ".join(scalar(v) for v in items) + "]")
            else:
                lines.append(f"{pad}{k}:")
                for v in items:
                    lines.append(f"{pad}  - " + (scalar(v) if isinstance(v, str) else "{}"))
        else:
            lines.append(f"{pad}{k}: {scalar(value)}")
    return lines


def leaves(node, prefix=""):
    """(path, parent list, index) of every key of the tree: sections, lists and scalars."""
    found = []
    for index, (key, value) in enumerate(node):
        path = f"{prefix}/{key}" if prefix else key
        found.append((path, node, index))
        if isinstance(value, list):
            found.extend(leaves(value, path))
    return found


def find(node, path):
    for entry in leaves(node):
        if entry[0] == path:
            return entry
    return None


class Mutator:
    def __init__(self, rng, text):
        self.rng = rng
        self.text = text
        self.root = tree(yaml.load(text, Loader=yaml.BaseLoader))
        self.changes = []
        self.pending = False

    def pick(self, kind=None):
        entries = leaves(self.root)
        if kind == "scalar":
            entries = [e for e in entries if isinstance(e[1][e[2]][1], str)] or entries
        return self.rng.choice(entries)

    def set_value(self, entry, value, what):
        path, parent, index = entry
        parent[index][1] = Raw(value)
        self.changes.append(f"{what} {path} = {value}")
        if PENDING_KEYS.search(path) and is_large_number(value):
            self.pending = True

    def number(self):
        self.set_value(self.pick("scalar"), self.rng.choice(NUMBERS), "number")

    def list_element(self):
        lists = [e for e in leaves(self.root) if isinstance(e[1][e[2]][1], tuple)]
        if not lists:
            return self.number()
        path, parent, index = self.rng.choice(lists)
        items = list(parent[index][1][1])
        k = self.rng.randrange(len(items))
        items[k] = Raw(self.rng.choice(NUMBERS + NON_FINITE + ['"x"', "[1]"]))
        parent[index][1] = ("list", items)
        self.changes.append(f"list element {path}[{k}] = {items[k]}")
        if PENDING_KEYS.search(path) and is_large_number(items[k]):
            self.pending = True

    def non_finite(self):
        self.set_value(self.pick("scalar"), self.rng.choice(NON_FINITE), "non-finite")

    def spacing(self, finer=False):
        entry = find(self.root, "trimps/particles/spacing")
        if entry is None:
            return self.number()
        original = self.original_spacing()
        if finer and original:
            # A whole fraction keeps the geometry on the lattice: a valid case, 4 to 16 times as large (a
            # preview of a few seconds), or 10^6 times, which the particle-count limits must refuse. Between
            # them, a valid case could take minutes: no fuzz case. In 3D a fraction 1/k makes k^3 times the
            # particles: only 1/2 (8 times; a quarter made the 3D dam break's preview 4.6 s, 2.5 million
            # particles, over the 5 s a finer-spacing mutant gets when two run at once).
            fractions = [2, 1000, 10000] if self.dimension() == 3 else [2, 3, 4, 1000, 10000]
            value = repr(original / self.rng.choice(fractions))
        else:
            value = self.rng.choice(SPACINGS)
        entry[1][entry[2]][1] = Raw(value)
        self.changes.append(f"spacing = {value}")
        if original and is_number(value) and 0 < float(value) < original / 3:
            self.pending = True

    def dimension(self):
        try:
            return int(yaml.safe_load(self.text)["trimps"].get("dimension", 2))
        except (KeyError, TypeError, ValueError, AttributeError, yaml.YAMLError):
            return 2

    def original_spacing(self):
        try:
            return float(yaml.safe_load(self.text)["trimps"]["particles"]["spacing"])
        except (KeyError, TypeError, ValueError, yaml.YAMLError):
            return None

    def delete(self):
        path, parent, index = self.pick()
        del parent[index]
        self.changes.append(f"delete {path}")

    def duplicate(self):
        path, parent, index = self.pick()
        key, value = parent[index]
        copy = [key, Raw(self.rng.choice(NUMBERS)) if isinstance(value, str) else value]
        parent.insert(index + 1, copy)
        self.changes.append(f"duplicate {path}")

    def wrong_type(self):
        path, parent, index = self.pick()
        value = parent[index][1]
        if isinstance(value, list):  # a section made a scalar or a list
            parent[index][1] = Raw(self.rng.choice(["5", "text", "[1, 2]", "~", "[a: 1]"]))
        elif isinstance(value, tuple):  # a list made a section or a scalar
            parent[index][1] = self.rng.choice([[["x", "1"]], Raw("0.5"), Raw("text")])
        else:
            parent[index][1] = Raw(self.rng.choice(WRONG_TYPES))
        self.changes.append(f"wrong type {path} = {parent[index][1]!s:.40}")

    def unicode(self):
        path, parent, index = self.pick()
        word = self.rng.choice(UNICODE)
        if self.rng.random() < 0.5:
            parent[index][0] = parent[index][0] + word if self.rng.random() < 0.5 else word
            self.changes.append(f"unicode key {path} -> {parent[index][0]}")
        else:
            self.set_value((path, parent, index), scalar(word), "unicode value")

    def emitted(self):
        return "\n".join(emit(self.root)) + "\n"


def is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def is_large_number(text):
    """A length of thousands of metres, a count of thousands, or a tiny length: a huge lattice."""
    try:
        value = float(str(text).replace("_", ""))
    except ValueError:
        return False
    return value == value and (abs(value) >= 1e3 or 0 < abs(value) < 1e-3)


STRUCTURAL = ["number", "number", "number", "list_element", "non_finite", "spacing", "delete", "duplicate",
              "wrong_type", "wrong_type", "unicode"]


def textual(rng, data):
    """Byte-level damage to a whole file: truncation, garbage, encodings, comments."""
    kind = rng.choice(["truncate", "truncate", "garbage", "splice", "empty", "bom", "crlf", "tab", "comment",
                       "nul", "latin1", "top level", "duplicate top", "aliases", "deep"])
    if kind == "truncate":
        cut = rng.randrange(len(data) + 1)
        return data[:cut], f"truncated at byte {cut} of {len(data)}"
    if kind == "garbage":
        n = rng.choice([1, 16, 256, 4096])
        return bytes(rng.randrange(256) for _ in range(n)), f"{n} bytes of garbage"
    if kind == "splice":
        at = rng.randrange(len(data) + 1)
        junk = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 64)))
        return data[:at] + junk + data[at:], f"{len(junk)} garbage bytes at byte {at}"
    if kind == "empty":
        return rng.choice([b"", b"\n", b"   \n\n", b"# only a comment \xe2\x9c\x93\n", b"trimps:\n", b"trimps: 5\n",
                           b"trimps: []\n", b"- a\n- b\n", b"{}\n", b"---\n...\n", b"trimps: {}\n"]), "empty-ish file"
    if kind == "bom":
        return b"\xef\xbb\xbf" + data, "byte-order mark"
    if kind == "crlf":
        return data.replace(b"\n", b"\r\n"), "CRLF line ends"
    if kind == "tab":
        lines = data.split(b"\n")
        k = rng.randrange(len(lines))
        lines[k] = lines[k].replace(b"  ", b"\t", 1)
        return b"\n".join(lines), f"tab in line {k + 1}"
    if kind == "comment":
        lines = data.split(b"\n")
        k = rng.randrange(len(lines) + 1)
        lines.insert(k, "# ünïcödé ✓ 水 😀 \u202e".encode())
        return b"\n".join(lines), f"unicode comment at line {k + 1}"
    if kind == "nul":
        at = rng.randrange(len(data) + 1)
        return data[:at] + b"\x00" + data[at:], f"NUL at byte {at}"
    if kind == "latin1":
        return data.replace(b"trimps:", "trimps: # caf\xe9".encode("latin-1"), 1), "latin-1 byte in a comment"
    if kind == "top level":
        return data.replace(b"trimps:", rng.choice([b"trimps2:", b"TRIMPS:", "trïmps:".encode(), b"? trimps\n:"]),
                            1), "top-level key changed"
    if kind == "aliases":  # an anchored list referenced nine times a level: 9^levels copies if expanded
        levels = rng.choice([3, 8, 12])
        lines = ["  a0: &a0 [x, x, x, x, x, x, x, x, x]"]
        for level in range(1, levels):
            lines.append(f"  a{level}: &a{level} {{" + ", ".join(f"k{j}: *a{level - 1}" for j in range(9)) + "}")
        return data.replace(b"trimps:", ("trimps:\n" + "\n".join(lines)).encode(), 1), f"alias bomb, {levels} levels"
    if kind == "deep":
        depth = rng.choice([100, 3000, 100000])
        opening, closing = rng.choice([("[", "]"), ("{a: ", "}")])
        return data + f"\nx: {opening * depth}1{closing * depth}\n".encode(), f"nesting {depth} deep"
    return data + b"\n" + data, "the whole case twice"


def make_cases(sources, count, rng):
    cases = []
    texts = {}
    for path in sources:
        with open(path, "rb") as f:
            texts[path] = f.read()
    for number in range(count):
        source = sources[number % len(sources)]
        data = texts[source]
        description, pending = [], False
        try:
            mutator = Mutator(rng, data.decode())
        except yaml.YAMLError:
            mutator = None  # a case that is broken on purpose (syntax_error.yaml): bytes only
        if mutator is not None and number % 8 == 0 and mutator.original_spacing():
            mutator.spacing(finer=True)  # the spacing alone, often a valid finer one
            data = mutator.emitted().encode()
            cases.append({"number": number, "source": source, "data": data, "changes": mutator.changes,
                          "pending": mutator.pending})
            continue
        if mutator is not None and rng.random() < 0.8:
            for _ in range(rng.choice([1, 1, 1, 2, 3])):
                if not mutator.root:  # everything deleted
                    break
                getattr(mutator, rng.choice(STRUCTURAL))()
            data = mutator.emitted().encode()
            description, pending = mutator.changes, mutator.pending
        if mutator is None or rng.random() < 0.35 or not description:
            data, what = textual(rng, data)
            description = description + [what]
        cases.append({"number": number, "source": source, "data": data, "changes": description, "pending": pending})
    return cases


def classify(code, timed_out, stderr, case_path, output, workdir):
    """The outcome of one run: 'ok', 'bad input', or a failure's description."""
    if timed_out:
        return "timeout"
    if code < 0:
        return f"signal {signal.Signals(-code).name}"
    if re.search(r"AddressSanitizer|UndefinedBehaviorSanitizer|runtime error:|LeakSanitizer", stderr):
        return "sanitizer"
    if code not in (0, 2) and re.search(r"bad_alloc|failed to allocate|Cannot allocate memory", stderr):
        return "memory limit"
    if "terminate called" in stderr:
        return "terminate called"
    if code == 0:
        written = sorted(os.listdir(output)) if os.path.isdir(output) else []
        if written != ["preview.h5", "preview.png", "preview.xdmf"]:
            return f"exit 0 but the preview wrote {written}"
        return "ok"
    if code != 2:
        return f"exit {code}"
    errors = stderr.count("trimps: error:")
    if errors != 1:
        return f"exit 2 with {errors} error lines"
    message = stderr.replace(case_path, "CASE")
    names_line = re.search(r"CASE:\d+", message) is not None
    # A key path (particles/spacing; a key's name may start with spaces: trimps/  column), or the
    # top-level key itself when the file has no (right) one.
    names_key = re.search(r"[^\s/'\"(]+/ *[^\s/]|'trimps'|\(trimps:\)", message.replace("CASE", "")) is not None
    if not (names_line or names_key):
        return "exit 2 naming no key or line"
    if os.path.exists(output):
        return "exit 2 but the output directory was written"
    left = sorted(set(os.listdir(workdir)) - {os.path.basename(case_path), "output"})
    if left or os.path.exists(os.path.join(workdir, "output")):
        return f"exit 2 but files were written: {left or ['output']}"
    return "bad input"


def run_case(case, options):
    scratch = tempfile.mkdtemp(prefix=f"trimps-fuzz-{case['number']:04d}-")
    # Open MPI's session directory apart: concurrent singletons share one under /tmp (job 1 of family 0
    # each), and one cleaning it up aborts the start of another ("Local abort before MPI_INIT completed").
    workdir, mpi_tmp = os.path.join(scratch, "run"), os.path.join(scratch, "tmp")
    os.makedirs(workdir)
    os.makedirs(mpi_tmp)
    case_path = os.path.join(workdir, "case.yaml")
    with open(case_path, "wb") as f:
        f.write(case["data"])
    output = os.path.join(workdir, "preview")
    environment = dict(os.environ)
    environment.update({k: v for k, v in SINGLETON_MPI_ENVIRONMENT.items() if k not in os.environ})
    environment["TMPDIR"] = mpi_tmp
    # ulimit -v in the shell that execs trimps: a runaway case fails alone instead of taking the machine.
    command = ["bash", "-c", f'ulimit -v {options.memory_mb * 1024} && exec "$@"', "trimps", options.trimps,
               case_path, "--preview", "--quiet", "--output", output]
    start = time.monotonic()
    process = subprocess.Popen(command, cwd=workdir, env=environment, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, start_new_session=True)
    timed_out = False
    # A huge-lattice case needs only the reading and the checks once the limits refuse it.
    limit = min(options.timeout, 5.0) if case["pending"] else options.timeout
    try:
        _, err = process.communicate(timeout=limit)
    except subprocess.TimeoutExpired:
        timed_out = True
        os.killpg(process.pid, signal.SIGKILL)
        _, err = process.communicate()
    elapsed = time.monotonic() - start
    stderr = err.decode(errors="replace")
    outcome = classify(process.returncode, timed_out, stderr, case_path, output, workdir)
    if outcome not in ("ok", "bad input") and options.keep:
        kept = os.path.join(options.keep, f"case_{case['number']:04d}.yaml")
        shutil.copyfile(case_path, kept)
    shutil.rmtree(scratch, ignore_errors=True)
    return outcome, elapsed, stderr


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    here = os.path.dirname(os.path.abspath(__file__))
    parser.add_argument("--trimps", required=True)
    parser.add_argument("--root", default=os.path.normpath(os.path.join(here, "..", "..")), help="the repository")
    parser.add_argument("--count", type=int, default=400, help="mutants (default 400)")
    parser.add_argument("--jobs", type=int, default=2, help="cases run at once (default 2)")
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds a case may take (default 10)")
    parser.add_argument("--memory-mb", type=int, default=4096, help="ulimit -v of a case, in MiB (default 4096)")
    parser.add_argument("--pending-limits", action="store_true",
                        help="report a huge-lattice mutant that hangs or runs out of memory as pending, not failed")
    parser.add_argument("--list-failures", action="store_true", help="print every failed and pending case")
    parser.add_argument("--verbose", action="store_true", help="print every case's outcome and changes")
    parser.add_argument("--keep", help="copy the case file of every failure into this directory")
    parser.add_argument("--only", type=int, nargs="*", help="run only these case numbers")
    options = parser.parse_args()
    options.trimps = os.path.abspath(options.trimps)
    if options.keep:
        os.makedirs(options.keep, exist_ok=True)

    sources = sorted(glob.glob(os.path.join(options.root, "examples", "*", "*.yaml")) +
                     glob.glob(os.path.join(options.root, "test", "**", "*.yaml"), recursive=True))
    cases = make_cases(sources, options.count, random.Random(RANDOM_STATE))
    if options.only:
        cases = [c for c in cases if c["number"] in options.only]
    start = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=options.jobs) as pool:
        results = list(pool.map(lambda c: run_case(c, options), cases))
    duration = time.monotonic() - start

    table, failed, pending = {}, [], []
    for case, (outcome, elapsed, stderr) in zip(cases, results):
        passed = outcome in ("ok", "bad input")
        awaiting = not passed and case["pending"] and outcome in ("timeout", "memory limit", "signal SIGKILL")
        label = outcome if passed else ("pending: " if awaiting else "FAIL: ") + outcome
        table[label] = table.get(label, 0) + 1
        if not passed:
            (pending if awaiting and options.pending_limits else failed).append((case, outcome, elapsed, stderr))

    if options.verbose:
        for case, (outcome, elapsed, stderr) in zip(cases, results):
            last = (stderr.strip().splitlines() or [""])[-1]
            print(f"#{case['number']} {outcome} ({elapsed:.1f} s): " + "; ".join(case["changes"]) + f" -> {last[:200]}")
    print(f"{len(cases)} mutants of {len(sources)} case files, {options.jobs} at a time: {duration:.1f} s")
    print(f"{'outcome':<60} {'cases':>6}")
    for label, n in sorted(table.items(), key=lambda item: (-item[1], item[0])):
        print(f"{label:<60} {n:>6}")
    slowest = max(results, key=lambda r: r[1])[1] if results else 0.0
    print(f"slowest case: {slowest:.1f} s")
    if options.list_failures or failed:
        for title, group in (("failed", failed), ("pending the particle-count limits", pending)):
            for case, outcome, elapsed, stderr in group if (options.list_failures or title == "failed") else []:
                source = os.path.relpath(case["source"], options.root)
                print(f"\n{title} #{case['number']} ({outcome}, {elapsed:.1f} s): {source}: "
                      + "; ".join(case["changes"]))
                print("  stderr: " + (stderr.strip().splitlines() or [""])[-1][:300])
    if failed:
        print(f"\n{len(failed)} case(s) failed (rerun one: --only N --keep DIR)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
