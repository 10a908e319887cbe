#!/usr/bin/env python3
"""Draw the report figures of a sacher run folder from its CSV files.

    python3 scripts/plot_report.py runs/<experiment> [--only success|paths] [--out-dir DIR]

    python3 scripts/plot_report.py --profile profile.csv --out-dir DIR

Reads <run_dir>/<algorithm>/seed_<k>/progress.csv (and, when present, summary.csv,
reference.csv, profile.csv, paths.csv, obstacles.csv, arena.csv) and writes:
  success_rate.png/.svg  evaluation clean success and success vs epoch: mean over seeds,
                         min-max band, the reference controllers as grey lines (with
                         --headline success: success alone; --headline return: the mean
                         evaluation return, for envs ranked by return)
  paths.png/.svg         rollouts of the best policy: path, start, landing area, obstacles
  profile.png/.svg       performance profile of held-out clean success, bootstrap band
Needs only Debian's python3-numpy and python3-matplotlib (Agg backend) and the csv module.
"""

import argparse
import csv
import math
import os
import re
import sys

from debian_python import reexec_or_exit

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import patches
    from matplotlib import ticker
    from matplotlib import pyplot as plt
except ImportError as import_error:
    if __name__ == "__main__":
        reexec_or_exit("plot_report", import_error)
    raise

# Fixed colours so an algorithm looks the same in every figure and every run.
KNOWN_ALGORITHMS = ("sacher", "sac", "ddpg")
KNOWN_COLOURS = {"sacher": "#1f77b4", "sac": "#ff7f0e", "ddpg": "#2ca02c"}
OTHER_COLOURS = ("#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf")
DISPLAY_NAMES = {"sacher": "SACHER", "sac": "SAC", "ddpg": "DDPG", "ddpg_her": "DDPG+HER",
                 "td3": "TD3"}

PROGRESS_COLUMNS = ("epoch", "eval_success")
PATH_COLUMNS = ("path", "step", "x", "y", "goal_x", "goal_y", "goal_radius", "success",
                "collision")

PAPER_STYLE = {
    "font.family": "serif",
    "font.size": 9,
    "axes.titlesize": 10,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "axes.linewidth": 0.8,
    "lines.linewidth": 1.4,
    "savefig.dpi": 200,
    "svg.hashsalt": "sacher",  # stable element ids: the same CSVs give the same SVG
    "svg.fonttype": "none",  # text stays text in the SVG, editable in a paper's figure
}


class ReportError(Exception):
    """A problem with the run folder's contents, reported to the user without a traceback."""


def warn(message):
    print(f"plot_report: warning: {message}", file=sys.stderr)


# ----------------------------------------------------------------------------- reading


def read_rows(path):
    """Rows of a CSV file as dicts (header line first); [] for an empty file."""
    with open(path, newline="") as stream:
        return list(csv.DictReader(stream))


def require_columns(path, rows, columns):
    if not rows:
        return
    missing = [c for c in columns if c not in rows[0]]
    if missing:
        raise ReportError(f"{path}: missing column(s) {', '.join(missing)}")


def parse_float(text):
    """A number from a CSV cell; an empty cell is NaN (no value that epoch)."""
    if text is None:
        raise ValueError("missing cell")
    text = text.strip()
    return math.nan if text == "" else float(text)


def parse_flag(path, line, text):
    value = (text or "").strip().lower()
    if value in ("1", "true", "yes"):
        return True
    if value in ("0", "false", "no", ""):
        return False
    try:
        return float(value) != 0.0
    except ValueError:
        raise ReportError(f"{path}:{line}: not a 0/1 flag: {text!r}") from None


def read_curve(path, column):
    """(epochs, values) of one progress.csv column; unreadable rows are skipped with a warning.

    A trial that crashed may leave a half-written last line, so a bad row is not fatal here.
    Rows whose value is empty or NaN are left out, as are earlier copies of a repeated epoch
    (a resumed trial may write an epoch again: the last row wins).
    """
    rows = read_rows(path)
    require_columns(path, rows, ("epoch", column))
    by_epoch = {}
    for line, row in enumerate(rows, start=2):
        try:
            epoch = parse_float(row["epoch"])
            value = parse_float(row[column])
        except ValueError:
            warn(f"{path}:{line}: unreadable row skipped")
            continue
        if math.isnan(epoch) or math.isnan(value):
            continue
        by_epoch[int(epoch)] = value
    epochs = sorted(by_epoch)
    return epochs, [by_epoch[e] for e in epochs]


