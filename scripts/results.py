#!/usr/bin/env python3
"""The committed results (docs/results/) and everything made from them.

    scripts/results.py collect RUN_DIR --experiment FILE --into docs/results/NAME [--policies all] [--sacher BIN]
    scripts/results.py regenerate [--check] [--replays sample|all] [--sacher BIN]

collect: copies the small files of each finished trial of a run folder (config.yaml,
status.yaml, progress.csv, heldout*.csv/.yaml; no checkpoint; policy.pt for the trials of the
report's best algorithm, whose best one draws the paths and flies the tracking stage, or with
--policies all for every trial) into
docs/results/NAME/<algorithm>/seed_<k>/, after checking with `sacher config` that the trial's
settings are those of the experiment file, and writes NAME/config.yaml (the experiment
resolved, with the seeds of every trial collected). Trials of one experiment run in several
pieces (seeds 0-1, then 2-3) land in one folder.

regenerate: for every docs/results/NAME/config.yaml, `sacher report` writes its tables and
figures into docs/results/NAME/report/ (held-out statistics, reference controllers, curves,
performance profile, and with a best policy its paths and the tracking stage); then every block of README.md and docs/*.md between
    <!-- results: NAME/report/FILE.md -->   and   <!-- end results -->
is replaced by that file (its title line left out; FILE.md#PART takes one part of it: `headline`,
the text before its first `## ` heading, or the `## ` section whose heading has that slug, as
GitHub makes anchors: "Probability of improvement" is probability-of-improvement), and every percentage the prose around the
blocks gives must be one of those tables' figures, as written (prose quoting other sources sits
between `<!-- not regenerated: SOURCE -->` and `<!-- end not regenerated -->`). With --check nothing is written: the
tables are made in a temporary folder and any difference from the committed ones is an error
(figures are not compared: matplotlib's bytes differ between machines). Without --check the
reports also fly on the test split the committed policies that lack it, in the experiments
already flown there (`sacher report --test-split`, test_split.csv per trial): a trial joining a
confirmed study is flown, a screen never read on the test split stays so. Either way committed
policies are flown again (--replays sample: the first of each experiment on the first REPLAY_TASKS of its validation
tasks, `sacher eval --test-set --first N`, and that of the comparison and of parking on the
test split's first too; --replays all: every one on both whole sets), and a task that ends
otherwise than its trial's heldout.csv or test_split.csv says is an error.

Paired task-by-task comparisons are `sacher compare --paired docs/results/A docs/results/B`.
"""

import argparse
import concurrent.futures
import csv
import difflib
import os
import re
import shutil
import subprocess
import sys
import tempfile

try:
    import yaml
except ImportError:  # pragma: no cover - Debian's python3-yaml is in scripts/setup.sh
    sys.exit("results: error: needs python3-yaml (scripts/setup.sh installs it)")

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "docs", "results")
TRIAL_FILES = ("config.yaml", "status.yaml", "progress.csv", "heldout.csv", "heldout.yaml",
               "heldout_stochastic.csv", "heldout_stochastic.yaml", "test_split.csv",
               "test_split.yaml")
TABLES = ("summary.md", "summary.csv", "reference.csv", "improvement.csv", "profile.csv",
          "margin.csv",  # margin.csv only where the env can tell a start's margin
          "test_split.csv")  # test_split.csv where the trials have been flown on the test split
BLOCK = re.compile(r"(<!-- results: (?P<path>[^ ]+) -->\n)(?P<body>.*?)(<!-- end results -->)", re.S)
# Prose that cites figures not made from docs/results (the paper's, a benchmark's, an appendix
# whose run folders were not kept) sits between these markers, which say where its figures are from.
NOT_REGENERATED = re.compile(r"<!-- not regenerated: [^>]*-->.*?<!-- end not regenerated -->", re.S)
# A percentage in prose: one decimal figure or a list, range or pair of them before "%", and the
# interval that may follow it ("84.1 % [83.4, 85.7]", "83.4, 85.7 and 83.8 %", "31.1-35.0 %").
DECIMAL = r"\d+\.\d+"
PERCENT = re.compile(rf"{DECIMAL}(?:(?:,\s*|\s+and\s+|\s+or\s+|\s+against\s+|-|\s+to\s+){DECIMAL})*\s?%"
                     rf"(?:\s*\[{DECIMAL},\s*{DECIMAL}\])?")


