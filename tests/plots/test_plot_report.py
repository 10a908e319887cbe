#!/usr/bin/env python3
"""Tests of scripts/plot_report.py: aggregation, CSV reading and the figures it writes.

    python3 tests/plots/test_plot_report.py      (exit code 0 when every test passes)
"""

import csv
import io
import math
import os
import subprocess
import sys
import tempfile
import unittest
from contextlib import redirect_stderr

DEBIAN_PYTHON = "/usr/bin/python3"
REEXEC_GUARD = "SACHER_PLOT_REPORT_REEXEC"

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt
except ImportError as import_error:
    # Debian's numpy/matplotlib belong to Debian's interpreter; another python3 may come first.
    here = os.path.realpath(sys.executable or "")
    if (os.environ.get(REEXEC_GUARD) is None and os.path.exists(DEBIAN_PYTHON)
            and os.path.realpath(DEBIAN_PYTHON) != here):
        os.environ[REEXEC_GUARD] = "1"
        os.execv(DEBIAN_PYTHON, [DEBIAN_PYTHON] + sys.argv)
    sys.exit(f"test_plot_report: {import_error}; needs python3-numpy and python3-matplotlib")

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "plot_report.py")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import plot_report  # noqa: E402

PROGRESS_HEADER = ["epoch", "env_steps", "updates", "wall_time_s", "train_success",
                   "eval_success", "eval_collision", "eval_clean_success", "eval_return",
                   "eval_final_distance", "eval_length", "critic_loss", "actor_loss", "alpha"]
EPOCHS = 10
SHORT_EPOCHS = 6  # sacher seed_2 stopped early


def known_success(algorithm, seed, epoch):
    """Eval success of the fake trials: a ramp, offset by seed, slower for sac."""
    slope = 0.08 if algorithm == "sacher" else 0.05
    return min(1.0, slope * epoch + 0.02 * seed)


