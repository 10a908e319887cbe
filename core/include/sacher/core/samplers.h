#pragma once
// Minibatch samplers over a ReplayStorage (torch-free), and the HER relabeller.
//
// HER (Andrychowicz et al. 2017; the paper's Sec. 2.2 and Algorithm 1) replaces a
// transition's goal by a goal the episode actually achieved. Two variants:
//  - HerSampler relabels when a batch is sampled: each row, with probability k / (k + 1),
//    gets a goal drawn from its own episode (Stable-Baselines3's HerReplayBuffer);
//  - HerRelabeller::expand_episode stores, at the end of each episode, every transition and
//    k relabelled copies of it (the paper's Algorithm 1); a UniformSampler then samples them.
// Either way the relabelled fraction is k / (k + 1). A goal is the *next* achieved goal of
// a step (the achieved goal of the state the step reached, where the reward is computed), so
// the visited states goals are drawn from are s_1 ... s_T (s_0's achieved goal is not
// stored, as in Stable-Baselines3). Relabelled rewards and terminal flags come from
// GoalFunctions, one batched call per batch (or per expanded episode).
//
// Batch rows are [observation, goal] and [next observation, goal]; done = terminated only
// (a time limit never stops bootstrapping). A sampler allocates nothing once its batch
// size has been seen. All randomness comes from the Rng passed in, so the same storage and
// generator state give the same batch.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sacher/core/replay.h"
#include "sacher/core/replay_storage.h"
#include "sacher/core/rng.h"

namespace sacher::core {

/// The environment's pure batched reward and termination, bound by the trainer to a GoalEnv.
/// next_obs: [n, obs_dim], next_achieved, goal: [n, goal_dim], reward, terminated: [n].
struct GoalFunctions {
  std::function<void(const float* next_obs, const float* next_achieved, const float* goal, int n,
                     float* reward)>
      reward;
  std::function<void(const float* next_obs, const float* next_achieved, const float* goal, int n,
                     uint8_t* terminated)>
      terminated;
};

/// Where relabelled goals come from, for a transition at step t of an episode of T steps.
enum class HerStrategy {
  kEpisode,  ///< next achieved goal of a step drawn uniformly from [0, T) (the paper's default)
  kFuture,   ///< next achieved goal of a step drawn uniformly from [t, T) (includes t)
  kFinal,    ///< next achieved goal of step T - 1
};

/// "episode", "future" or "final" to a strategy; throws Error naming the choices otherwise.
HerStrategy parse_her_strategy(const std::string& name);
/// The strategy's name as parse_her_strategy reads it.
std::string her_strategy_name(HerStrategy strategy);

/// HER settings shared by both variants.
struct HerConfig {
  HerStrategy strategy = HerStrategy::kEpisode;
  int k = 4;  ///< additional goals per transition (the paper's m); relabelled fraction k/(k+1)
};

/// n-step returns (Sutton & Barto 7.1; Rainbow, D4PG). For a row at step t of its episode
/// with goal g (stored or relabelled) the sampler writes
///   reward   = sum_{j < m} gamma^j r(t + j, g),  done = terminated(t + m - 1, g),
///   discount = gamma^m,  next observation = that of step t + m - 1,
/// where m <= n stops early at the episode's end and at the first step that is terminal for g.
/// Rewards and terminal flags for relabelled goals come from GoalFunctions (the env's own
/// batched functions), for stored goals from the storage. n = 1 leaves the one-step batch
/// (Batch::discount empty). No off-policy correction is applied, as in Rainbow and D4PG.
struct NStepConfig {
  int n = 1;
  double gamma = 0.99;  ///< must equal the agent's gamma
};

/// Throws Error unless n >= 1 and gamma in [0, 1].
void check_n_step(const NStepConfig& config);

/// Fills a Batch from a ReplayStorage.
class Sampler {
 public:
  virtual ~Sampler() = default;
  /// Fills `batch` (resized to batch_size rows) from `storage` with `rng`; throws Error when
  /// the storage holds no complete episode or batch_size < 1.
  virtual void sample(const ReplayStorage& storage, int batch_size, Rng& rng, Batch& batch) = 0;
  /// Storage slot of each row of the last batch: [batch_size].
  const std::vector<int64_t>& last_slots() const { return slots_; }

