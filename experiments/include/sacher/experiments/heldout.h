#pragma once
// The held-out evaluation of a trial's final policy: one episode on each task of the test set
// (evaluation.validation_episodes tasks drawn from evaluation.validation_seed, apart from the fixed
// tasks the curve is measured on). Written by the trial when it ends, by the report for a trial
// that lacks it, and read by report and compare:
//   <trial>/heldout.csv    one row per task: task,success,collision,collision_forced,length,return
//   <trial>/heldout.yaml   epoch, seed, episodes, the counts and their 95 % Wilson intervals
// `sacher eval <policy> --test-set` flies the same tasks.
#include <optional>
#include <string>
#include <vector>

#include "sacher/envs/goal_env.h"
#include "sacher/experiments/evaluation.h"
#include "sacher/experiments/experiment_config.h"

namespace sacher::experiments {

/// One test task's episode.
struct TaskOutcome {
  bool success = false;
  bool collision = false;
  std::optional<bool>
      collision_forced;  ///< GoalEnv::collision_forced; nullopt where the env cannot tell
  int length = 0;
  double episode_return = 0;
  bool clean() const { return success && !collision; }
  /// The task's figure for `headline`: 1 / 0 for clean success and success, else the return.
  double score(envs::Headline headline) const;
};

/// The outcomes on a task set and what they add up to.
struct HeldOut {
  int epoch = 0;      ///< the epochs the policy had trained when it was evaluated
  uint64_t seed = 0;  ///< the task seed
  std::vector<TaskOutcome> tasks;

  double share(bool (*pick)(const TaskOutcome&)) const;
  double success() const;
  double collision() const;
  double clean_success() const;
  double mean_return() const;  ///< NaN without tasks
  /// The policy's figure for `headline` (envs::EnvSpec::headline): the mean of the tasks' scores.
  double score(envs::Headline headline) const;
  /// The share of tasks whose collision is forced; NaN where the env cannot tell.
  double forced() const;
  /// The share of the tasks without a forced collision for which `pick` holds; NaN where the
  /// env cannot tell which collisions are forced, or where every one is.
  double share_unforced(bool (*pick)(const TaskOutcome&)) const;
  /// Clean success on the tasks without a forced collision; NaN where the env cannot tell.
  double clean_success_unforced() const;
};

/// The validation set: evaluation.validation_episodes tasks drawn from
/// evaluation.validation_seed (what heldout.csv holds).
std::vector<envs::Task> validation_tasks(const envs::GoalEnv& env, const EvalConfig& evaluation);
/// The test split: evaluation.test_split_episodes tasks drawn from evaluation.test_split_seed
/// (what test_split.csv holds).
std::vector<envs::Task> test_split_tasks(const envs::GoalEnv& env, const EvalConfig& evaluation);
/// The one rule for whether a held-out file is current: it holds the final policy of `epoch`,
/// flown on each of the `episodes` tasks drawn from `seed`. The trial, the report and
/// `sacher report --test-split` all decide by it.
bool held_out_current(const std::optional<HeldOut>& held, int epoch, uint64_t seed, int episodes);

/// Flies `policy` once on each task and asks the env which tasks force a collision.
HeldOut evaluate_held_out(envs::GoalEnv& env, const std::vector<envs::Task>& tasks,
                          const PolicyFn& policy, int epoch, uint64_t seed);

/// Writes <name>.csv and <name>.yaml into `trial_dir` atomically ("heldout": the final
/// policy.pt; "heldout_stochastic": SAC's stochastic policy, sampled).
void write_held_out(const std::string& trial_dir, const HeldOut& result,
                    const std::string& name = "heldout");
/// Reads them back; nullopt when the trial has none. Throws Error naming a malformed file.
std::optional<HeldOut> read_held_out(const std::string& trial_dir,
                                     const std::string& name = "heldout");

/// A reference controller (GoalEnv::reference_controllers) on the held-out test tasks and on
/// the fixed evaluation tasks of the curve.
struct ReferenceResult {
  std::string name, description;
  HeldOut test;
  EvalStats fixed;
};

/// Every reference controller the env offers, each made with seed 0, on the test tasks and on
/// the fixed tasks. `forced` (optional, one per test task) saves the forced-collision search.
std::vector<ReferenceResult> evaluate_references(envs::GoalEnv& env,
                                                 const std::vector<envs::Task>& test_tasks,
                                                 uint64_t test_seed,
                                                 const std::vector<envs::Task>& fixed_tasks);

/// reference.csv: controller,tasks (test | fixed),episodes,success,collision,clean_success,
/// clean_success_ci_lo,clean_success_ci_hi,clean_success_unforced, and for an env not ranked by
/// clean success, mean_return.
std::string reference_csv(const std::vector<ReferenceResult>& references,
                          envs::Headline headline = envs::Headline::kCleanSuccess);
/// The markdown table of the same: the success columns, or for an env ranked by return
/// (envs::Headline::kReturn) the mean return and its spread over the tasks.
std::string reference_table_md(const std::vector<ReferenceResult>& references,
                               envs::Headline headline = envs::Headline::kCleanSuccess);

/// The held-out summary as the report and `sacher eval` print it: success, collision and
/// clean success with their Wilson intervals, the forced share and clean success elsewhere.
/// For an env ranked by return: the mean return, its standard deviation over the tasks and a
/// 95 % interval of the mean (normal approximation), and success.
std::string held_out_line(const HeldOut& result,
                          envs::Headline headline = envs::Headline::kCleanSuccess);

}  // namespace sacher::experiments