class ResultsError(Exception):
    pass


def resolved(sacher, path, overrides=()):
    args = [sacher, "config", path] + [a for o in overrides for a in ("--set", o)]
    run = subprocess.run(args, capture_output=True, text=True)
    if run.returncode != 0:
        raise ResultsError(f"sacher config {path}: {run.stderr.strip()}")
    return yaml.safe_load(run.stdout)


def same_settings(a, b):
    """The parts of two resolved experiments that decide a trial's numbers."""
    return all(a.get(k) == b.get(k) for k in ("env", "train")) and \
        {k: v for k, v in a["evaluation"].items()} == {k: v for k, v in b["evaluation"].items()}


def collect(args):
    experiment = resolved(args.sacher, args.experiment)
    source = resolved(args.sacher, os.path.join(args.run_dir, "config.yaml"))
    if not same_settings(experiment, source):
        raise ResultsError(f"{args.run_dir}: env, train or evaluation differ from {args.experiment}")
    entries = {a["name"]: a for a in experiment["algorithms"]}
    # The report's best algorithm keeps its trials' policies (TorchScript, ~0.3 MB each): the
    # best of them draws the paths (Fig. 3) and flies the tracking stage (Fig. 4). With
    # --policies all every trial keeps its policy, and regenerate flies each one again.
    best = experiment.get("report", {}).get("best_algorithm")
    into = args.into
    old_seeds = set()
    if os.path.isfile(os.path.join(into, "config.yaml")):
        with open(os.path.join(into, "config.yaml")) as stream:
            old_seeds = set(yaml.safe_load(stream)["seeds"])
    seeds = set(old_seeds)
    copied = 0
    for algorithm in source["algorithms"]:
        name = algorithm["name"]
        if name not in entries:
            print(f"results: {name}: not an algorithm of {args.experiment}, left out")
            continue
        if entries[name] != algorithm:
            raise ResultsError(f"{args.run_dir}: {name}'s settings differ from {args.experiment}'s")
        for seed in source["seeds"]:
            trial = os.path.join(args.run_dir, name, f"seed_{seed}")
            status = os.path.join(trial, "status.yaml")
            if not os.path.isfile(status):
                continue
            with open(status) as stream:
                state = yaml.safe_load(stream)
            if state.get("state") != "done" or state.get("epoch") != source["train"]["epochs"]:
                print(f"results: {name}/seed_{seed}: {state.get('state')} at epoch {state.get('epoch')}, left out")
                continue
            target = os.path.join(into, name, f"seed_{seed}")
            os.makedirs(target, exist_ok=True)
            files = TRIAL_FILES + (("policy.pt",) if args.policies == "all" or name == best else ())
            for file in files:
                if os.path.isfile(os.path.join(trial, file)):
                    shutil.copy2(os.path.join(trial, file), os.path.join(target, file))
            seeds.add(seed)
            copied += 1
    overrides = [f"seeds=[{','.join(str(s) for s in sorted(seeds))}]"] if seeds else []
    text = subprocess.run([args.sacher, "config", args.experiment] +
                          [a for o in overrides for a in ("--set", o)],
                          capture_output=True, text=True, check=True).stdout
    os.makedirs(into, exist_ok=True)
    with open(os.path.join(into, "config.yaml"), "w") as stream:
        stream.write(text)
    print(f"results: {copied} trial(s) of {args.run_dir} collected into {into} (seeds {sorted(seeds)})")


def run_report(sacher, run_dir, out, plots, test_split=False):
    args = [sacher, "report", run_dir, "--out", out] + ([] if plots else ["--no-plots"])
    args += ["--test-split"] if test_split else []
    run = subprocess.run(args, capture_output=True, text=True)
    if run.returncode != 0:
        raise ResultsError(f"sacher report {run_dir}: {run.stderr.strip()}")


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def block_text(path, part=""):
    """The generated file at PATH without its title line; with PART, only that part of it
    ("headline": the text before the first `## ` heading; else the section of that slug)."""
    with open(path) as stream:
        lines = stream.read().splitlines(keepends=True)
    if lines and lines[0].startswith("# "):
        lines = lines[1:]
    if part:
        parts, name = {"headline": []}, "headline"
        for line in lines:
            if line.startswith("## "):
                name = slug(line[3:])
                parts[name] = []
            parts[name].append(line)
        if part not in parts:
            raise ResultsError(f"results block {os.path.basename(path)}#{part}: no such part (it has "
                               f"{', '.join(parts)})")
        lines = parts[part]
    return "".join(lines).strip("\n") + "\n"


