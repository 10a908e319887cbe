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

if __name__ == "__main__":
    unittest.main()