def find_trials(run_dir):
    """{algorithm: [(seed, progress.csv path), ...]} for every <algorithm>/seed_<k>/progress.csv."""
    trials = {}
    for algorithm in sorted(os.listdir(run_dir)):
        algorithm_dir = os.path.join(run_dir, algorithm)
        if not os.path.isdir(algorithm_dir):
            continue
        for name in os.listdir(algorithm_dir):
            match = re.fullmatch(r"seed_(\d+)", name)
            progress = os.path.join(algorithm_dir, name, "progress.csv")
            if match and os.path.isfile(progress):
                trials.setdefault(algorithm, []).append((int(match.group(1)), progress))
    for seeds in trials.values():
        seeds.sort()
    return trials


def summary_order(run_dir):
    """Algorithms in the order summary.csv lists them; [] when there is no usable summary."""
    path = os.path.join(run_dir, "summary.csv")
    if not os.path.isfile(path):
        return []
    rows = read_rows(path)
    if rows and "algorithm" not in rows[0]:
        warn(f"{path}: no 'algorithm' column, default order used")
        return []
    order = []
    for row in rows:
        name = (row["algorithm"] or "").strip()
        if name and name not in order:
            order.append(name)
    return order


def display_order(algorithms, preferred):
    """The preferred (summary) order first, then sacher, sac, ddpg, then the rest by name."""
    def default_key(name):
        lower = name.lower()
        rank = KNOWN_ALGORITHMS.index(lower) if lower in KNOWN_ALGORITHMS else len(KNOWN_ALGORITHMS)
        return rank, lower

    listed = [a for a in preferred if a in algorithms]
    rest = sorted((a for a in algorithms if a not in listed), key=default_key)
    return listed + rest


def colour_map(algorithms):
    """A colour per algorithm: fixed ones for sacher/sac/ddpg, the others by sorted name."""
    colours = {}
    others = sorted((a for a in algorithms if a.lower() not in KNOWN_COLOURS), key=str.lower)
    for algorithm in algorithms:
        if algorithm.lower() in KNOWN_COLOURS:
            colours[algorithm] = KNOWN_COLOURS[algorithm.lower()]
    for index, algorithm in enumerate(others):
        colours[algorithm] = OTHER_COLOURS[index % len(OTHER_COLOURS)]
    return colours


def display_name(algorithm):
    return DISPLAY_NAMES.get(algorithm.lower(), algorithm)


# ----------------------------------------------------------------------------- aggregation


def aggregate(curves):
    """Mean, min and max over trials at the epochs every trial has.

    curves: list of (epochs, values) pairs, one per trial, epochs integers (any order).
    Returns (epochs, mean, min, max) as 1-D numpy arrays of equal length, sorted by epoch;
    all four are empty when the trials share no epoch.
    """
    if not curves:
        raise ValueError("aggregate needs at least one curve")
    tables = []
    for epochs, values in curves:
        if len(epochs) != len(values):
            raise ValueError(f"curve has {len(epochs)} epochs but {len(values)} values")
        tables.append(dict(zip((int(e) for e in epochs), (float(v) for v in values))))
    common = sorted(set.intersection(*(set(t) for t in tables)))
    stacked = np.array([[t[e] for e in common] for t in tables], dtype=float).reshape(
        len(tables), len(common))
    return (np.array(common, dtype=int), stacked.mean(axis=0), stacked.min(axis=0),
            stacked.max(axis=0))


def load_curves(trials, column):
    """{algorithm: [(seed, epochs, values)]} of the trials with data; empty trials are warned of."""
    curves = {}
    for algorithm, seeds in trials.items():
        for seed, path in seeds:
            epochs, values = read_curve(path, column)
            if not epochs:
                warn(f"{path}: no {column} rows, trial left out")
                continue
            bad = [v for v in values if not 0.0 <= v <= 1.0]
            if column == "eval_return":  # a return, any finite number
                bad = [v for v in values if not math.isfinite(v)]
            if bad and column == "eval_return":
                raise ReportError(f"{path}: {column} must be finite, found {bad[0]}")
            if bad:
                raise ReportError(f"{path}: {column} must be a fraction in [0, 1], found {bad[0]}")
            curves.setdefault(algorithm, []).append((seed, epochs, values))
    return curves