def write_csv(path, header, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(header)
        writer.writerows(rows)


def write_progress(path, algorithm, seed, epochs):
    rows = []
    for epoch in range(1, epochs + 1):
        success = known_success(algorithm, seed, epoch)
        rows.append([epoch, epoch * 10000, epoch * 50, 12.5 * epoch, success * 0.9, success,
                     0.1, success - 0.05 if success > 0.05 else 0.0, -40.0 + epoch, 3.0 / epoch,
                     180, 1.0, -2.0, 0.1])
    write_csv(path, PROGRESS_HEADER, rows)


def write_paths(path, count):
    """count straight-ish paths from a start to a goal; path 3 collides, path 2 fails."""
    rows = []
    for index in range(count):
        start = np.array([1.0 + index, 2.0])
        goal = np.array([18.0 - index, 17.0])
        success = 0 if index == 2 else 1
        collision = 1 if index == 3 else 0
        for step in range(41):
            bend = np.array([0.0, 2 * math.sin(math.pi * step / 40)])
            point = start + (goal - start) * step / 40 + bend
            rows.append([index, step, point[0], point[1], 10 - 0.05 * step, 0.3, goal[0],
                         goal[1], 1.0, success, collision])
    write_csv(path, ["path", "step", "x", "y", "z", "psi", "goal_x", "goal_y", "goal_radius",
                     "success", "collision"], rows)


def make_run(root):
    """A fake run folder: sacher and sac x 3 seeds, an empty ddpg trial, paths, obstacles."""
    run = os.path.join(root, "fake_experiment")
    for algorithm in ("sacher", "sac"):
        for seed in range(3):
            epochs = SHORT_EPOCHS if (algorithm, seed) == ("sacher", 2) else EPOCHS
            write_progress(os.path.join(run, algorithm, f"seed_{seed}", "progress.csv"),
                           algorithm, seed, epochs)
    empty = os.path.join(run, "ddpg", "seed_0", "progress.csv")
    os.makedirs(os.path.dirname(empty))
    open(empty, "w").close()
    write_csv(os.path.join(run, "summary.csv"), ["algorithm", "final_success_mean"],
              [["sac", 0.5], ["sacher", 0.8]])
    write_paths(os.path.join(run, "paths.csv"), 4)
    write_csv(os.path.join(run, "obstacles.csv"), ["x", "y", "r"],
              [[x, y, 1.0] for x in (5, 10, 15) for y in (5, 10, 15)])
    write_csv(os.path.join(run, "arena.csv"), ["x_min", "x_max", "y_min", "y_max"],
              [[0, 20, 0, 20]])
    return run


def run_script(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True,
                          timeout=120)


class AggregateTest(unittest.TestCase):
    def test_hand_computed_mean_min_max(self):
        curves = [([1, 2, 3, 4], [0.0, 0.2, 0.4, 0.6]),
                  ([1, 2, 3], [0.3, 0.5, 0.1]),
                  ([3, 1, 2, 4, 5], [0.7, 0.6, 0.2, 0.9, 1.0])]
        epochs, mean, low, high = plot_report.aggregate(curves)
        np.testing.assert_array_equal(epochs, [1, 2, 3])
        np.testing.assert_allclose(mean, [0.3, 0.3, 0.4])
        np.testing.assert_allclose(low, [0.0, 0.2, 0.1])
        np.testing.assert_allclose(high, [0.6, 0.5, 0.7])

    def test_single_curve_is_its_own_mean(self):
        epochs, mean, low, high = plot_report.aggregate([([0, 1], [0.25, 0.75])])
        np.testing.assert_array_equal(epochs, [0, 1])
        for values in (mean, low, high):
            np.testing.assert_allclose(values, [0.25, 0.75])

    def test_no_common_epoch_gives_empty_arrays(self):
        epochs, mean, low, high = plot_report.aggregate([([1, 2], [0.1, 0.2]), ([3], [0.3])])
        self.assertEqual([len(a) for a in (epochs, mean, low, high)], [0, 0, 0, 0])

    def test_bad_input_raises(self):
        with self.assertRaises(ValueError):
            plot_report.aggregate([])
        with self.assertRaises(ValueError):
            plot_report.aggregate([([1, 2], [0.1])])


    def test_smoothing_is_a_trailing_mean_per_trial(self):
        np.testing.assert_allclose(plot_report.smooth([0.0, 0.3, 0.6, 0.3], 2),
                                   [0.0, 0.15, 0.45, 0.45])
        np.testing.assert_allclose(plot_report.smooth([0.2, 0.4], 1), [0.2, 0.4])
        runs = [(0, [1, 2, 3], [0.0, 0.4, 0.8]), (1, [1, 2], [0.2, 0.2])]
        epochs, mean, low, high = plot_report.smoothed_aggregate(runs, 2)
        np.testing.assert_array_equal(epochs, [1, 2])
        np.testing.assert_allclose(mean, [0.1, 0.2])
        np.testing.assert_allclose(low, [0.0, 0.2])
        np.testing.assert_allclose(high, [0.2, 0.2])


class ReadingTest(unittest.TestCase):
    def test_fake_run_curves_match_the_known_values(self):
        with tempfile.TemporaryDirectory() as root:
            run = make_run(root)
            with redirect_stderr(io.StringIO()) as stderr:
                curves = plot_report.load_curves(plot_report.find_trials(run), "eval_success")
            self.assertIn("ddpg", stderr.getvalue())
            self.assertEqual(sorted(curves), ["sac", "sacher"])
            self.assertEqual([seed for seed, _, _ in curves["sacher"]], [0, 1, 2])
            epochs, mean, low, high = plot_report.aggregate(
                [(e, v) for _, e, v in curves["sacher"]])
            np.testing.assert_array_equal(epochs, range(1, SHORT_EPOCHS + 1))
            # Hand-computed at epoch 5: seeds give 0.40, 0.42, 0.44.
            self.assertAlmostEqual(mean[4], 0.42)
            self.assertAlmostEqual(low[4], 0.40)
            self.assertAlmostEqual(high[4], 0.44)
            expected = [[known_success("sacher", s, e) for e in epochs] for s in range(3)]
            np.testing.assert_allclose(mean, np.mean(expected, axis=0))

    def test_half_written_row_and_repeated_epoch(self):
        with tempfile.TemporaryDirectory() as root:
            path = os.path.join(root, "progress.csv")
            with open(path, "w") as stream:
                stream.write("epoch,eval_success\n1,0.1\n2,0.2\n2,0.3\n3,\n4,0.")
                stream.write("5\n5\n")
            with redirect_stderr(io.StringIO()) as stderr:
                epochs, values = plot_report.read_curve(path, "eval_success")
            self.assertEqual(epochs, [1, 2, 4])
            self.assertEqual(values, [0.1, 0.3, 0.5])
            self.assertIn(":7: unreadable row", stderr.getvalue())

    def test_success_outside_unit_interval_is_an_error(self):
        with tempfile.TemporaryDirectory() as root:
            path = os.path.join(root, "algo", "seed_0", "progress.csv")
            write_csv(path, ["epoch", "eval_success"], [[1, 45.0]])
            with self.assertRaisesRegex(plot_report.ReportError, r"fraction in \[0, 1\]"):
                plot_report.load_curves(plot_report.find_trials(root), "eval_success")

    def test_order_and_colours(self):
        algorithms = ["zeta", "ddpg", "alpha", "sac", "sacher"]
        self.assertEqual(plot_report.display_order(algorithms, []),
                         ["sacher", "sac", "ddpg", "alpha", "zeta"])
        self.assertEqual(plot_report.display_order(algorithms, ["ddpg", "gone", "zeta"]),
                         ["ddpg", "zeta", "sacher", "sac", "alpha"])
        colours = plot_report.colour_map(algorithms)
        self.assertEqual(colours, plot_report.colour_map(list(reversed(algorithms))))
        self.assertEqual(colours["sacher"], plot_report.colour_map(["sacher"])["sacher"])
        self.assertEqual(len(set(colours.values())), len(algorithms))

    def test_paths_are_grouped_and_sorted(self):
        with tempfile.TemporaryDirectory() as root:
            path = os.path.join(root, "paths.csv")
            write_paths(path, 4)
            paths = plot_report.read_paths(path)
            self.assertEqual([p["id"] for p in paths], ["0", "1", "2", "3"])
            self.assertEqual([p["success"] for p in paths], [True, True, False, True])
            self.assertEqual([p["collision"] for p in paths], [False, False, False, True])
            self.assertEqual(len(paths[0]["x"]), 41)
            self.assertAlmostEqual(paths[1]["x"][0], 2.0)


class ScriptTest(unittest.TestCase):
    def test_writes_both_figures(self):
        with tempfile.TemporaryDirectory() as root:
            run = make_run(root)
            result = run_script(run)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("ddpg/seed_0/progress.csv: no eval_success rows", result.stderr)
            self.assertIn("trials differ in length", result.stderr)
            for name in ("success_rate.png", "success_rate.svg", "paths.png", "paths.svg"):
                path = os.path.join(run, name)
                self.assertTrue(os.path.isfile(path), name)
                self.assertGreater(os.path.getsize(path), 1000, name)
                self.assertIn(path, result.stdout)
            image = plt.imread(os.path.join(run, "success_rate.png"))
            self.assertGreater(image.shape[0], 300)
            self.assertGreater(image.shape[1], 600)
            with open(os.path.join(run, "success_rate.svg")) as stream:
                svg = stream.read()
            for text in ("SACHER (3 seeds)", "SAC (3 seeds)", "fake_experiment", "Epoch",
                         "Evaluation rate on the fixed tasks (%)", "Clean success (no collision)",
                         "Success (collisions allowed)", "line: mean over seeds; band: min-max"):
                self.assertIn(text, svg)
            self.assertNotIn("DDPG", svg)
            # summary.csv lists sac before sacher: the legend follows it.
            self.assertLess(svg.index("SAC (3 seeds)"), svg.index("SACHER (3 seeds)"))
            with open(os.path.join(run, "paths.svg")) as stream:
                svg = stream.read()
            for text in ("Path 0: success", "Path 2: no success", "Path 3: success, collision",
                         "landing area", "obstacle", "start"):
                self.assertIn(text, svg)

    def test_reference_lines_and_profile(self):
        with tempfile.TemporaryDirectory() as root:
            run = make_run(root)
            write_csv(os.path.join(run, "reference.csv"),
                      ["controller", "tasks", "episodes", "success", "collision", "clean_success",
                       "clean_success_ci_lo", "clean_success_ci_hi", "clean_success_unforced"],
                      [["pursuit", "test", 1000, 0.97, 0.66, 0.33, 0.3, 0.36, 0.36],
                       ["pursuit", "fixed", "", 0.96, 0.65, 0.31, "", "", ""],
                       ["random", "fixed", "", 0.05, 0.4, 0.03, "", "", ""]])
            write_csv(os.path.join(run, "profile.csv"), ["algorithm", "tau", "share", "ci_lo", "ci_hi"],
                      [["sacher", t / 10, 1.0 if t < 8 else 0.5, 0.5, 1.0] for t in range(11)]
                      + [["sac", t / 10, 1.0 if t < 2 else 0.0, 0.0, 1.0] for t in range(11)])
            result = run_script(run)
            self.assertEqual(result.returncode, 0, result.stderr)
            with open(os.path.join(run, "success_rate.svg")) as stream:
                svg = stream.read()
            self.assertIn("pursuit (no learning)", svg)
            self.assertIn("random (no learning)", svg)
            with open(os.path.join(run, "profile.svg")) as stream:
                svg = stream.read()
            for text in ("Performance profile", "SACHER", "SAC", "Held-out clean success threshold"):
                self.assertIn(text, svg)
            # compare's form: the profile alone.
            out = os.path.join(root, "cmp")
            result = run_script("--profile", os.path.join(run, "profile.csv"), "--out-dir", out)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertTrue(os.path.isfile(os.path.join(out, "profile.png")))

    def test_only_and_out_dir(self):
        with tempfile.TemporaryDirectory() as root:
            run = make_run(root)
            out = os.path.join(root, "figures")
            result = run_script(run, "--only", "paths", "--out-dir", out)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertEqual(sorted(os.listdir(out)), ["paths.png", "paths.svg"])
            result = run_script(run, "--only", "success", "--out-dir", out, "--train-success",
                                "--smooth", "3")
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertEqual(sorted(os.listdir(out)),
                             ["paths.png", "paths.svg", "success_rate.png", "success_rate.svg"])
            self.assertFalse(os.path.exists(os.path.join(run, "success_rate.png")))
            with open(os.path.join(out, "success_rate.svg")) as stream:
                svg = stream.read()
            self.assertIn("moving average over 3 epochs", svg)
            self.assertIn("training episodes (mean)", svg)
            result = run_script(run, "--smooth", "0")
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("--smooth must be at least 1", result.stderr)

    def test_same_csvs_give_the_same_svg(self):
        with tempfile.TemporaryDirectory() as root:
            run = make_run(root)
            contents = []
            for out in ("a", "b"):
                result = run_script(run, "--out-dir", os.path.join(root, out))
                self.assertEqual(result.returncode, 0, result.stderr)
                with open(os.path.join(root, out, "success_rate.svg")) as stream:
                    contents.append(stream.read())
            self.assertEqual(contents[0], contents[1])

    def test_folder_without_progress_fails_with_message(self):
        with tempfile.TemporaryDirectory() as root:
            os.makedirs(os.path.join(root, "sacher", "seed_0"))
            write_paths(os.path.join(root, "paths.csv"), 4)
            result = run_script(root)
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("no <algorithm>/seed_<k>/progress.csv found", result.stderr)
            self.assertNotIn("Traceback", result.stderr)
            self.assertFalse(os.path.exists(os.path.join(root, "paths.png")))

    def test_all_trials_empty_fails(self):
        with tempfile.TemporaryDirectory() as root:
            os.makedirs(os.path.join(root, "sac", "seed_0"))
            open(os.path.join(root, "sac", "seed_0", "progress.csv"), "w").close()
            result = run_script(root)
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("every progress.csv is empty", result.stderr)

    def test_missing_folder_and_bad_paths_fail(self):
        with tempfile.TemporaryDirectory() as root:
            result = run_script(os.path.join(root, "nope"))
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("no such folder", result.stderr)
            run = make_run(root)
            write_csv(os.path.join(run, "paths.csv"), ["path", "step", "x"], [[0, 0, 1.0]])
            result = run_script(run, "--only", "paths")
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("paths.csv: missing column(s) y, goal_x", result.stderr)
            os.remove(os.path.join(run, "paths.csv"))
            result = run_script(run, "--only", "paths")
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("no paths.csv", result.stderr)


if __name__ == "__main__":
    unittest.main()
