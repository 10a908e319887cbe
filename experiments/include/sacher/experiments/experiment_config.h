#pragma once
// An experiment file: the environment, the algorithms (each a preset plus agent and replay
// keys), the seeds, the training schedule, evaluation, the runner, the report and the
// tracking stage. Trials are algorithms x seeds, numbered algorithm-major.
//
// Sweeps: a `variants` list turns each algorithm entry into one entry per variant that applies
// to it (trials = algorithms x variants x seeds). A variant is named overrides
//   {label: alpha_0.01, algorithms: [sac], set: {agent.learn_alpha: false, agent.initial_alpha:
//   0.01}}
// or a grid, one variant per combination, labelled key=value[,key=value]
//   {grid: {agent.exploration_noise: [0.1, 0.2, 0.3]}, algorithms: [ddpg]}
// Keys are paths inside an algorithm entry (agent.*, replay.*, train.*); `algorithms` scopes
// the variant (default: every entry), and an entry that no variant applies to runs as written.
// A key the algorithm does not have is an error: scope the variant to those that have it.
// The resolved config lists the expanded entries (name "sac+alpha_0.01", preset explicit).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sacher/agents/agent.h"
#include "sacher/core/config.h"
#include "sacher/core/samplers.h"
#include "sacher/envs/goal_env.h"