# ----------------------------------------------------------------------------- Fig. 2


def save_figure(figure, out_dir, stem):
    written = []
    for extension in ("png", "svg"):
        path = os.path.join(out_dir, f"{stem}.{extension}")
        # No creation date in the SVG, so redrawing the same CSVs gives the same file.
        metadata = {"Date": None} if extension == "svg" else None
        figure.savefig(path, bbox_inches="tight", metadata=metadata)
        written.append(path)
    plt.close(figure)
    return written


def smooth(values, window):
    """Trailing moving average over the last `window` points (fewer at the start); 1 = as is."""
    values = np.asarray(values, dtype=float)
    if window <= 1 or len(values) == 0:
        return values
    sums = np.cumsum(np.concatenate(([0.0], values)))
    ends = np.arange(1, len(values) + 1)
    starts = np.maximum(ends - window, 0)
    return (sums[ends] - sums[starts]) / (ends - starts)


def smoothed_aggregate(runs, window):
    """aggregate() of the trials' curves, each first smoothed over its own epochs."""
    return aggregate([(epochs, smooth(values, window)) for _, epochs, values in runs])


def read_references(tables):
    """{metric column: [(controller, value)]} from reference.csv's fixed-task rows; {} when absent."""
    path = os.path.join(tables, "reference.csv") if tables else ""
    if not path or not os.path.isfile(path):
        return {}
    rows = read_rows(path)
    require_columns(path, rows, ("controller", "tasks", "success", "clean_success"))
    lines = {"eval_success": [], "eval_clean_success": [], "eval_return": []}
    for line, row in enumerate(rows, start=2):
        if row["tasks"].strip() != "fixed":
            continue
        try:
            lines["eval_success"].append((row["controller"], parse_float(row["success"])))
            lines["eval_clean_success"].append((row["controller"], parse_float(row["clean_success"])))
            if "mean_return" in row:  # reference.csv files of earlier builds lack it
                lines["eval_return"].append((row["controller"], parse_float(row["mean_return"])))
        except ValueError:
            raise ReportError(f"{path}:{line}: not a number") from None
    return lines


REFERENCE_STYLES = ("dotted", "dashed", "dashdot", (0, (5, 1, 1, 1)))


def draw_panel(axes, trials, curves, order, colours, column, with_train, window, references):
    """One panel of Fig. 2: per algorithm the mean over seeds with a min-max band, and the
    reference controllers (no learning) as grey horizontal lines. Returns the epochs shown.
    Rates are drawn in percent; the return column as it is."""
    shown = []
    scale = 1.0 if column == "eval_return" else 100.0
    for algorithm in order:
        if algorithm not in curves:
            continue
        runs = curves[algorithm]
        epochs, mean, low, high = smoothed_aggregate(runs, window)
        if len(epochs) == 0:
            warn(f"{algorithm}: its trials share no epoch, left out")
            continue
        longest = max(len(e) for _, e, _ in runs)
        if len(epochs) < longest:
            warn(f"{algorithm}: trials differ in length, curve shows the {len(epochs)} "
                 f"epoch(s) all {len(runs)} trials have")
        shown += [epochs[0], epochs[-1]]
        colour = colours[algorithm]
        seeds = len(runs)
        label = f"{display_name(algorithm)} ({seeds} seed{'s' if seeds != 1 else ''})"
        marker = "o" if len(epochs) == 1 else None
        width = 1.0 if len(epochs) > 200 else 1.4  # long noisy curves read better thin
        axes.fill_between(epochs, scale * low, scale * high, color=colour, alpha=0.22, lw=0)
        axes.plot(epochs, scale * mean, color=colour, lw=width, label=label, marker=marker)
        if with_train and column == "eval_success":
            train = load_curves({algorithm: trials[algorithm]}, "train_success")
            if train:
                t_epochs, t_mean, _, _ = smoothed_aggregate(train[algorithm], window)
                axes.plot(t_epochs, 100 * t_mean, color=colour, lw=0.7, ls="--")
    for index, (name, value) in enumerate(references.get(column, [])):
        if math.isnan(value):
            continue
        axes.axhline(scale * value, color="0.45", lw=0.9,
                     ls=REFERENCE_STYLES[index % len(REFERENCE_STYLES)],
                     label=f"{name} (no learning)")
    if column != "eval_return":
        axes.set_ylim(0, 100)
    axes.grid(True, color="0.88", lw=0.5)
    axes.set_axisbelow(True)
    for side in ("top", "right"):
        axes.spines[side].set_visible(False)
    return shown


