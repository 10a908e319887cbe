#!/usr/bin/env python3
"""Tests of scripts/study.py (the study table and figure `sacher compare` draws): milestones,
final means over seeds and the figure, on progress files made here with known numbers.

    python3 tests/plots/test_study.py      (exit code 0 when every test passes)
"""

import csv
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "study.py")
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
COLUMNS = ["epoch", "env_steps", "updates", "wall_time_s", "eval_success", "eval_collision",
           "eval_clean_success"]


def write_trial(folder, success, clean, collision, steps_per_epoch=1000, seconds_per_epoch=6):
    os.makedirs(folder)
    with open(os.path.join(folder, "progress.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for i, (s, c, k) in enumerate(zip(success, clean, collision)):
            w.writerow([i + 1, (i + 1) * steps_per_epoch, 0, (i + 1) * seconds_per_epoch, s, k, c])


class StudyTable(unittest.TestCase):
    def test_milestones_and_final_means(self):
        with tempfile.TemporaryDirectory() as tmp:
            # Seed a reaches 25 % at epoch 2, 50 % at 3, 66 % at 4, never 90 %; seed b later.
            a = os.path.join(tmp, "a")
            b = os.path.join(tmp, "b")
            write_trial(a, [0.1, 0.3, 0.5, 0.7, 0.8, 0.6, 0.7, 0.8, 0.8, 0.8],
                        [0.0] * 9 + [0.5], [0.2] * 10)
            write_trial(b, [0.0, 0.1, 0.2, 0.3, 0.6, 0.7, 0.7, 0.9, 0.9, 0.6],
                        [0.0] * 9 + [0.3], [0.4] * 10)
            out = os.path.join(tmp, "fig")
            result = subprocess.run([PYTHON, SCRIPT, "--out", out, f"two seeds={a},{b}", f"one={a}"],
                                    capture_output=True, text=True)
            self.assertEqual(result.returncode, 0, result.stderr)
            rows = [line for line in result.stdout.splitlines() if line.startswith("| two")]
            self.assertEqual(len(rows), 1)
            cells = [c.strip() for c in rows[0].strip("|").split("|")]
            self.assertEqual(cells[1], "2")
            self.assertEqual(cells[2], "3k (2-4k)")       # 25 %: epochs 2 and 4
            self.assertEqual(cells[3], "4k (3-5k)")       # 50 %
            self.assertEqual(cells[4], "5k (4-6k)")       # 66 %: epochs 4 and 6
            self.assertEqual(cells[5], "8k (8-8k), 1 of 2 not within 10k")
            self.assertEqual(cells[6], "not within 10k")   # clean success never reaches 80 %
            self.assertEqual(cells[7], "70.0 (60.0-80.0)")  # last 10 % = the last epoch
            self.assertEqual(cells[8], "40.0 (30.0-50.0)")
            self.assertEqual(cells[9], "30.0 (20.0-40.0)")
            self.assertEqual(cells[10], "10k")
            self.assertEqual(cells[11], "1.0")
            one = [line for line in result.stdout.splitlines() if line.startswith("| one")][0]
            self.assertIn("| not within 10k | not within 10k |", one)
            self.assertTrue(os.path.getsize(out + ".png") > 1000)
            with open(out + ".md") as f:
                self.assertEqual(f.read(), result.stdout)

    def test_clean_success_milestone(self):
        with tempfile.TemporaryDirectory() as tmp:
            c = os.path.join(tmp, "c")
            write_trial(c, [0.9] * 5, [0.5, 0.79, 0.8, 0.9, 0.7], [0.1] * 5)
            result = subprocess.run([PYTHON, SCRIPT, "--out", os.path.join(tmp, "fig"), f"clean={c}"],
                                    capture_output=True, text=True)
            self.assertEqual(result.returncode, 0, result.stderr)
            row = [line for line in result.stdout.splitlines() if line.startswith("| clean")][0]
            cells = [x.strip() for x in row.strip("|").split("|")]
            self.assertEqual(cells[5], "1k")  # 90 % success at epoch 1
            self.assertEqual(cells[6], "3k")  # 80 % clean first at epoch 3

    def test_epochs_cuts_every_trial(self):
        with tempfile.TemporaryDirectory() as tmp:
            d = os.path.join(tmp, "d")
            # 90 % success only from epoch 5 on: cut at 4 epochs it is not reached.
            write_trial(d, [0.3, 0.5, 0.6, 0.7, 0.9, 0.9], [0.2, 0.3, 0.4, 0.5, 0.85, 0.85],
                        [0.1] * 6)
            result = subprocess.run([PYTHON, SCRIPT, "--out", os.path.join(tmp, "fig"),
                                     "--epochs", "4", f"cut={d}"], capture_output=True, text=True)
            self.assertEqual(result.returncode, 0, result.stderr)
            row = [line for line in result.stdout.splitlines() if line.startswith("| cut")][0]
            cells = [x.strip() for x in row.strip("|").split("|")]
            self.assertEqual(cells[5], "not within 4k")
            self.assertEqual(cells[7], "70.0")   # the last of 4 epochs
            self.assertEqual(cells[10], "4k")
            bad = subprocess.run([PYTHON, SCRIPT, "--out", os.path.join(tmp, "fig"), "--epochs", "0",
                                  f"cut={d}"], capture_output=True, text=True)
            self.assertNotEqual(bad.returncode, 0)
            self.assertIn("--epochs 0", bad.stderr)

    def test_bad_arguments_are_named(self):
        with tempfile.TemporaryDirectory() as tmp:
            result = subprocess.run([PYTHON, SCRIPT, "--out", os.path.join(tmp, "x"),
                                     "label=" + os.path.join(tmp, "missing")],
                                    capture_output=True, text=True)
            self.assertNotEqual(result.returncode, 0)
            self.assertIn("progress.csv: no such file", result.stderr)
            result = subprocess.run([PYTHON, SCRIPT, "--out", os.path.join(tmp, "x"), "nolabel"],
                                    capture_output=True, text=True)
            self.assertIn("expected LABEL=TRIAL_DIR", result.stderr)


if __name__ == "__main__":
    unittest.main()