namespace sacher::experiments {

/// The run modes, parsed from their YAML names when the file is loaded (an unknown name is an
/// error listing the accepted ones).
enum class SamplerKind { kUniform, kHer };      ///< replay.sampler: uniform | her
enum class HerVariant { kStored, kSampled };    ///< replay.her_variant: stored | sampled
enum class Schedule { kPerEpisode, kPerStep };  ///< train.schedule: per_episode | per_step
enum class Launcher { kLocal, kSlurm };         ///< runner.launcher: local | slurm

/// A mode's YAML name, and the accepted names of its type, in the enum's order.
const char* mode_name(SamplerKind mode);
const char* mode_name(HerVariant mode);
const char* mode_name(Schedule mode);
const char* mode_name(Launcher mode);
/// The mode named `name` (e.g. a command-line --launcher); throws Error listing the names.
Launcher parse_launcher(const std::string& name);

/// How the trainer stores and samples experience.
struct ReplayConfig {
  SamplerKind sampler = SamplerKind::kUniform;
  core::HerConfig her;  ///< strategy (episode | future | final) and k
  HerVariant her_variant =
      HerVariant::kStored;     ///< stored (Algorithm 1: copies at episode end) or sampled
  int64_t capacity = 1000000;  ///< transitions (stored copies count)
  int n_step = 1;              ///< n-step returns (samplers.h), 1 = one-step (the paper)
};

/// The training schedule (paper: 1000 epochs x 50 episodes x 200 steps).
struct TrainConfig {
  int epochs = 1000;
  int episodes_per_epoch = 50;
  /// An env-step budget instead (SB3's total_timesteps, the zoo's n_timesteps, is epochs x
  /// steps_per_epoch): with steps_per_epoch > 0, epoch k (1-based) runs whole episodes until the
  /// trial has flown k * steps_per_epoch env steps, and episodes_per_epoch is not read. 0: off.
  int64_t steps_per_epoch = 0;
  Schedule schedule = Schedule::kPerEpisode;  ///< per_episode (Algorithm 1) or per_step
  int updates_per_episode = 50;               ///< gradient steps after each episode (per_episode)
  int updates_per_step = 1;                   ///< gradient steps after each env step (per_step)
  /// per_step: the updates come in rounds, every train_freq env steps (counted over the whole
  /// trial, across episodes), train_freq * updates_per_step of them; SB3's train_freq n with
  /// gradient_steps n is train_freq n, updates_per_step 1.
  int train_freq = 1;
  int64_t random_steps = 1000;     ///< first env steps act uniformly at random
  int64_t learning_starts = 1000;  ///< no updates before this many env steps
  int checkpoint_every = 10;       ///< epochs between checkpoints (and at the end)
  /// Learning-rate decay: every learning rate keeps its configured value for the first
  /// lr_decay_start of the epochs, then falls linearly to lr_final_scale times that value at
  /// the end of training; each epoch's updates use the scale at the epoch's start
  /// (lr_scale_at_epoch). 1: constant learning rates (Table 1).
  double lr_decay_start = 1.0;
  double lr_final_scale = 0.0;  ///< in [0, 1]
  int threads = 1;              ///< torch intra-op threads per trial
  bool tensorboard = true;      ///< TensorBoard event files in <trial>/tb, written every epoch
};

/// The learning-rate scale of the updates in epoch `epoch` (0-based) of train.epochs:
/// 1 while epoch / epochs <= lr_decay_start, then linear towards lr_final_scale at epochs.
double lr_scale_at_epoch(const TrainConfig& train, int epoch);

/// The three task splits of an experiment (uav-env.md, evaluation protocol), each drawn from
/// its own seed:
///   - the fixed tasks: every trial's curve, after each epoch (tuning reads them);
///   - the validation set: each final policy at the trial's end (heldout.csv); development
///     choices were made on it (it was called the held-out test set, evaluation.test_seed);
///   - the test split: each final policy once, by `sacher report --test-split`
///     (test_split.csv); the confirmatory figures, read by no choice.
struct EvalConfig {
  int episodes = 100;
  uint64_t seed = 20220614;        ///< draws the fixed tasks; the same for every trial
  double final_fraction = 0.1;     ///< "final" success = mean over the last fraction of epochs
  int validation_episodes = 1000;  ///< validation tasks, one episode each, at the trial's end
  uint64_t validation_seed = 1;    ///< draws the validation tasks (evaluation_tasks), != seed
  /// The test split's seed, fixed in docs/results.md before any policy was flown on it.
  uint64_t test_split_seed = 20261224;
  int test_split_episodes = 5000;
};

/// Reads an `evaluation` mapping: episodes, seed, final_fraction, validation_episodes,
/// validation_seed (the old names test_episodes and test_seed still read), test_split_seed,
/// test_split_episodes; the seeds must differ.
EvalConfig load_eval_config(core::Config& evaluation);

/// Local and cluster execution.
struct RunnerConfig {
  int workers = 0;  ///< parallel local trials; 0 = one per core
  Launcher launcher = Launcher::kLocal;
};

/// What the report draws and hands on.
struct ReportConfig {
  std::string best_algorithm;  ///< label whose best trial gives best_policy.pt (default: first)
  int paths = 4;               ///< start/goal pairs in Fig. 3
  bool plots = true;           ///< draw the figures with scripts/plot_*.py
};

/// One algorithm of the experiment (a variant of an entry counts as an algorithm of its own).
struct AlgorithmSpec {
  std::string label;   ///< folder and legend name, e.g. "sacher" or "sac+alpha_0.01"
  std::string preset;  ///< sacher | sac | ddpg | ddpg_her | td3 | td3_her
  agents::AgentConfig agent;
  ReplayConfig replay;
  TrainConfig train;  ///< the experiment's train keys with the entry's own `train` keys
};

/// One trial: an algorithm and a seed.
struct TrialSpec {
  int index = 0;
  const AlgorithmSpec* algorithm = nullptr;
  uint64_t seed = 0;
  std::string dir_name() const;  ///< "<label>/seed_<seed>"
};

/// A parsed, validated experiment.
struct ExperimentConfig {
  std::string name;
  std::string source;    ///< the file it came from
  std::string env_yaml;  ///< resolved `env` mapping, to rebuild the env anywhere
  std::vector<AlgorithmSpec> algorithms;
  std::vector<uint64_t> seeds;
  TrainConfig train;
  EvalConfig evaluation;
  RunnerConfig runner;
  ReportConfig report;
  bool tracking_enabled = false;
  int tracking_path = 0;      ///< which Fig. 3 path the tracking stage flies
  std::string tracking_yaml;  ///< resolved `tracking` mapping
  std::string slurm_yaml;     ///< resolved `runner.slurm` mapping
  std::string resolved_yaml;  ///< the whole resolved experiment

  /// A fresh environment as configured.
  std::unique_ptr<envs::GoalEnv> make_env() const;
  /// Every trial, algorithm-major.
  std::vector<TrialSpec> trials() const;
};

/// The preset names the `algorithms[].preset` key accepts.
std::vector<std::string> algorithm_presets();

/// The separator between an algorithm's name and its variant's label in the expanded label:
/// "sac" with variant "alpha_0.01" is "sac+alpha_0.01" (its trials: sac+alpha_0.01/seed_<k>).
inline constexpr char kVariantSeparator = '+';

/// Reads and validates an experiment file with "key.path=value" overrides; throws Error
/// naming the file, line and key for anything wrong (unknown keys included).
ExperimentConfig load_experiment(const std::string& path,
                                 const std::vector<std::string>& overrides = {});
/// Same from YAML text (`source` names it in messages).
ExperimentConfig parse_experiment(const std::string& yaml_text, const std::string& source,
                                  const std::vector<std::string>& overrides = {});

}  // namespace sacher::experiments