def plot_success(run_dir, out_dir, title, with_train, window, tables=None,
                 headline="clean_success"):
    """Fig. 2: clean success (the headline) and success with collisions allowed vs epoch; for
    an env ranked by success, success alone; ranked by return, the evaluation return."""
    trials = find_trials(run_dir)
    if not trials:
        raise ReportError(f"{run_dir}: no <algorithm>/seed_<k>/progress.csv found; "
                          "is this a sacher run folder?")
    curves = load_curves(trials, "eval_success")
    if not curves:
        raise ReportError(f"{run_dir}: every progress.csv is empty, nothing to plot")
    clean = load_curves(trials, "eval_clean_success")
    order = display_order(list(curves), summary_order(tables or run_dir))
    colours = colour_map(order)
    references = read_references(tables or run_dir)
    if headline == "return":
        returns = load_curves(trials, "eval_return")
        panels = [("eval_return", returns, "Mean evaluation return")]
    elif headline == "success":
        panels = [("eval_success", curves, "Success")]
    else:
        panels = ([("eval_clean_success", clean, "Clean success (no collision)")] if clean else [])
        panels.append(("eval_success", curves, "Success (collisions allowed)"))

    with plt.rc_context(PAPER_STYLE):
        figure, axes_list = plt.subplots(1, len(panels), figsize=(6.0 * len(panels), 3.8), squeeze=False)
        shown = []
        for axes, (column, panel_curves, panel_title) in zip(axes_list[0], panels):
            shown += draw_panel(axes, trials, panel_curves, order, colours, column, with_train,
                                window, references)
            axes.set_title(panel_title)
            axes.set_xlabel("Epoch")
            axes.xaxis.set_major_locator(ticker.MaxNLocator(integer=True))
        axes_list[0][0].set_ylabel("Mean return on the fixed episodes" if headline == "return"
                                   else "Evaluation rate on the fixed tasks (%)")
        first, last = min(shown), max(shown)
        if first == last:
            first, last = first - 1, last + 1
        for axes in axes_list[0]:
            axes.set_xlim(first, last)
        handles, _ = axes_list[0][-1].get_legend_handles_labels()
        if with_train:
            handles.append(plt.Line2D([], [], color="0.4", lw=0.7, ls="--",
                                      label="training episodes (mean)"))
        handles.append(patches.Patch(fc="0.5", alpha=0.22, lw=0,
                                     label="line: mean over seeds; band: min-max"))
        figure.suptitle(title if window <= 1 else f"{title} (moving average over {window} epochs)")
        # The legend goes below the panels: inside, it hid the curves that rise to the top.
        columns = min(len(handles), 4)
        legend_height = 0.25 * math.ceil(len(handles) / columns) / figure.get_figheight()
        figure.tight_layout(rect=(0, legend_height, 1, 1))
        figure.legend(handles=handles, loc="lower center", ncol=columns, frameon=False,
                      bbox_to_anchor=(0.5, 0.0))
        return save_figure(figure, out_dir, "success_rate")


