#pragma once
// The statistics of a comparison (core/stats.h), from the files of trial folders: each trial's
// curve (progress.csv) and held-out evaluation (heldout.csv). Used by `sacher report` (the
// algorithms of one run) and `sacher compare` (those of several runs).
//
// The score of a trial is its final policy's clean success on the held-out test set (success
// second); per group of trials (an algorithm, or a run's algorithm in compare):
//   - IQM with a stratified bootstrap 95 % CI over seeds, and the interval given the seeds (the
//     test tasks resampled, the same draw for every seed);
//   - the curve's final values (mean of the last final_fraction of evaluations on the fixed
//     tasks) as mean (min-max);
//   - milestones: env steps at which the 5-evaluation moving average of clean success first
//     reaches 50 % and 80 %;
//   - the probability of improvement for each pair, and performance profiles.
#include <optional>
#include <string>
#include <vector>

#include "sacher/core/stats.h"
#include "sacher/experiments/heldout.h"

namespace sacher::experiments {

/// What the statistics read of one trial.
struct TrialScores {
  std::string group;  ///< the label it is compared under
  uint64_t seed = 0;
  std::string state;  ///< from status.yaml
  std::string error, heldout_error;
  int epochs = 0;                                                   ///< rows in progress.csv
  std::vector<double> env_steps, eval_success, eval_clean_success;  ///< the curve
  std::vector<double> eval_return;  ///< the curve's mean return (NaN in files without it)
  double final_success = 0, final_collision = 0, final_clean_success = 0, final_return = 0;
  /// What the trial is ranked by (the env's envs::EnvSpec::headline).
  envs::Headline headline = envs::Headline::kCleanSuccess;
  /// The curve and the final value of the headline figure.
  const std::vector<double>& score_curve() const;
  double final_score() const;
  double wall_time_s = 0, env_steps_total = 0, updates = 0;
  std::optional<HeldOut> heldout;
};

/// Reads a trial folder (a missing progress.csv gives no curve). `final_fraction` as the
/// experiment's evaluation.final_fraction.
TrialScores read_trial_scores(const std::string& trial_dir, const std::string& group, uint64_t seed,
                              double final_fraction,
                              envs::Headline headline = envs::Headline::kCleanSuccess);

/// The milestone levels of clean success and the moving-average window.
inline const std::vector<double> kMilestoneLevels = {0.5, 0.8};
inline constexpr int kMilestoneWindow = 5;

/// One group's figures.
struct GroupStats {
  std::string group;
  int trials = 0, failed = 0, with_curve = 0, with_heldout = 0;
  int epochs = 0;
  core::Estimate clean_iqm, success_iqm;  ///< held-out, over seeds
  core::Estimate clean_iqm_tasks;         ///< held-out, the interval given the seeds
  double collision_mean = 0, clean_unforced_mean = 0;
  double return_mean = 0;  ///< held-out mean return, mean over seeds
  /// How the held-out tasks without a forced collision failed, mean over seeds (with
  /// clean_unforced_mean they add up to 1; NaN where the env cannot tell which are forced):
  /// arrived after a collision, not arrived without one, not arrived after one.
  double unforced_arrived_collided_mean = 0, unforced_not_arrived_mean = 0,
         unforced_not_arrived_collided_mean = 0;
  double final_clean_mean = 0, final_clean_min = 0, final_clean_max = 0;
  double final_success_mean = 0, final_success_min = 0, final_success_max = 0,
         final_collision_mean = 0;
  /// Per level of kMilestoneLevels: the trials' env steps where reached, and how many did.
  std::vector<std::vector<double>> milestones;
  double max_env_steps = 0;
  double wall_mean = 0, steps_mean = 0, updates_mean = 0;
  std::vector<double> clean_scores;  ///< held-out clean success per trial, in seed order
  /// The headline figure (ComparisonStats::headline): per trial in seed order, its IQM with the
  /// CI over seeds and the CI given the seeds, and the curve's final values. For clean success
  /// these equal clean_scores, clean_iqm and the final_clean figures.
  std::vector<double> scores;
  core::Estimate score_iqm, score_iqm_tasks;
  double final_score_mean = 0, final_score_min = 0, final_score_max = 0;
};

/// P(X > Y) on the held-out headline figure.
struct Improvement {
  std::string x, y;
  core::Estimate p;
};

/// The whole comparison.
struct ComparisonStats {
  envs::Headline headline = envs::Headline::kCleanSuccess;  ///< every trial's
  /// The milestone levels of GroupStats::milestones: kMilestoneLevels (shares) for success,
  /// the env's return_milestones for return.
  std::vector<double> milestone_levels;
  std::vector<GroupStats> groups;
  std::vector<Improvement> improvements;  ///< each pair (X listed before Y) with held-out scores
  std::vector<double> profile_taus;
  std::vector<std::vector<core::ProfilePoint>> profiles;  ///< per group
  core::BootstrapOptions bootstrap;
};

/// The bootstrap of every report and comparison: seeded, so the numbers repeat.
inline core::BootstrapOptions report_bootstrap() { return {10000, 20211206, 0.95}; }

struct ExperimentConfig;
/// Where the run was submitted to Slurm and its job has left the queue, marks the trials that
/// did not finish as failed (a task killed by Slurm cannot write its own status).
void reconcile_with_slurm(const std::string& run_dir, const ExperimentConfig& e,
                          std::vector<TrialScores>& trials);

/// Groups are the distinct TrialScores::group values in order of first appearance. The trials
/// must share one headline (an Error names the groups otherwise); the probability of
/// improvement and the performance profiles are on it (profile thresholds: 0 to 1 for
/// success, 101 points over the scores' range for return). Milestones: kMilestoneLevels of the
/// success curve, or `return_milestones` (envs::EnvSpec) of the return curve.
ComparisonStats compare_groups(const std::vector<TrialScores>& trials,
                               const core::BootstrapOptions& bootstrap,
                               const std::vector<double>& return_milestones = {});

/// "83.9 [82.3, 85.6]"-style cells (percent) and the tables: the headline table and the
/// probability of improvement, in markdown.
std::string headline_table_md(const ComparisonStats& stats);
std::string improvement_table_md(const ComparisonStats& stats);
/// Where the policies fail: per group the held-out tasks without a forced collision by how
/// they ended; "" where no group's env can tell which collisions are forced.
std::string failure_table_md(const ComparisonStats& stats);

/// The bands of start margin (GoalEnv::start_margin, in env steps) the margin table splits the
/// held-out tasks into: a forced collision (-1), then from_steps to to_steps; the last band is
/// "from_steps or more", the max_steps the margins are computed with.
struct MarginBand {
  int from_steps, to_steps;
};
inline const std::vector<MarginBand> kMarginBands = {{-1, -1}, {0, 2}, {3, 11}, {12, 12}};
inline constexpr int kMarginMaxSteps = 12;

/// Where on the held-out tasks the policies fail, by how tight the start is: per band the
/// number of tasks, per group and band the clean success and collision, mean over the seeds.
struct MarginTable {
  struct Row {
    std::string group;
    int seeds = 0;
    std::vector<double> clean, collision;  ///< per band; NaN for a band without tasks
  };
  std::vector<int> tasks;  ///< per band
  std::vector<Row> rows;   ///< per group with held-out evaluations, in order of appearance
};
/// `margins`: one per test task (GoalEnv::start_margin with kMarginMaxSteps); trials whose
/// held-out evaluation has another number of tasks are left out. Empty (no bands) where the
/// env cannot tell a margin.
MarginTable margin_table(const std::vector<TrialScores>& trials,
                         const std::vector<std::optional<int>>& margins);
/// The table in markdown ("" when empty) and as CSV: algorithm,margin_from_steps,
/// margin_to_steps,tasks,seeds,clean_success_mean,collision_mean (to_steps empty: or more).
std::string margin_table_md(const MarginTable& table);
std::string margin_csv(const MarginTable& table);
/// Whether the seeds fail the same tasks: per group with two seeds or more, the held-out tasks
/// without a forced collision by how many of its seeds fail them (no clean arrival). Failures
/// spread over many tasks, each failed by one seed, are misses of single policies; a task every
/// seed fails is hard for the setting itself.
struct FailureAgreement {
  struct Row {
    std::string group;
    int seeds = 0;
    int tasks = 0;  ///< unforced held-out tasks
    /// Shares of those tasks that no seed, exactly one seed, two or more but not every seed
    /// (NaN with two seeds), and every seed fails.
    double none = 0, one = 0, several = 0, all = 0;
  };
  std::vector<Row> rows;  ///< in order of appearance
};
/// Trials without a held-out evaluation, or whose env cannot tell which collisions are forced,
/// are left out; a group whose seeds were evaluated on different numbers of tasks is left out.
FailureAgreement failure_agreement(const std::vector<TrialScores>& trials);
/// The table in markdown ("" without rows).
std::string failure_agreement_md(const FailureAgreement& agreement);
/// Path length against a reference controller's (the map-aware planner's): per group, on the
/// held-out tasks that a trial and the reference both fly cleanly, the mean of the trial's
/// episode length over the reference's, then mean (min-max) over the seeds. The UAV flies at
/// a constant horizontal speed, so a ratio of episode lengths is a ratio of path lengths.
/// Trials whose held-out evaluation has another number of tasks than the reference's are left
/// out, and so are trials with no task both fly cleanly.
struct PathRatioTable {
  std::string reference;  ///< the reference controller's name
  struct Row {
    std::string group;
    int seeds = 0;
    double tasks = 0;  ///< the tasks both fly cleanly, mean over seeds
    double mean = 0, min = 0, max = 0;
  };
  std::vector<Row> rows;
};
PathRatioTable path_ratio_table(const std::vector<TrialScores>& trials, const HeldOut& reference,
                                const std::string& reference_name);
/// The table in markdown ("" without rows).
std::string path_ratio_md(const PathRatioTable& table);
/// Notes on what the intervals can and cannot say with these seeds.
std::string interval_notes_md(const ComparisonStats& stats);
/// The same as CSV: one row per group (summary.csv's columns after `prefix_columns`), one per
/// pair (improvement.csv), one per group and threshold (profile.csv).
/// Ranked by success or return, the header and row end with the headline's columns
/// (test_score_iqm ... final_score_max, and for return steps_to_return_<level>_mean,
/// reached_return_<level> per milestone); ranked by clean success they are the clean ones.
std::string group_csv_header(const ComparisonStats& stats);
std::string group_csv_row(const GroupStats& g, const ComparisonStats& stats);
std::string improvement_csv(const ComparisonStats& stats);
std::string profile_csv(const ComparisonStats& stats);

}  // namespace sacher::experiments