def fill_blocks(text, base):
    def replace(match):
        file, _, part = match.group("path").partition("#")
        path = os.path.join(base, file)
        if not os.path.isfile(path):
            raise ResultsError(f"results block {match.group('path')}: no such generated file")
        return match.group(1) + block_text(path, part) + match.group(4)
    return BLOCK.sub(replace, text)


def documents():
    docs = [os.path.join(ROOT, "README.md")]
    docs += sorted(os.path.join(ROOT, "docs", f) for f in os.listdir(os.path.join(ROOT, "docs"))
                   if f.endswith(".md"))
    return docs


def result_names(base, marker="config.yaml"):
    """The experiments under BASE: NAME for BASE/NAME/MARKER, and GROUP/NAME for
    BASE/GROUP/NAME/MARKER (docs/results/standard/pendulum). MARKER: the experiment's
    config.yaml in docs/results, its report folder in a folder of generated reports."""
    names = []
    for entry in sorted(os.listdir(base)):
        if os.path.exists(os.path.join(base, entry, marker)):
            names.append(entry)
        elif os.path.isdir(os.path.join(base, entry)):
            names += [f"{entry}/{sub}" for sub in sorted(os.listdir(os.path.join(base, entry)))
                      if os.path.exists(os.path.join(base, entry, sub, marker))]
    return names


def report_figures(base):
    """Every number of the generated tables under BASE, per report folder ("NAME/report"):
    markdown as printed, CSV fractions also as percentages."""
    figures = {}
    for name in result_names(base, "report"):
        report, numbers = os.path.join(base, name, "report"), set()
        for table in os.listdir(report) if os.path.isdir(report) else []:
            if table.endswith((".md", ".csv")) and table != "profile.csv":
                with open(os.path.join(report, table)) as stream:
                    for number in re.findall(DECIMAL, stream.read()):
                        numbers.add(float(number))
                        if table.endswith(".csv"):
                            numbers.add(100.0 * float(number))
        figures[f"{name}/report"] = numbers
    # The overview tables (overview_tables), whose blocks hold other reports' figures.
    overview = os.path.join(base, "overview")
    if os.path.isdir(overview):
        numbers = set()
        for table in os.listdir(overview):
            with open(os.path.join(overview, table)) as stream:
                numbers.update(float(n) for n in re.findall(DECIMAL, stream.read()))
        figures["overview"] = numbers
    return figures


def sections(text):
    """TEXT's `## ` sections, each a list of (block path or None, text) pieces; the headings
    inside a results block belong to the block."""
    pieces, at = [], 0
    for match in BLOCK.finditer(text):
        pieces += [(None, text[at:match.start()]), (match.group("path"), match.group(0))]
        at = match.end()
    pieces.append((None, text[at:]))
    result = [[]]
    for block, piece in pieces:
        for part in [piece] if block else re.split(r"(?m)^(?=## )", piece):
            if not block and part.startswith("## ") and result[-1]:
                result.append([])
            result[-1].append((block, part))
    return result


def prose_problems(path, text, figures):
    """Percentages written in PATH's prose that the generated tables (FIGURES, from
    report_figures) do not hold at the precision written: a stale or hand-made figure. Results
    blocks and not-regenerated sections are left out; the prose of a `## ` section is checked
    against the reports whose blocks that section holds (all reports where it holds none)."""
    everything = set().union(*figures.values())
    problems = []
    for section in sections(NOT_REGENERATED.sub("", text)):
        blocks = [block for block, _ in section if block]
        known = set().union(*(figures.get(os.path.dirname(b), set()) for b in blocks)) or everything
        heading = next((p.splitlines()[0] for b, p in section if not b and p.startswith("## ")),
                       "the document's start")
        for match in (m for block, prose in section if not block for m in PERCENT.finditer(prose)):
            for number in re.findall(DECIMAL, match.group(0)):
                tolerance = 0.5 * 10.0 ** -len(number.split(".")[1]) + 1e-9
                if not any(abs(value - float(number)) <= tolerance for value in known):
                    problems.append(f"{os.path.relpath(path, ROOT)}: \"{match.group(0)}\" under {heading}: "
                                    f"{number} is in no table of {', '.join(blocks) or 'docs/results'}")
    return problems


