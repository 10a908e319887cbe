#!/usr/bin/env python3
"""Learning-study curves and milestone table from trial folders (docs/learning.md).

    python3 scripts/study.py --out docs/figures/study_x \\
        "paper preset=runs/study/paper/sacher/seed_0" \\
        "recipe=runs/study/tuned/sacher/seed_0,runs/study/tuned/sacher/seed_1"

Each positional argument is LABEL=TRIAL_DIR[,TRIAL_DIR...]: the trials (seeds) of one
configuration, each a folder with a progress.csv (`sacher compare` calls it with one label per
run and algorithm). Writes OUT.png (and OUT.svg with --svg) (evaluation success and
clean success vs env steps: mean over the label's seeds with a min-max band) and OUT.md, and
prints the table: per label the env steps at which each seed's evaluation success first
reached 25 / 50 / 66 / 90 % and its clean success 80 % ("not within N k" where a seed's N k
env steps did not get there), the final success, clean success and collision rate (mean of the
last FINAL_FRACTION of each seed's evaluations, then mean, min and max over seeds), the env
steps and the wall time per trial. Rows are aligned by epoch (seeds differ in env steps per
epoch because arrivals end episodes early); the x axis is the mean env steps of that epoch
over the seeds that reached it (seeds may have run different numbers of epochs). --epochs N
reads only each trial's first N epochs, to compare runs of different lengths at equal epochs.
"""

import argparse
import csv
import math
import os
import sys

from debian_python import reexec_or_exit

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt
except ImportError as import_error:
    if __name__ == "__main__":
        reexec_or_exit("study", import_error)
    raise

THRESHOLDS = (0.25, 0.50, 0.66, 0.90)
CLEAN_THRESHOLD = 0.80
COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2")


def read_progress(trial_dir, epochs=None):
    """A trial's progress.csv as columns; with `epochs`, only its first `epochs` rows."""
    path = os.path.join(trial_dir, "progress.csv")
    if not os.path.exists(path):
        sys.exit(f"study: error: {path}: no such file")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"study: error: {path}: no evaluation rows yet")
    if epochs is not None:
        rows = rows[:epochs]
    return {key: np.array([float(r[key]) for r in rows]) for key in rows[0]}


def first_reaching(progress, threshold, key="eval_success"):
    hits = np.nonzero(progress[key] >= threshold - 1e-9)[0]
    return progress["env_steps"][hits[0]] if hits.size else math.nan


def final_mean(values, fraction):
    n = max(1, int(math.ceil(fraction * len(values))))
    return float(np.mean(values[-n:]))


def steps_text(values, budgets):
    """Milestone env steps per seed; a seed that never reached it is "not within" its budget
    (its last env steps), since a longer run might have."""
    finite = [v for v in values if not math.isnan(v)]
    missing = [b for v, b in zip(values, budgets) if math.isnan(v)]
    within = f"not within {max(missing) / 1000:.0f}k" if missing else ""
    if not finite:
        return within
    text = f"{np.mean(finite) / 1000:.0f}k"
    if len(values) > 1:
        text += f" ({min(finite) / 1000:.0f}-{max(finite) / 1000:.0f}k)"
    if missing:
        text += f", {len(missing)} of {len(values)} {within}"
    return text


