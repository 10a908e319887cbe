#!/usr/bin/env python3
"""scripts/results.py's prose check on a made-up report folder and document."""

import argparse
import contextlib
import io
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import results  # noqa: E402

SUMMARY = "# demo\n\n| algorithm | clean % |\n|---|---|\n| a | 84.1 [83.4, 85.7] |\n| b | 31.75 |\n"


class ProseCheck(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        os.makedirs(os.path.join(self.tmp.name, "demo", "report"))
        with open(os.path.join(self.tmp.name, "demo", "report", "summary.md"), "w") as stream:
            stream.write(SUMMARY)
        with open(os.path.join(self.tmp.name, "demo", "report", "summary.csv"), "w") as stream:
            stream.write("algorithm,clean\na,0.8412\n")

    def tearDown(self):
        self.tmp.cleanup()

    def problems(self, prose):
        text = ("# doc\n\n## Demo\n\n<!-- results: demo/report/summary.md -->\n" + SUMMARY +
                "<!-- end results -->\n\n" + prose)
        return results.prose_problems(os.path.join(results.ROOT, "doc.md"), text,
                                      results.report_figures(self.tmp.name))

    def test_figures_of_the_sections_report_pass(self):
        self.assertEqual(self.problems("a ends at 84.1 % [83.4, 85.7], b at 31.75 %.\n"), [])

    def test_printed_precision_and_csv_fractions(self):
        # 31.8 is 31.75 rounded; 84.12 is the CSV's 0.8412.
        self.assertEqual(self.problems("b at 31.8 %, a at 84.12 %.\n"), [])

    def test_a_figure_in_no_table_is_named(self):
        problems = self.problems("a ends at 84.1 %, b at 33.0 % and 31.1-35.0 %.\n")
        self.assertEqual(len(problems), 3, problems)
        self.assertIn("33.0 is in no table of demo/report/summary.md", problems[0])
        self.assertIn("## Demo", problems[0])

    def test_lists_and_ranges_are_checked_whole(self):
        self.assertEqual(len(self.problems("at 83.4, 85.7 and 99.9 %.\n")), 1)
        self.assertEqual(len(self.problems("at 83.4-99.9 %.\n")), 1)
        self.assertEqual(len(self.problems("99.9 against 84.1 %.\n")), 1)

    def test_not_regenerated_sections_are_left_out(self):
        self.assertEqual(self.problems("<!-- not regenerated: the paper -->\nSACHER 66.08 %.\n"
                                       "<!-- end not regenerated -->\n"), [])
        self.assertEqual(len(self.problems("<!-- not regenerated: the paper -->\nSACHER 66.08 %.\n"
                                           "<!-- end not regenerated -->\nbut 12.34 %.\n")), 1)

    def test_another_section_is_checked_against_every_report(self):
        self.assertEqual(self.problems("## Elsewhere\n\n31.75 % here.\n"), [])
        self.assertEqual(len(self.problems("## Elsewhere\n\n50.5 % here.\n")), 1)


class BlockParts(unittest.TestCase):
    def test_a_block_takes_the_headline_or_one_section(self):
        with tempfile.TemporaryDirectory() as tmp:
            os.makedirs(os.path.join(tmp, "demo", "report"))
            with open(os.path.join(tmp, "demo", "report", "summary.md"), "w") as stream:
                stream.write("# demo\n\nHeadline.\n\n| a | 1 |\n\n## Probability of improvement\n\n"
                             "| p | 0.5 |\n\n## Trials (all of them)\n\n| t | 2 |\n")
            doc = ("<!-- results: demo/report/summary.md#headline -->\nold\n<!-- end results -->\n"
                   "<!-- results: demo/report/summary.md#probability-of-improvement -->\n"
                   "<!-- end results -->\n<!-- results: demo/report/summary.md#trials-all-of-them -->\n"
                   "<!-- end results -->\n")
            self.assertEqual(results.fill_blocks(doc, tmp),
                             "<!-- results: demo/report/summary.md#headline -->\nHeadline.\n\n| a | 1 |\n"
                             "<!-- end results -->\n<!-- results: demo/report/summary.md#probability-"
                             "of-improvement -->\n## Probability of improvement\n\n| p | 0.5 |\n"
                             "<!-- end results -->\n<!-- results: demo/report/summary.md#trials-all-of-"
                             "them -->\n## Trials (all of them)\n\n| t | 2 |\n<!-- end results -->\n")
            with self.assertRaisesRegex(results.ResultsError, "no such part .*headline, "
                                        "probability-of-improvement, trials-all-of-them"):
                results.fill_blocks("<!-- results: demo/report/summary.md#nope -->\n"
                                    "<!-- end results -->\n", tmp)

class Paired(unittest.TestCase):
    """scripts/results.py paired on two made-up experiments' heldout.csv files."""

    def write(self, base, name, seed, outcomes):
        folder = os.path.join(base, name, "sacher", f"seed_{seed}")
        os.makedirs(folder)
        with open(os.path.join(folder, "heldout.csv"), "w") as stream:
            stream.write("task,success,collision,collision_forced,length,return\n")
            for task, (success, collision, forced) in enumerate(outcomes):
                stream.write(f"{task},{success},{collision},{forced},100,-1\n")

    def test_counts_and_sign_test_by_hand(self):
        self.assertEqual(results.sign_test(0, 5), 2 / 32)
        self.assertEqual(results.sign_test(1, 9), 2 * 11 / 1024)
        self.assertEqual(results.sign_test(3, 3), 1.0)
        self.assertEqual(results.sign_test(0, 0), 1.0)
        with tempfile.TemporaryDirectory() as tmp:
            # Task 3 is forced (left out); A flies tasks 0 and 1 cleanly, B tasks 1 and 2.
            self.write(tmp, "a", 0, [(1, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 1)])
            self.write(tmp, "b", 0, [(0, 0, 0), (1, 0, 0), (1, 0, 0), (1, 0, 1)])
            self.write(tmp, "a", 1, [(0, 0, 0), (0, 0, 0), (0, 0, 0), (0, 0, 0)])
            self.write(tmp, "b", 1, [(1, 0, 0), (1, 0, 0), (1, 0, 0), (1, 0, 0)])
            self.write(tmp, "b", 2, [(1, 0, 0)] * 4)  # a seed only B has is left out
            self.assertEqual(results.clean_unforced(os.path.join(tmp, "a", "sacher", "seed_0", "heldout.csv")),
                             {0: True, 1: True, 2: False})
            saved, results.RESULTS = results.RESULTS, tmp
            try:
                out = io.StringIO()
                with contextlib.redirect_stdout(out):
                    results.paired(argparse.Namespace(a="a", b="b", algorithm="sacher"))
                lines = out.getvalue().splitlines()
                self.assertIn("seed 0: 3 tasks, clean A 66.67 %, B 66.67 %; clean only in B 1, only in A 1, "
                              "sign test p = 1.00", lines)
                self.assertIn("seed 1: 4 tasks, clean A 0.00 %, B 100.00 %; clean only in B 4, only in A 0, "
                              "sign test p = 0.12", lines)
                self.assertEqual(lines[-1], "pooled over seeds [0, 1]: clean only in B 5, only in A 1, "
                                 "sign test p = 0.22")
                self.write(tmp, "c", 0, [(1, 0, 0)] * 5)
                with self.assertRaisesRegex(results.ResultsError, "seed 0: a and c were evaluated on different"):
                    results.paired(argparse.Namespace(a="a", b="c", algorithm="sacher"))
                with self.assertRaisesRegex(results.ResultsError, "no such folder"):
                    results.paired(argparse.Namespace(a="a", b="a", algorithm="sac"))
                # NAME:ALGORITHM pairs two labels; the same files give the same counts.
                os.rename(os.path.join(tmp, "b", "sacher"), os.path.join(tmp, "b", "sacher+x"))
                out = io.StringIO()
                with contextlib.redirect_stdout(out):
                    results.paired(argparse.Namespace(a="a", b="b:sacher+x", algorithm="sacher"))
                self.assertEqual(out.getvalue().splitlines()[-1], lines[-1])
            finally:
                results.RESULTS = saved


if __name__ == "__main__":
    unittest.main()
