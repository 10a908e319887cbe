#!/usr/bin/env python3
"""scripts/results.py's prose check on a made-up report folder and document."""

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

    def test_bit_flipping_against_n(self):
        with tempfile.TemporaryDirectory() as tmp:
            def write(path, text):
                os.makedirs(os.path.dirname(os.path.join(tmp, path)), exist_ok=True)
                with open(os.path.join(tmp, path), "w") as stream:
                    stream.write(text)
            config = ("env: {{name: bit_flipping, n_bits: {n}, max_steps: {n}}}\n"
                      "train: {{epochs: 10, episodes_per_epoch: 50}}\n")
            columns = "algorithm,trials,heldout_trials,test_success_iqm,test_success_ci_lo,test_success_ci_hi\n"
            write("standard/bit_flipping_n12/config.yaml", config.format(n=12))
            write("standard/bit_flipping_n12/report/summary.csv",
                  columns + "sacher,2,2,0.9512,0.93,0.97\nddpg_her,2,0,,,\n")
            write("standard/bit_flipping_n12/report/test_split.csv", columns + "sacher,2,2,0.94,0.92,0.96\n")
            for seed, steps in ((0, 3000), (1, 5000)):
                write(f"standard/bit_flipping_n12/sacher/seed_{seed}/progress.csv",
                      f"epoch,env_steps\n1,100\n10,{steps}\n")
            write("standard/bit_flipping_calibration/config.yaml", config.format(n=8))
            write("standard/bit_flipping_calibration/report/summary.csv", columns + "sacher,1,0,,,\n")
            write("standard/bit_flipping_n4/config.yaml", config.format(n=4))
            write("standard/bit_flipping_n4/report/summary.csv", columns + "sac,1,1,0.5,0.5,0.5\n")
            write("standard/bit_flipping_n4/sac/seed_0/progress.csv", "epoch,env_steps\n10,2000\n")
            rows = [line for line in results.bit_flipping_scaling(tmp, tmp).splitlines()
                    if line.startswith("| ") and line[2].isdigit()]
            self.assertEqual(rows, [
                "| 4 | sac | `bit_flipping_n4` | 1 of 1 | 2k | 2.0k (2.0k) | 50.0 [50.0, 50.0] | - |",
                "| 12 | sacher | `bit_flipping_n12` | 2 of 2 | 6k | 4.0k (5.0k) | 95.1 [93.0, 97.0] | "
                "94.0 [92.0, 96.0] |",
                "| 12 | ddpg_her | `bit_flipping_n12` | 0 of 2 | 6k | - | not run yet | - |"])

    def test_only_folders_already_flown_get_the_test_split(self):
        with tempfile.TemporaryDirectory() as tmp:
            for path in ("study/sacher/seed_0/heldout.csv", "study/sacher/seed_1/test_split.csv",
                         "screen/sacher/seed_0/heldout.csv", "screen/report/summary.csv"):
                os.makedirs(os.path.dirname(os.path.join(tmp, path)), exist_ok=True)
                open(os.path.join(tmp, path), "w").close()
            self.assertTrue(results.flown_on_test_split(tmp, "study"))
            self.assertFalse(results.flown_on_test_split(tmp, "screen"))

if __name__ == "__main__":
    unittest.main()