def same_episode(flown, stored):
    """Outcomes exactly; the return to 1e-5 (its last printed digits may move with the
    processor's vector kernels, which the outcomes do not notice)."""
    return all(flown[c] == stored[c] for c in ("success", "collision", "collision_forced", "length")) \
        and abs(float(flown["return"]) - float(stored["return"])) <= 1e-5 * max(1.0, abs(float(stored["return"])))


SPLITS = {"validation": ("--test-set", "heldout.csv"), "test": ("--test-split", "test_split.csv")}


def replay_problem(sacher, trial_dir, split="validation", first=None):
    """One committed policy.pt flown again on its trial's tasks of SPLIT (validation: heldout.csv,
    test: test_split.csv), or on their FIRST tasks only: None where every task flown ends as the
    file says, else the problem."""
    flag, name = SPLITS[split]
    policy, stored_csv = os.path.join(trial_dir, "policy.pt"), os.path.join(trial_dir, name)
    with tempfile.TemporaryDirectory() as tmp:
        episodes = os.path.join(tmp, "episodes.csv")
        run = subprocess.run([sacher, "eval", policy, flag, "--config",
                              os.path.join(trial_dir, "config.yaml"), "--episodes-csv", episodes]
                             + (["--first", str(first)] if first else []),
                             capture_output=True, text=True)
        if run.returncode != 0:
            return f"sacher eval {os.path.relpath(policy, ROOT)}: {run.stderr.strip()}"
        with open(episodes) as a, open(stored_csv) as b:
            flown, stored = list(csv.DictReader(a)), list(csv.DictReader(b))
        stored = stored[:first] if first else stored
    differ = sum(not same_episode(x, y) for x, y in zip(flown, stored)) + abs(len(flown) - len(stored))
    if differ:
        return (f"{os.path.relpath(policy, ROOT)}: sacher eval {flag} differs from {name} on "
                f"{differ} of {len(stored)} tasks")
    print(f"results: {os.path.relpath(policy, ROOT)}: sacher eval {flag} repeats {name} "
          f"({len(stored)} tasks)")
    return None


# The experiments whose sampled policy is also flown again on the test split by --replays
# sample: the comparison (the UAV) and one standard task.
TEST_SPLIT_REPLAYS = ("comparison", "standard/parking")
# --replays sample flies each sampled policy on the first REPLAY_TASKS tasks of its set (the
# sets are drawn task after task from their seed, so these are the files' first rows): 1000
# UAV tasks take 13-23 s a policy, and the comparison's 5000 test tasks 93 s (2026-12-25).
REPLAY_TASKS = 200


def replays(names, which):
    """The (trial folder, split) pairs to fly again: with WHICH "all", every committed policy on
    both splits; with "sample", the first committed policy of each experiment on the validation
    set, and on the test split that of TEST_SPLIT_REPLAYS."""
    pairs = []
    for name in names:
        trials = committed_policies(name)
        chosen = trials if which == "all" else trials[:1]
        for trial in chosen:
            pairs.append((trial, "validation"))
            if os.path.isfile(os.path.join(trial, "test_split.csv")) and (
                    which == "all" or name in TEST_SPLIT_REPLAYS):
                pairs.append((trial, "test"))
    return pairs


def committed_policies(name):
    """The trial folders of docs/results/NAME that hold a policy.pt and its heldout.csv."""
    trials = []
    for algorithm in sorted(os.listdir(os.path.join(RESULTS, name))):
        folder = os.path.join(RESULTS, name, algorithm)
        if not os.path.isdir(folder) or algorithm == "report":
            continue
        for trial in sorted(os.listdir(folder)):
            trial_dir = os.path.join(folder, trial)
            if all(os.path.isfile(os.path.join(trial_dir, f)) for f in ("policy.pt", "heldout.csv")):
                trials.append(trial_dir)
    return trials


