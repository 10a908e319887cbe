#pragma once
// Environments by name, from the `env` mapping of an experiment file.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sacher/core/config.h"
#include "sacher/envs/goal_env.h"

namespace sacher::envs {

/// One environment make_env can build: its name (the `env.name` key), a line on what it is,
/// and its factory, which reads the env's own keys from the mapping.
struct EnvEntry {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<GoalEnv>(core::Config& node)> make;
};
/// The registration table, the first entry the default: each environment declared once.
const std::vector<EnvEntry>& env_registry();
/// The environment names make_env knows, in the table's order.
std::vector<std::string> env_names();
/// Builds the environment named by `name` in `node` ("uav" by default) with its keys.
std::unique_ptr<GoalEnv> make_env(core::Config& node);

/// Checks an environment against the GoalEnv contract over `episodes` random-action
/// episodes: sizes, finite values, step reward == compute_reward and terminated ==
/// compute_terminated for the reached state, batched == row by row, truncation only at
/// max_steps, same seed -> same episode, step after the end refused, and, unless the spec says
/// the reward reads the observation (reward_reads_observation), the goals alone give the
/// reward. An env with goal_dim 0 (no goal to relabel) is checked without the compute_reward /
/// compute_terminated comparisons.
/// Returns the problems found (empty when none).
std::vector<std::string> check_env(GoalEnv& env, uint64_t seed, int episodes = 5);

}  // namespace sacher::envs