def stat_text(values):
    values = 100.0 * np.asarray(values)
    if values.size == 1:
        return f"{values[0]:.1f}"
    return f"{values.mean():.1f} ({values.min():.1f}-{values.max():.1f})"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("configs", nargs="+", help="LABEL=TRIAL_DIR[,TRIAL_DIR...]")
    parser.add_argument("--out", required=True, help="output path without extension")
    parser.add_argument("--final-fraction", type=float, default=0.1)
    parser.add_argument("--title", default="UAV task, 100 fixed evaluation tasks")
    parser.add_argument("--table", help="where the table goes (default: OUT.md)")
    parser.add_argument("--svg", action="store_true", help="also write OUT.svg")
    parser.add_argument("--epochs", type=int,
                        help="only each trial's first EPOCHS epochs (to compare at equal epochs)")
    args = parser.parse_args()
    if args.epochs is not None and args.epochs < 1:
        sys.exit(f"study: error: --epochs {args.epochs}: expected at least 1")

    configs = []
    for item in args.configs:
        if "=" not in item:
            sys.exit(f"study: error: '{item}': expected LABEL=TRIAL_DIR[,TRIAL_DIR...]")
        label, dirs = item.split("=", 1)
        configs.append((label, [read_progress(d, args.epochs) for d in dirs.split(",") if d]))

    header = ("| configuration | seeds | env steps to 25 % | 50 % | 66 % | 90 % | to 80 % clean | "
              "final success % | clean success % | collision % | env steps per trial | "
              "wall time per trial [min] |")
    lines = [header, "|" + "---|" * 12]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2), sharey=True)
    for index, (label, trials) in enumerate(configs):
        colour = COLOURS[index % len(COLOURS)]
        # Seeds may have run different numbers of epochs: each epoch averages the seeds that
        # reached it; the band shows where at least two did.
        epochs = max(len(t["epoch"]) for t in trials)
        x, mean, low, high, count = [], [], [], [], []
        for key in ("eval_success", "eval_clean_success"):
            rows = [[t[key][i] * 100.0 for t in trials if i < len(t[key])] for i in range(epochs)]
            mean.append([np.mean(r) for r in rows])
            low.append([min(r) for r in rows])
            high.append([max(r) for r in rows])
        x = [np.mean([t["env_steps"][i] for t in trials if i < len(t["env_steps"])])
             for i in range(epochs)]
        count = np.array([sum(i < len(t["epoch"]) for t in trials) for i in range(epochs)])
        for k, ax in enumerate(axes):
            ax.plot(x, mean[k], color=colour, label=f"{label} ({len(trials)} seed"
                    f"{'s' if len(trials) > 1 else ''})")
            if len(trials) > 1:
                ax.fill_between(x, low[k], high[k], where=count > 1, color=colour, alpha=0.2)
        cells = [label, str(len(trials))]
        budgets = [t["env_steps"][-1] for t in trials]
        for threshold in THRESHOLDS:
            cells.append(steps_text([first_reaching(t, threshold) for t in trials], budgets))
        cells.append(steps_text([first_reaching(t, CLEAN_THRESHOLD, "eval_clean_success")
                                 for t in trials], budgets))
        f = args.final_fraction
        cells.append(stat_text([final_mean(t["eval_success"], f) for t in trials]))
        cells.append(stat_text([final_mean(t["eval_clean_success"], f) for t in trials]))
        cells.append(stat_text([final_mean(t["eval_collision"], f) for t in trials]))
        steps = [t["env_steps"][-1] / 1000 for t in trials]
        cells.append(f"{np.mean(steps):.0f}k" if max(steps) - min(steps) < 20 else
                     f"{np.mean(steps):.0f}k ({min(steps):.0f}-{max(steps):.0f}k)")
        cells.append(f"{np.mean([t['wall_time_s'][-1] for t in trials]) / 60:.1f}")
        lines.append("| " + " | ".join(cells) + " |")
    for ax, name in zip(axes, ("success", "clean success (no collision)")):
        ax.axhline(66.08, color="grey", linestyle="--", linewidth=0.8)
        ax.text(0.99, 0.635, "paper SACHER 66.08 % (10M steps)", color="grey", fontsize=7,
                ha="right", transform=ax.transAxes)
        ax.set_xlabel("env steps")
        ax.set_title(f"evaluation {name}")
        ax.set_ylim(0, 100)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("% of the 100 fixed tasks")
    axes[0].legend(fontsize=8, loc="upper left")
    fig.suptitle(args.title, fontsize=10)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out + ".png", dpi=110)
    if args.svg:
        fig.savefig(args.out + ".svg")
    table = "\n".join(lines) + "\n"
    with open(args.table or args.out + ".md", "w") as f:
        f.write(table)
    print(table, end="")


if __name__ == "__main__":
    main()