def read_rows(path):
    """A CSV file's rows as dicts; [] where the file does not exist."""
    if not os.path.isfile(path):
        return []
    with open(path, newline="") as stream:
        return list(csv.DictReader(stream))


def pct_ci(row, prefix):
    """'IQM [lo, hi]' in percent of a summary.csv row's PREFIX_iqm / _ci_lo / _ci_hi."""
    if not row or not row.get(prefix + "_iqm"):
        return "-"
    v = [100 * float(row[prefix + k]) for k in ("_iqm", "_ci_lo", "_ci_hi")]
    return f"{v[0]:.1f} [{v[1]:.1f}, {v[2]:.1f}]"


def pct_cell(row, key):
    return f"{100 * float(row[key]):.1f}" if row and row.get(key) else "-"


def uav_experiments(base):
    """The experiments of the UAV task (ranked by clean success), in name order."""
    names = []
    for name in result_names(RESULTS):
        with open(os.path.join(RESULTS, name, "config.yaml")) as stream:
            env = (yaml.safe_load(stream) or {}).get("env") or {}
        if env.get("name", "uav") == "uav" and os.path.isfile(os.path.join(base, name, "report", "summary.csv")):
            names.append(name)
    return names


def family(label):
    """The algorithm of a report label: 'sac+one_critic_...' is sac's, 'ddpg_her' DDPG+HER's."""
    return label.split("+")[0]


# The paired tests of SACHER's development, one family (Holm-adjusted): A against B, each
# docs/results/NAME[:ALGORITHM], in the order the development ran them.
DEVELOPMENT_PAIRS = (
    ("comparison", "sacher_lr_decay"),
    ("sacher_600", "sacher_800"),
    ("sacher_800", "sacher_800_lr_decay"),
    ("sacher_600", "sacher_800_lr_decay"),
    ("sacher_600", "sacher_600_lr_decay"),
    ("sacher_800_lr_decay", "sacher_600_lr_decay"),
    ("ablations:sacher+alpha_1", "sacher_normalizer"),
)


# The README's claims table: the best recipe to date, then the comparison's four algorithms.
CLAIM_ROWS = (
    ("sacher_600_lr_decay", "sacher", "SACHER, best recipe: 600 epochs, rates decayed over 402-600"),
    ("comparison", "sacher", "SACHER (comparison: 400 epochs)"),
    ("comparison", "ddpg", "DDPG"),
    ("comparison", "ddpg_her", "DDPG+HER"),
    ("comparison", "sac", "SAC"),
)


def claims_table(base):
    """The final policies of CLAIM_ROWS on the test split: clean success IQM [CI], clean on the
    unforced tasks, success, budget."""
    lines = []
    for name, algorithm, what in CLAIM_ROWS:
        report = os.path.join(base, name, "report")
        test = {r["algorithm"]: r for r in read_rows(os.path.join(report, "test_split.csv"))}
        summary = {r["algorithm"]: r for r in read_rows(os.path.join(report, "summary.csv"))}
        t, r = test.get(algorithm), summary.get(algorithm)
        if not r:
            raise ResultsError(f"docs/results/{name}: no algorithm {algorithm} in its summary.csv")
        lines.append(f"| {what} | {r['heldout_trials']} x {r['epochs']} | "
                     f"{float(r['env_steps_mean']) / 1e3:.0f}k | {pct_ci(t, 'test_clean_success')} | "
                     f"{pct_cell(t, 'test_clean_success_unforced_mean')} | "
                     f"{pct_ci(t, 'test_success')} | `{name}` |")
    return ("# The claims' figures\n\n"
            "Final policies on the test split (5000 tasks, seed 20261224, read by no choice): "
            "clean success % IQM [95 % CI over seeds], clean success on the tasks without a forced "
            "collision (mean over seeds) and success % IQM [CI].\n\n"
            "| policies | seeds x epochs | env steps per trial | clean success % | clean on unforced "
            "tasks % | success % | data (docs/results/) |\n|---|---|---|---|---|---|---|\n" +
            "\n".join(lines) + "\n")