 protected:
  /// For n > 1: rewrites reward, done, discount and the next observation of every row of
  /// `batch` as n-step rows (NStepConfig); relabelled[i] says whether row i's goal differs
  /// from its stored one (then `functions` gives its rewards).
  void write_n_step(const ReplayStorage& storage, const std::vector<uint8_t>& relabelled,
                    const GoalFunctions* functions, Batch& batch);

  std::vector<int64_t> slots_;
  NStepConfig n_step_;
  std::vector<uint8_t> relabelled_;  // [batch], 1 for rows with a relabelled goal

 private:
  // Steps of relabelled rows gathered for one batched call of the goal functions.
  std::vector<int64_t> step_slots_;
  std::vector<float> step_next_obs_, step_achieved_, step_goal_, step_reward_;
  std::vector<uint8_t> step_terminated_;
  std::vector<int> first_step_;  // [batch + 1], row i's steps start at first_step_[i]
  std::vector<int> her_index_;   // [steps], index into the batched call, or -1 (stored goal)
};

/// Rows drawn uniformly (with replacement) from the live transitions, as stored; one 64-bit
/// draw of `rng` per row.
class UniformSampler : public Sampler {
 public:
  /// n-step rows need plain episodes (rows_per_step 1): sample() refuses expanded storages.
  explicit UniformSampler(NStepConfig n_step = {});
  void sample(const ReplayStorage& storage, int batch_size, Rng& rng, Batch& batch) override;
};

/// Uniform transitions, each relabelled with probability k / (k + 1) (relabel when sampled);
/// two 64-bit draws of `rng` per row (the row; the relabel choice and goal step).
/// Refuses storages of expanded episodes (they are relabelled already).
class HerSampler : public Sampler {
 public:
  /// Throws Error when k < 0, a function is missing or n_step is out of range.
  HerSampler(HerConfig config, GoalFunctions functions, NStepConfig n_step = {});
  void sample(const ReplayStorage& storage, int batch_size, Rng& rng, Batch& batch) override;
  /// For each row of the last batch, the episode step whose next achieved goal became the
  /// goal, or -1 when the row kept its stored goal: [batch_size].
  const std::vector<int>& last_goal_steps() const { return goal_steps_; }
  const HerConfig& config() const { return config_; }

 private:
  HerConfig config_;
  GoalFunctions functions_;
  std::vector<int> goal_steps_;
  std::vector<int64_t> goal_slots_;  // [batch], slot of each row's relabelled goal
  // Relabelled rows gathered for one batched call of the goal functions.
  std::vector<int> her_rows_;                // [n_her], batch row of each relabelled row
  std::vector<float> scratch_next_obs_;      // [n_her, obs_dim]
  std::vector<float> scratch_achieved_;      // [n_her, goal_dim]
  std::vector<float> scratch_goal_;          // [n_her, goal_dim]
  std::vector<float> scratch_reward_;        // [n_her]
  std::vector<uint8_t> scratch_terminated_;  // [n_her]
};

/// The paper's Algorithm 1: an episode becomes its transitions plus k relabelled copies each.
class HerRelabeller {
 public:
  /// Throws Error when k < 0 or a function is missing.
  HerRelabeller(ReplayDims dims, HerConfig config, GoalFunctions functions);
  /// Writes into `out` T * (k + 1) rows: rows [0, T) are the episode's steps as they are,
  /// row T + t k + j (j in [0, k)) is the j-th copy of step t with a relabelled goal and the
  /// reward and terminated flag GoalFunctions give for it (truncated is kept);
  /// out.rows_per_step = k + 1. `episode` must be a plain episode (rows_per_step 1). Goals
  /// are drawn with replacement, one 64-bit draw of `rng` per copy. (Algorithm 1 interleaves
  /// originals and copies; the order within an episode does not matter to uniform sampling.)
  void expand_episode(const EpisodeData& episode, Rng& rng, EpisodeData& out);
  /// For each row of the last expansion, the episode step whose next achieved goal became the
  /// goal, or -1 for the originals: [T * (k + 1)].
  const std::vector<int>& last_goal_steps() const { return goal_steps_; }
  const HerConfig& config() const { return config_; }

 private:
  ReplayDims dims_;
  HerConfig config_;
  GoalFunctions functions_;
  std::vector<int> goal_steps_;
};

}  // namespace sacher::core
