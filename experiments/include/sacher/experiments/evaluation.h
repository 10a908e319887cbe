#pragma once
// Evaluation: the fixed and held-out task sets, flying a policy on them, and a TorchScript
// policy file as a policy. Used by the trainer (every epoch, and the final policy), the report,
// the tracking stage and `sacher eval`.
#include <functional>
#include <string>
#include <vector>

#include "sacher/envs/goal_env.h"

namespace sacher::experiments {

/// A policy acting on one raw input row: obs_goal [obs_dim + goal_dim] -> action
/// [action_dim] in agent units [-1, 1].
using PolicyFn = std::function<void(const float* obs_goal, float* action)>;

/// Averages over evaluation episodes (fractions in [0, 1]).
struct EvalStats {
  double success = 0;        ///< episodes that reached the goal
  double collision = 0;      ///< episodes with any collision
  double clean_success = 0;  ///< success without any collision
  double mean_return = 0;
  double final_distance = 0;  ///< goal distance at the episode's end
  double length = 0;          ///< steps
};

/// One flown episode, for Fig. 3 and the tracking stage.
struct RolloutPath {
  envs::Task task;
  std::vector<std::vector<double>> states;  ///< per step from the start: x, y, z, psi (unwrapped)
  std::vector<float> goal;
  bool success = false;
  bool collision = false;
  int length = 0;             ///< steps flown
  double episode_return = 0;  ///< sum of the env's rewards
};

/// `n` tasks drawn from `seed` with the environment's own rules (the fixed evaluation set).
std::vector<envs::Task> evaluation_tasks(const envs::GoalEnv& env, uint64_t seed, int n);

/// Runs one episode per task with `policy`; fills `paths` (one per task) when not null.
EvalStats evaluate(envs::GoalEnv& env, const std::vector<envs::Task>& tasks, const PolicyFn& policy,
                   std::vector<RolloutPath>* paths = nullptr);

/// The policy in a TorchScript file as a PolicyFn in agent units.
PolicyFn load_policy_fn(const std::string& policy_path, const envs::EnvSpec& spec);

}  // namespace sacher::experiments