def comparison_budget(base):
    """The comparison's budget per algorithm: updates, episodes and env steps per trial, and
    how many env steps its replay holds (capacity over the rows stored per env step: 1 + k
    with HER's stored copies)."""
    with open(os.path.join(RESULTS, "comparison", "config.yaml")) as stream:
        config = yaml.safe_load(stream)
    rows = {r["algorithm"]: r for r in read_rows(os.path.join(base, "comparison", "report", "summary.csv"))}
    episodes = config["train"]["epochs"] * config["train"]["episodes_per_epoch"]
    lines = []
    for a in config["algorithms"]:
        replay, r = a["replay"], rows.get(a["name"])
        stored = replay["sampler"] == "her" and replay["her_variant"] == "stored"
        per_step = 1 + replay["her_k"] if stored else 1
        lines.append(f"| {a['name']} | {float(r['updates_mean']) / 1e3:.0f}k | {episodes:,} | "
                     f"{float(r['env_steps_mean']) / 1e3:.0f}k | {replay['capacity']:,} rows, "
                     f"{per_step} per env step | {replay['capacity'] / per_step / 1e3:.0f}k |")
    return ("# The comparison's budget per trial\n\n"
            "Means over the four seeds; an episode ends at arrival or after 200 steps, so an agent "
            "that fails more flies more env steps. The replay holds its capacity in rows; HER's "
            "stored copies take 1 + k rows per env step.\n\n"
            "| algorithm | updates | episodes | env steps | replay | replay memory in env steps "
            "|\n|---|---|---|---|---|---|\n" + "\n".join(lines) + "\n")


def bit_flipping_scaling(base, data=RESULTS):
    """Bit flipping at every n of the studies under DATA (calibrations left out), their reports
    under BASE: each algorithm's final policies, success % IQM [CI over seeds] on the validation
    set and the test split, with the budget in env steps and what the trials flew."""
    rows = []
    for name in result_names(data):
        if not name.startswith("standard/bit_flipping") or "calibration" in name:
            continue
        with open(os.path.join(data, name, "config.yaml")) as stream:
            config = yaml.safe_load(stream)
        n, train = config["env"]["n_bits"], config["train"]
        budget = train["epochs"] * train["episodes_per_epoch"] * config["env"]["max_steps"]
        report = os.path.join(base, name, "report")
        test = {r["algorithm"]: r for r in read_rows(os.path.join(report, "test_split.csv"))}
        for r in read_rows(os.path.join(report, "summary.csv")):
            done = int(r["heldout_trials"] or 0)
            folder = os.path.join(data, name, r["algorithm"])
            seeds = sorted(os.listdir(folder)) if done and os.path.isdir(folder) else []
            steps = [int(read_rows(os.path.join(folder, seed, "progress.csv"))[-1]["env_steps"])
                     for seed in seeds]
            flown = (f"{sum(steps) / len(steps) / 1e3:.1f}k ({max(steps) / 1e3:.1f}k)"
                     if steps else "-")
            rows.append((n, name, f"| {n} | {r['algorithm']} | `{name.split('/', 1)[1]}` | "
                         f"{done} of {r['trials']} | {budget / 1e3:.0f}k | {flown} | "
                         f"{pct_ci(r, 'test_success') if done else 'not run yet'} | "
                         f"{pct_ci(test.get(r['algorithm']), 'test_success')} |"))
    rows.sort(key=lambda row: row[:2])
    return ("# Bit flipping against n\n\n"
            "Success % of each algorithm's final policies, IQM [95 % CI over seeds], on the "
            "validation set (1000 episodes, seed 1) and on the test split (5000 episodes, seed "
            "20261224; '-' where it has not been flown), every committed study but the "
            "calibrations. Budget: the file's epochs x episodes x n steps; flown: the env steps "
            "a trial took (an episode ends at arrival), mean (max) over seeds.\n\n"
            "| n | algorithm | experiment | seeds | budget [env steps] | flown [env steps] | validation "
            "success % | test split success % |\n|---|---|---|---|---|---|---|---|\n" +
            "\n".join(row[2] for row in rows) + "\n")