def plot_profile(profile_csv, out_dir, headline="clean_success"):
    """Performance profile: per algorithm the share of runs whose held-out clean success
    (success, mean return: the headline) exceeds tau, with its bootstrap band (profile.csv of
    `sacher report` / `compare`)."""
    rows = read_rows(profile_csv)
    require_columns(profile_csv, rows, ("algorithm", "tau", "share", "ci_lo", "ci_hi"))
    if not rows:
        return []
    series = {}
    for line, row in enumerate(rows, start=2):
        try:
            values = [parse_float(row[c]) for c in ("tau", "share", "ci_lo", "ci_hi")]
        except ValueError:
            raise ReportError(f"{profile_csv}:{line}: not a number") from None
        series.setdefault(row["algorithm"], []).append(values)
    order = display_order(list(series), [])
    colours = colour_map(order)
    with plt.rc_context(PAPER_STYLE):
        figure, axes = plt.subplots(figsize=(6.0, 3.8))
        for algorithm in order:
            tau, share, low, high = (np.array(v) for v in zip(*series[algorithm]))
            colour = colours[algorithm]
            scale = 1.0 if headline == "return" else 100.0
            axes.fill_between(scale * tau, low, high, step="post", color=colour, alpha=0.2, lw=0)
            axes.step(scale * tau, share, where="post", color=colour, label=display_name(algorithm))
        if headline == "return":
            axes.set_xlabel("Held-out mean return threshold tau")
        else:
            axes.set_xlabel(f"Held-out {headline.replace('_', ' ')} threshold tau (%)")
            axes.set_xlim(0, 100)
        axes.set_ylim(0, 1.02)
        axes.set_title("Performance profile")
        axes.grid(True, color="0.88", lw=0.5)
        axes.legend(loc="best", frameon=True, framealpha=0.9, edgecolor="0.8")
        for side in ("top", "right"):
            axes.spines[side].set_visible(False)
        return save_figure(figure, out_dir, "profile")


# ----------------------------------------------------------------------------- Fig. 3


def read_numbers(path, columns):
    """Rows of a CSV file as lists of floats in the given column order; errors name the line."""
    rows = read_rows(path)
    require_columns(path, rows, columns)
    numbers = []
    for line, row in enumerate(rows, start=2):
        try:
            numbers.append([float(row[c]) for c in columns])
        except (TypeError, ValueError):
            message = f"{path}:{line}: not a number in columns {', '.join(columns)}"
            raise ReportError(message) from None
    return numbers


def read_paths(path):
    """Paths in file order: dicts with id, x and y (numpy, by step), goal, radius, steps,
    success and collision."""
    rows = read_rows(path)
    require_columns(path, rows, PATH_COLUMNS)
    paths = {}
    for line, row in enumerate(rows, start=2):
        key = row["path"].strip()
        try:
            step, x, y, gx, gy, radius = (float(row[c]) for c in
                                          ("step", "x", "y", "goal_x", "goal_y", "goal_radius"))
        except (TypeError, ValueError):
            raise ReportError(f"{path}:{line}: not a number in step/x/y/goal columns") from None
        entry = paths.setdefault(key, {"id": key, "points": [], "goal": (gx, gy),
                                       "radius": radius, "success": False, "collision": False})
        entry["points"].append((step, x, y))
        # A flag set on any row counts for the whole path (per-step or per-path columns both work).
        entry["success"] |= parse_flag(path, line, row["success"])
        entry["collision"] |= parse_flag(path, line, row["collision"])
    result = []
    for entry in paths.values():
        points = sorted(entry.pop("points"))
        entry["x"] = np.array([p[1] for p in points])
        entry["y"] = np.array([p[2] for p in points])
        entry["steps"] = int(points[-1][0] - points[0][0])
        result.append(entry)
    return result


def read_arena(path):
    rows = read_numbers(path, ("x_min", "x_max", "y_min", "y_max"))
    if len(rows) != 1:
        raise ReportError(f"{path}: expected one row, found {len(rows)}")
    x_min, x_max, y_min, y_max = rows[0]
    if not (x_min < x_max and y_min < y_max):
        raise ReportError(f"{path}: need x_min < x_max and y_min < y_max")
    return x_min, x_max, y_min, y_max


