#!/usr/bin/env python3
"""Speed on the standard tasks where the peers publish theirs: whole `sacher run` commands timed.

    scripts/bench_standard.py [--sacher BIN] [--repeats N] [--peer CMD] [--zoo] [--json FILE]

- rltools row: `sacher run experiments/standard/pendulum_rltools.yaml` (SAC on Pendulum-v1 at
  RLtools' benchmark configuration: 10k steps, 64 wide, batch 100, one update per step), the
  whole process timed (start-up, trial set-up, training, evaluation, export, report), N times
  with the environment as it is (OpenBLAS pinned to its AVX2 kernels here) and N times with
  OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE unset; medians. The training loop's own rate is the
  trial's updates over its progress.csv wall time (the epoch's training and its evaluation).
- --peer CMD: the same timing for another command (RLtools' own benchmark binary, built
  outside this project), with both kernel settings, so both figures come from one run.
- --zoo: the zoo's Pendulum SAC (experiments/standard/pendulum.yaml, sac, one seed, 20k steps,
  256 wide), seconds per seed, once with each kernel setting.

Prints a table and the processor (lscpu family and model); --json writes the figures.
"""

import argparse
import csv
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
UNPIN = ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")


def processor():
    fields = {}
    out = subprocess.run(["lscpu"], capture_output=True, text=True, check=False).stdout
    for line in out.splitlines():
        key, _, value = line.partition(":")
        fields[key.strip()] = value.strip()
    return (f"{fields.get('Model name', '?')} (family {fields.get('CPU family', '?')}, "
            f"model {fields.get('Model', '?')})")


def environment(pinned):
    env = dict(os.environ)
    env["OPENBLAS_NUM_THREADS"] = "1"  # one core, as the peers' figures
    if not pinned:
        for name in UNPIN:
            env.pop(name, None)
    return env


def timed(command, env):
    start = time.perf_counter()
    result = subprocess.run(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True, check=False)
    elapsed = time.perf_counter() - start
    if result.returncode != 0:
        sys.exit(f"bench_standard: {' '.join(command)} failed ({result.returncode}):\n"
                 f"{result.stderr[-2000:]}")
    return elapsed


def loop_rate(trial_dir):
    """Updates per second of the trial's training loop, from its progress.csv."""
    with open(os.path.join(trial_dir, "progress.csv"), newline="", encoding="utf-8") as stream:
        rows = list(csv.DictReader(stream))
    last = rows[-1]
    return float(last["updates"]) / float(last["wall_time_s"]), int(float(last["updates"]))


def sacher_row(sacher, experiment, extra, repeats, pinned, work):
    walls, rates, updates = [], [], 0
    for k in range(repeats):
        out = os.path.join(work, f"run_{'pinned' if pinned else 'unpinned'}_{k}")
        command = [sacher, "run", os.path.join(ROOT, experiment), "--out", out, "--force"] + extra
        walls.append(timed(command, environment(pinned)))
        trial = os.path.join(out, "sac", "seed_0")
        rate, updates = loop_rate(trial)
        rates.append(rate)
        shutil.rmtree(out, ignore_errors=True)
    return {"wall_s_median": statistics.median(walls), "wall_s": walls,
            "updates_per_s_median": statistics.median(rates), "updates": updates}


def peer_row(peer, repeats, pinned):
    walls = [timed(["bash", "-c", peer], environment(pinned)) for _ in range(repeats)]
    return {"wall_s_median": statistics.median(walls), "wall_s": walls}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sacher", default=os.path.join(ROOT, "build", "experiments", "sacher"))
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--peer", help="a command to time beside sacher (e.g. RLtools' benchmark)")
    parser.add_argument("--zoo", action="store_true", help="also the zoo's Pendulum SAC, one seed")
    parser.add_argument("--json", help="write the figures here")
    args = parser.parse_args()
    if not os.access(args.sacher, os.X_OK):
        sys.exit(f"bench_standard: {args.sacher} not found (scripts/setup.sh builds it)")
    if args.repeats < 1:
        sys.exit("bench_standard: --repeats must be at least 1")
    figures = {"processor": processor(), "date": time.strftime("%Y-%m-%d"), "rows": {}}
    with tempfile.TemporaryDirectory(prefix="sacher_bench_") as work:
        for pinned in (True, False):
            kernels = "pinned" if pinned else "unpinned"
            figures["rows"][f"sacher_rltools_{kernels}"] = sacher_row(
                args.sacher, "experiments/standard/pendulum_rltools.yaml", [], args.repeats,
                pinned, work)
            if args.peer:
                figures["rows"][f"peer_{kernels}"] = peer_row(args.peer, args.repeats, pinned)
            if args.zoo:
                figures["rows"][f"sacher_zoo_sac_{kernels}"] = sacher_row(
                    args.sacher, "experiments/standard/pendulum.yaml",
                    ["--only", "sac", "--set", "seeds=[0]", "--set", "report.plots=false"], 1,
                    pinned, work)
    print(f"{figures['date']}, {figures['processor']}, OpenBLAS one thread; medians of "
          f"{args.repeats} runs (the zoo row: one run)")
    print(f"{'row':32} {'whole command [s]':>18} {'loop [updates/s]':>17}")
    for name, row in figures["rows"].items():
        rate = row.get("updates_per_s_median")
        print(f"{name:32} {row['wall_s_median']:18.2f} "
              f"{'' if rate is None else format(rate, '17.0f')}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as stream:
            json.dump(figures, stream, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