def paired_family(sacher):
    """`sacher compare --paired` over DEVELOPMENT_PAIRS on the validation set (the family)."""
    args = [sacher, "compare", "--paired"]
    for a, b in DEVELOPMENT_PAIRS:
        args += [os.path.join(RESULTS, a), os.path.join(RESULTS, b)]
    run = subprocess.run(args, capture_output=True, text=True)
    if run.returncode != 0:
        raise ResultsError(f"sacher compare --paired: {run.stderr.strip()}")
    text = run.stdout.replace(RESULTS + "/", "")
    return ("# The paired tests of the development (validation set)\n\n" +
            text[text.index("## The family"):])


def overview_tables(base, sacher=None):
    """The generated overview of the UAV experiments, BASE/overview/: development.md (every
    experiment's algorithms on the validation set and the test split) and budget.md (the
    trial-epochs each algorithm got across the experiments, and what its variants changed)."""
    rows, budget, counted = [], {}, set()
    for name in uav_experiments(base):
        report = os.path.join(base, name, "report")
        test = {r["algorithm"]: r for r in read_rows(os.path.join(report, "test_split.csv"))}
        for r in read_rows(os.path.join(report, "summary.csv")):
            if not r["heldout_trials"] or int(r["heldout_trials"]) == 0:
                continue
            trials, epochs = int(r["heldout_trials"]), int(r["epochs"])
            t = test.get(r["algorithm"])
            rows.append(f"| {name} | {r['algorithm']} | {trials} x {epochs} | "
                        f"{float(r['env_steps_mean']) / 1e3:.0f}k | "
                        f"{pct_ci(r, 'test_clean_success')} | {pct_cell(r, 'test_clean_success_unforced_mean')} | "
                        f"{pct_ci(t, 'test_clean_success')} | {pct_cell(t, 'test_clean_success_unforced_mean')} |")
            # An experiment that reuses another's trials (sacher_alpha_1 holds the comparison's
            # SACHER) counts once: the same algorithm, wall time and env steps.
            key = (family(r["algorithm"]), r["wall_time_s_mean"], r["env_steps_mean"])
            if key in counted:
                continue
            counted.add(key)
            b = budget.setdefault(family(r["algorithm"]), {"trial_epochs": 0, "variants": set(),
                                                          "experiments": set()})
            b["trial_epochs"] += trials * epochs
            b["experiments"].add(name)
            b["variants"].add(r["algorithm"].split("+", 1)[1] if "+" in r["algorithm"] else name)
    out = os.path.join(base, "overview")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "development.md"), "w") as stream:
        stream.write("# Every UAV experiment's final policies\n\n"
                     "Clean success % of each algorithm's final policies: IQM [95 % CI over seeds] "
                     "and the mean over seeds on the tasks without a forced collision, on the "
                     "validation set (1000 tasks, seed 1; development choices read it) and on the "
                     "test split (5000 tasks, seed 20261224; read by no choice).\n\n"
                     "| experiment | algorithm | seeds x epochs | env steps per trial | validation: "
                     "clean % IQM [CI] | validation: clean on unforced % | test split: clean % IQM "
                     "[CI] | test split: clean on unforced % |\n|---|---|---|---|---|---|---|---|\n")
        stream.write("\n".join(rows) + "\n")
    with open(os.path.join(out, "budget.md"), "w") as stream:
        stream.write("# The tuning budget per algorithm\n\n"
                     "Trial-epochs (trials x epochs, 20 episodes each) of the committed UAV "
                     "experiments, per algorithm (an experiment that reuses another's trials counted "
                     "once), with its variants: the experiments it ran in, or the variant's label "
                     "within one.\n\n"
                     "| algorithm | trial-epochs | experiments | variants |\n|---|---|---|---|\n")
        for fam, b in sorted(budget.items(), key=lambda kv: -kv[1]["trial_epochs"]):
            stream.write(f"| {fam} | {b['trial_epochs']:,} | {len(b['experiments'])} | "
                         f"{', '.join(sorted(b['variants'])) or '-'} |\n")
    with open(os.path.join(out, "comparison_budget.md"), "w") as stream:
        stream.write(comparison_budget(base))
    with open(os.path.join(out, "claims.md"), "w") as stream:
        stream.write(claims_table(base))
    with open(os.path.join(out, "bit_flipping.md"), "w") as stream:
        stream.write(bit_flipping_scaling(base))
    if sacher:
        with open(os.path.join(out, "paired.md"), "w") as stream:
            stream.write(paired_family(sacher))