def common_limits(paths, obstacles, arena):
    """Axis limits, shared by all panels, holding the arena (or the obstacles), every path and
    every landing area."""
    xs, ys = [], []
    for entry in paths:
        (gx, gy), radius = entry["goal"], entry["radius"]
        xs += list(entry["x"]) + [gx - radius, gx + radius]
        ys += list(entry["y"]) + [gy - radius, gy + radius]
    if arena:
        xs += arena[:2]
        ys += arena[2:]
    for x, y, r in obstacles:
        xs += [x - r, x + r]
        ys += [y - r, y + r]
    margin = 0.04 * max(max(xs) - min(xs), max(ys) - min(ys), 1.0)
    return (min(xs) - margin, max(xs) + margin), (min(ys) - margin, max(ys) + margin)


def panel_title(entry):
    outcome = "success" if entry["success"] else "no success"
    if entry["collision"]:
        outcome += ", collision"
    return f"Path {entry['id']}: {outcome} ({entry['steps']} steps)"


def plot_paths(run_dir, out_dir, max_paths):
    path_file = os.path.join(run_dir, "paths.csv")
    paths = read_paths(path_file)
    if not paths:
        raise ReportError(f"{path_file}: no rows, nothing to plot")
    if len(paths) > max_paths:
        warn(f"{path_file}: {len(paths)} paths, drawing the first {max_paths}")
        paths = paths[:max_paths]
    obstacle_file = os.path.join(run_dir, "obstacles.csv")
    obstacles = read_numbers(obstacle_file, ("x", "y", "r")) if os.path.isfile(obstacle_file) \
        else []
    # A random layout names each path's own obstacles (column "path"); else one map for all.
    per_path = {}
    if os.path.isfile(obstacle_file) and "path" in (read_rows(obstacle_file) or [{}])[0]:
        for row, circle in zip(read_rows(obstacle_file), obstacles):
            per_path.setdefault(row["path"].strip(), []).append(circle)
    arena_file = os.path.join(run_dir, "arena.csv")
    arena = read_arena(arena_file) if os.path.isfile(arena_file) else None

    count = len(paths)
    columns = count if count <= 2 else 2 if count <= 4 else math.ceil(math.sqrt(count))
    rows = math.ceil(count / columns)
    with plt.rc_context(PAPER_STYLE):
        figure, grid = plt.subplots(rows, columns, figsize=(3.1 * columns, 3.3 * rows + 0.3),
                                    sharex=True, sharey=True, squeeze=False)
        x_limits, y_limits = common_limits(paths, obstacles, arena)
        for index, axes in enumerate(grid.flat):
            if index >= count:
                axes.set_visible(False)
                continue
            entry = paths[index]
            if arena:
                x_min, x_max, y_min, y_max = arena
                axes.add_patch(patches.Rectangle((x_min, y_min), x_max - x_min, y_max - y_min,
                                                 fill=False, ec="0.3", lw=0.8, zorder=1))
            for x, y, r in (per_path.get(entry["id"], []) if per_path else obstacles):
                axes.add_patch(patches.Circle((x, y), r, fc="#d62728", ec="#8b0000", lw=0.6,
                                              zorder=2))
            gx, gy = entry["goal"]
            radius = entry["radius"]
            axes.add_patch(patches.Rectangle((gx - radius, gy - radius), 2 * radius, 2 * radius,
                                             fc="#ffd700", ec="#b8860b", lw=0.6, zorder=3))
            axes.add_patch(patches.Circle((gx, gy), radius, fill=False, ec="#8b6508", lw=0.8,
                                          ls="--", zorder=4))
            axes.plot(entry["x"], entry["y"], color="#1f3fbf", lw=1.4, zorder=5)
            axes.plot(entry["x"][0], entry["y"][0], "o", ms=7, mfc="#2ca02c", mec="#145214",
                      zorder=6)
            axes.set_xlim(*x_limits)
            axes.set_ylim(*y_limits)
            axes.set_aspect("equal", adjustable="box")
            axes.xaxis.set_major_locator(ticker.MaxNLocator(5))
            axes.yaxis.set_major_locator(ticker.MaxNLocator(5))
            # Shared axes: tick labels only on the outer panels.
            axes.tick_params(labelleft=index % columns == 0,
                             labelbottom=index + columns >= count)
            axes.set_title(panel_title(entry))
            if index % columns == 0:
                axes.set_ylabel("y (m)")
            if index + columns >= count:  # lowest panel of its column
                axes.set_xlabel("x (m)")
        handles = [
            plt.Line2D([], [], color="#1f3fbf", lw=1.4, label="path"),
            plt.Line2D([], [], ls="", marker="o", ms=7, mfc="#2ca02c", mec="#145214",
                       label="start"),
            patches.Patch(fc="#ffd700", ec="#b8860b", label="landing area"),
        ]
        if obstacles:
            handles.append(patches.Patch(fc="#d62728", ec="#8b0000", label="obstacle"))
        if arena:
            handles.append(patches.Patch(fill=False, ec="0.3", label="arena"))
        legend_height = 0.35 / figure.get_figheight()  # about a third of an inch
        figure.tight_layout(rect=(0, legend_height, 1, 1), h_pad=1.2)
        figure.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False,
                      bbox_to_anchor=(0.5, 0.0))
        return save_figure(figure, out_dir, "paths")


