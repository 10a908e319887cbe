#pragma once
// The stages after the trials, each on a run folder (run_folder.h): the report (summary.csv/.md,
// best_policy.pt, paths.csv, Fig. 2, Fig. 3), the tracking stage on the best policy's path
// (Fig. 4), and the comparison of several run folders. `sacher run` calls run, report and
// tracking in turn; `sacher report` the last two. They know the env only as a GoalEnv.
#include <string>
#include <vector>

#include "sacher/envs/goal_env.h"
#include "sacher/experiments/experiment_config.h"
#include "sacher/experiments/scores.h"
#include "sacher/experiments/trainer.h"

namespace sacher::experiments {

/// Per-trial figures read from the trial folder (progress.csv, heldout.csv, status.yaml).
using TrialSummary = TrialScores;

/// What the report should do beyond the tables.
struct ReportOptions {
  bool plots = true;    ///< draw the figures (when the experiment enables them)
  std::string out_dir;  ///< folder of everything the report writes (default: the run folder)
  /// Fly each finished trial's final policy on the test split where it lacks test_split.csv
  /// (`sacher report --test-split`); without it the report only reads the files it finds.
  bool test_split = false;
};

/// Reads every trial of the run folder (first evaluating, on the validation set, the final
/// policy of each finished trial that lacks it; with `test_split` also on the test split) and
/// writes summary.csv, summary.md (held-out
/// clean success IQM with bootstrap intervals first, the curves, the reference controllers,
/// the probability of improvement for each pair), reference.csv, improvement.csv,
/// profile.csv, test_split.csv and a test-split section where the trials have test_split.csv
/// files, best_policy.pt (the best trial of report.best_algorithm by the curve's final
/// clean success on the fixed tasks), paths.csv (+ obstacles.csv, arena.csv where the env has
/// an arena) and the figures (Fig. 2 with the reference controllers as lines, Fig. 3, the
/// performance profile). Returns the trial summaries.
std::vector<TrialSummary> write_report(const std::string& run_dir, const ReportOptions& options);

/// The tracking stage (when the experiment enables it and the report wrote best_policy.pt):
/// flies path `tracking.path` of the best policy with the hexarotor, writes tracking.csv/.md
/// (+ figure with `plots`) into `out_dir` (default: the run folder) and appends the section to
/// its summary.md. Returns the section ("" when the stage is off). Throws Error where the env's
/// paths are not flights (EnvLayout::flight_dt).
std::string track_best_policy(const std::string& run_dir, const std::string& out_dir, bool plots);

/// Several run folders side by side (e.g. the paper preset and a tuned recipe, or two
/// machines): writes into `out_dir` comparison.csv and comparison.md (per run and algorithm
/// the report's statistics: held-out clean success IQM with intervals, the curves, milestones,
/// the probability of improvement for each pair), reference.csv, improvement.csv, profile.csv
/// and, with `plots`, success_rate.png/.svg and milestones.md (scripts/study.py: evaluation
/// success and clean success vs env steps, mean and min-max band per run and algorithm) and
/// profile.png/.svg.
/// Throws Error naming a folder that is not a run folder.
void compare_runs(const std::vector<std::string>& run_dirs, const std::string& out_dir, bool plots);

/// One side of a paired comparison: the trials of `algorithm` in the run folder `run_dir`
/// (parsed from "RUN_DIR[:ALGORITHM]").
struct PairedSide {
  std::string run_dir, algorithm;
  std::string label() const { return run_dir + ":" + algorithm; }
};
PairedSide parse_paired_side(const std::string& text, const std::string& default_algorithm);

/// `sacher compare --paired`: each pair's final policies task by task on the tasks of `split`
/// ("validation": heldout.csv, or "test": test_split.csv) without a forced collision (all tasks
/// where the env cannot tell), seed by seed over the seeds both have: how many tasks B flies
/// cleanly that A does not and the other way round, per seed and pooled, with the exact
/// two-sided sign test over the tasks whose outcome changed (core::sign_test_two_sided). With
/// several pairs they are one family: the pooled p-values also Holm-adjusted. Returns the
/// markdown. Throws Error naming a side without trials, or two sides flown on different tasks.
std::string paired_comparison(const std::vector<std::pair<PairedSide, PairedSide>>& pairs,
                              const std::string& split);

/// Flies `path` (an env rollout) with the hexarotor of `tracking_yaml` and writes
/// <out_prefix>.csv, .md and the figure (.png/.svg); returns the tracking.md text.
std::string run_tracking(const RolloutPath& path, double dt, const std::string& tracking_yaml,
                         const std::string& out_prefix, bool plots);

/// paths.csv: one row per step of each path (path, step, x, y, z, psi, the goal, its radius,
/// the path's success and collision), as the report writes it for Fig. 3.
void write_paths_csv(const std::string& path, const std::vector<RolloutPath>& paths,
                     const envs::EnvLayout& layout);

/// The Python interpreter with Debian's numpy/matplotlib/torch ($SACHER_PYTHON, else
/// /usr/bin/python3 when present, else python3).
std::string python_command();
/// The folder of the plotting scripts ($SACHER_SCRIPTS_DIR, else the source tree's scripts/).
std::string scripts_dir();
/// Runs scripts/<script> with `args` (output discarded); throws Error when it fails.
void run_figure_script(const std::string& script, const std::vector<std::string>& args);

}  // namespace sacher::experiments