OVERVIEW = ("overview/development.md", "overview/budget.md", "overview/comparison_budget.md",
            "overview/claims.md", "overview/paired.md", "overview/bit_flipping.md")


def flown_on_test_split(base, name):
    """Whether any trial of docs/results/NAME has been flown on the test split. Only such a
    folder gets its other trials flown there: a screen or a calibration is confirmed on
    nothing, and its first flight on the test split is a deliberate `sacher report
    --test-split`, never a side effect of regenerating."""
    return any(f == "test_split.csv" for _, _, files in os.walk(os.path.join(base, name))
               for f in files)


def regenerate(args):
    names = result_names(RESULTS)
    problems = []
    with tempfile.TemporaryDirectory() as tmp, \
            concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        base = tmp if args.check else RESULTS
        # The reports and the policy replays run side by side, one process per core.
        reports = {}
        for name in names:
            out = os.path.join(base, name, "report")
            os.makedirs(out, exist_ok=True)
            reports[name] = pool.submit(run_report, args.sacher, os.path.join(RESULTS, name), out,
                                        not args.check,
                                        not args.check and flown_on_test_split(RESULTS, name))
        first = REPLAY_TASKS if args.replays == "sample" else None
        flown = [pool.submit(replay_problem, args.sacher, trial, split, first)
                 for trial, split in replays(names, args.replays)]
        for name in names:
            reports[name].result()
            out = os.path.join(base, name, "report")
            if args.check:
                for table in TABLES:
                    new, old = os.path.join(out, table), os.path.join(RESULTS, name, "report", table)
                    if not os.path.isfile(new) and not os.path.isfile(old):
                        continue
                    if not os.path.isfile(new) or not os.path.isfile(old) or \
                            open(new).read() != open(old).read():
                        problems.append(f"docs/results/{name}/report/{table} differs from its data")
            print(f"results: docs/results/{name}/report/ from {name}'s trials")
        problems += [problem for replay in flown if (problem := replay.result())]
        overview_tables(base, args.sacher)
        if args.check:
            for table in OVERVIEW:
                new, old = os.path.join(base, table), os.path.join(RESULTS, table)
                if not os.path.isfile(old) or open(new).read() != open(old).read():
                    problems.append(f"docs/results/{table} differs from its data")
        figures = report_figures(base)
        for doc in documents():
            with open(doc) as stream:
                text = stream.read()
            problems += prose_problems(doc, text, figures)
            filled = fill_blocks(text, base)
            if filled == text:
                continue
            if args.check:
                diff = "".join(difflib.unified_diff(text.splitlines(True), filled.splitlines(True),
                                                    doc, "regenerated", n=1))
                problems.append(f"{os.path.relpath(doc, ROOT)}: a results block differs:\n{diff[:2000]}")
            else:
                with open(doc, "w") as stream:
                    stream.write(filled)
                print(f"results: {os.path.relpath(doc, ROOT)} updated")
    if problems:
        raise ResultsError("the committed results are not what their data give (run scripts/results.py "
                           "regenerate):\n" + "\n".join(problems))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sacher", default=os.path.join(ROOT, "build", "experiments", "sacher"))
    sub = parser.add_subparsers(dest="command", required=True)
    c = sub.add_parser("collect", help="copy a run folder's finished trials into docs/results/NAME")
    c.add_argument("run_dir")
    c.add_argument("--experiment", required=True, help="the experiment file the trials belong to")
    c.add_argument("--into", required=True, help="docs/results/NAME")
    c.add_argument("--policies", choices=("best", "all"), default="best",
                   help="whose policy.pt to keep: the report's best algorithm's trials (default) or every trial's")
    r = sub.add_parser("regenerate", help="the reports and the results blocks of the docs")
    r.add_argument("--check", action="store_true", help="change nothing; fail when anything differs")
    r.add_argument("--replays", choices=("sample", "all"), default="sample",
                   help="which committed policies to fly again: one per experiment on its sets' first "
                        f"{REPLAY_TASKS} tasks (default) or all on their whole sets")
    args = parser.parse_args(argv)
    try:
        {"collect": collect, "regenerate": regenerate}[args.command](args)
    except (ResultsError, OSError, subprocess.CalledProcessError) as error:
        print(f"results: error: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