# ----------------------------------------------------------------------------- command line


def parse_args(argv):
    parser = argparse.ArgumentParser(description="Draw Fig. 2 (success rate) and Fig. 3 (paths) "
                                     "of a sacher run folder from its CSV files.")
    parser.add_argument("run_dir", nargs="?",
                        help="run folder: <run_dir>/<algorithm>/seed_<k>/progress.csv")
    parser.add_argument("--profile", metavar="CSV",
                        help="draw profile.png/.svg from this profile.csv (default: the tables' "
                        "profile.csv, when present)")
    parser.add_argument("--only", choices=("success", "paths"), help="draw one figure only")
    parser.add_argument("--out-dir", help="where the figures go (default: the run folder)")
    parser.add_argument("--train-success", action="store_true",
                        help="add a thin dashed mean curve of the training-episode success")
    parser.add_argument("--smooth", type=int, default=1, metavar="EPOCHS",
                        help="trailing moving average of each trial's curve before the mean and "
                        "band are taken (default 1: raw values)")
    parser.add_argument("--max-paths", type=int, default=9, help="most path panels (default 9)")
    parser.add_argument("--headline", choices=("clean_success", "success", "return"),
                        default="clean_success",
                        help="the figure the env ranks by (sacher report passes the env's)")
    return parser.parse_args(argv)


def draw_run(args):
    """Fig. 2, Fig. 3 and the profile of a run folder; the files written."""
    run_dir = os.path.abspath(args.run_dir)
    out_dir = os.path.abspath(args.out_dir) if args.out_dir else run_dir
    if not os.path.isdir(run_dir):
        raise ReportError(f"{run_dir}: no such folder")
    if args.smooth < 1:
        raise ReportError("--smooth must be at least 1")
    if args.max_paths < 1:
        raise ReportError("--max-paths must be at least 1")
    os.makedirs(out_dir, exist_ok=True)
    # The report's tables sit beside its figures (`sacher report --out DIR`), else in the
    # run folder.
    tables = out_dir if os.path.isfile(os.path.join(out_dir, "summary.csv")) else run_dir
    written = []
    if args.only in (None, "success"):
        title = os.path.basename(run_dir.rstrip(os.sep))
        written += plot_success(run_dir, out_dir, title, args.train_success, args.smooth,
                                tables, args.headline)
    if args.only == "paths" or (args.only is None
                                and os.path.isfile(os.path.join(tables, "paths.csv"))):
        if not os.path.isfile(os.path.join(tables, "paths.csv")):
            raise ReportError(f"{tables}: no paths.csv")
        written += plot_paths(tables, out_dir, args.max_paths)
    profile = args.profile or os.path.join(tables, "profile.csv")
    if args.only is None and os.path.isfile(profile):
        written += plot_profile(profile, out_dir, args.headline)
    return written


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    if args.run_dir is None and not (args.profile and args.out_dir):
        print("plot_report: error: give a run folder, or --profile CSV --out-dir DIR", file=sys.stderr)
        return 2
    try:
        if args.run_dir is None:  # only the performance profile (`sacher compare`)
            os.makedirs(args.out_dir, exist_ok=True)
            written = plot_profile(args.profile, args.out_dir, args.headline)
        else:
            written = draw_run(args)
    except (ReportError, OSError, csv.Error) as error:
        print(f"plot_report: error: {error}", file=sys.stderr)
        return 1
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
