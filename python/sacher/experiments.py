"""sacher.run, sacher.report and sacher.eval: the `sacher` program's commands (the same code
as the command line, run as that program), with their tables returned as Python objects."""
import csv
import json
import os
import subprocess
import tempfile
from pathlib import Path

from . import _build


class Error(RuntimeError):
    """A `sacher` command failed; the message holds its error output."""


def sacher_program():
    """The `sacher` program of this build ($SACHER_EXE overrides it)."""
    exe = os.environ.get("SACHER_EXE", _build.SACHER_EXE)
    if not os.path.isfile(exe):
        raise Error(f"the sacher program {exe} does not exist: build the project "
                    "(scripts/setup.sh) or set SACHER_EXE")
    return exe


def _call(args, quiet=True):
    proc = subprocess.run([sacher_program()] + [str(a) for a in args], capture_output=True,
                          text=True)
    if proc.returncode != 0:
        tail = (proc.stderr.strip() or proc.stdout.strip()).splitlines()[-20:]
        raise Error(f"sacher {args[0]} exited with {proc.returncode}:\n" + "\n".join(tail))
    if not quiet:
        print(proc.stdout, end="")
    return proc.stdout


def _number(text):
    if text == "":
        return None
    try:
        value = float(text)
    except ValueError:
        return text
    return int(value) if value.is_integer() and "." not in text and "e" not in text else value


def read_table(path):
    """A CSV table of sacher's as a list of dicts (numbers as int/float, empty cells None)."""
    with open(path, newline="") as f:
        return [{k: _number(v) for k, v in row.items()} for row in csv.DictReader(f)]


class Report:
    """What `sacher report` wrote into a folder: summary (summary.csv, one dict per
    algorithm), reference (reference.csv, the reference controllers), improvement
    (improvement.csv, the probability of improvement for each pair) and markdown
    (summary.md)."""

    def __init__(self, folder):
        self.folder = Path(folder)
        self.summary = read_table(self.folder / "summary.csv")
        self.reference = self._optional("reference.csv")
        self.improvement = self._optional("improvement.csv")
        self.markdown = (self.folder / "summary.md").read_text()

    def _optional(self, name):
        path = self.folder / name
        return read_table(path) if path.exists() else []

    def row(self, algorithm):
        """summary's row of `algorithm` (its label, e.g. 'sacher')."""
        for r in self.summary:
            if r["algorithm"] == algorithm:
                return r
        raise KeyError(f"{self.folder}: no algorithm {algorithm!r} in summary.csv (have "
                       f"{[r['algorithm'] for r in self.summary]})")

    def __repr__(self):
        return f"<sacher.Report {self.folder}: {[r['algorithm'] for r in self.summary]}>"


def _overrides(set):
    if isinstance(set, str):
        set = [set]
    args = []
    for item in set or ():
        if "=" not in item:
            raise ValueError(f"set: {item!r} is not key.path=value")
        args += ["--set", item]
    return args


def run(experiment, set=(), out=None, resume=False, force=False, workers=None, only=None,
        quiet=True):
    """`sacher run`: the experiment's trials, then its report and tracking stage; returns
    the Report of the run folder. set: overrides ("train.epochs=5", ...)."""
    args = ["run", experiment] + _overrides(set)
    if out is None:
        out = Path("runs") / Path(experiment).stem
    args += ["--out", out]
    if resume:
        args.append("--resume")
    if force:
        args.append("--force")
    if workers is not None:
        args += ["--workers", int(workers)]
    if only:
        args += ["--only", ",".join([only] if isinstance(only, str) else only)]
    _call(args, quiet)
    return Report(out)


def report(folder, out=None, plots=True, tracking=True, quiet=True):
    """`sacher report`: writes the run folder's tables (and figures) again; returns them."""
    args = ["report", folder]
    if out is not None:
        args += ["--out", out]
    if not plots:
        args.append("--no-plots")
    if not tracking:
        args.append("--no-tracking")
    _call(args, quiet)
    return Report(folder if out is None else out)


def evaluate(policy, episodes=1000, seed=0, config=None, set=(), test_set=False,
             test_split=False, quiet=True):
    """`sacher eval`: flies the policy file on fresh tasks of its env (from `config`, by
    default the nearest config.yaml above the policy); test_set=True flies the config's
    validation set (heldout.csv's tasks), test_split=True its test split. Returns a dict of the figures eval
    prints (success, collision, clean_success, mean_return, final_distance, length,
    collision_forced: fractions, None where unknown) with "episodes_table": one dict per
    episode (task, success, collision, collision_forced, length, return)."""
    with tempfile.TemporaryDirectory(prefix="sacher_eval_") as tmp:
        summary, episodes_csv = Path(tmp) / "summary.json", Path(tmp) / "episodes.csv"
        args = ["eval", policy, "--json", summary, "--episodes-csv", episodes_csv]
        if test_set and test_split:
            raise ValueError("eval: test_set or test_split, not both")
        if test_set:
            args.append("--test-set")
        elif test_split:
            args.append("--test-split")
        else:
            args += ["--episodes", int(episodes), "--seed", int(seed)]
        if config is not None:
            args += ["--config", config]
        args += _overrides(set)
        _call(args, quiet)
        result = json.loads(summary.read_text())
        result["episodes_table"] = read_table(episodes_csv)
    return result
