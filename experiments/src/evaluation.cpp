#include "sacher/experiments/evaluation.h"

#include <algorithm>
#include <memory>
#include <vector>

#include "sacher/agents/policy_file.h"
#include "sacher/core/check.h"
#include "sacher/core/rng.h"

namespace sacher::experiments {

namespace {

std::vector<double> as_vector(const envs::PathState& state) { return {state.begin(), state.end()}; }

void copy_obs_goal(const envs::GoalObs& o, std::vector<float>& out) {
  out.clear();
  out.insert(out.end(), o.observation.begin(), o.observation.end());
  out.insert(out.end(), o.desired_goal.begin(), o.desired_goal.end());
}

}  // namespace

std::vector<envs::Task> evaluation_tasks(const envs::GoalEnv& env, uint64_t seed, int n) {
  core::Rng rng(core::derive_seed(seed, "evaluation"));
  std::vector<envs::Task> tasks;
  for (int i = 0; i < n; ++i) tasks.push_back(env.sample_task(rng));
  return tasks;
}

EvalStats evaluate(envs::GoalEnv& env, const std::vector<envs::Task>& tasks, const PolicyFn& policy,
                   std::vector<RolloutPath>* paths) {
  EvalStats stats;
  const auto& spec = env.spec();
  std::vector<float> input;
  std::vector<float> action(spec.action_dim);
  for (const auto& task : tasks) {
    const envs::GoalObs& start = env.reset(task);
    copy_obs_goal(start, input);
    RolloutPath path;
    if (paths) {
      path.task = task;
      path.goal = start.desired_goal;
      path.states.push_back(as_vector(env.path_state()));
    }
    bool success = false, collision = false;
    double ret = 0, distance = 0;
    int length = 0;
    for (;;) {
      policy(input.data(), action.data());
      const envs::StepResult& r = env.step(action.data());
      ++length;
      ret += r.reward;
      success = success || r.info.success;
      collision = collision || r.info.collision;
      distance = r.info.distance;
      if (paths) path.states.push_back(as_vector(env.path_state()));
      if (r.terminated || r.truncated) break;
      copy_obs_goal(r.obs, input);
    }
    stats.success += success;
    stats.collision += collision;
    stats.clean_success += success && !collision;
    stats.mean_return += ret;
    stats.final_distance += distance;
    stats.length += length;
    if (paths) {
      path.success = success;
      path.collision = collision;
      path.length = length;
      path.episode_return = ret;
      paths->push_back(std::move(path));
    }
  }
  const double n = std::max<size_t>(tasks.size(), 1);
  stats.success /= n, stats.collision /= n, stats.clean_success /= n;
  stats.mean_return /= n, stats.final_distance /= n, stats.length /= n;
  return stats;
}

PolicyFn load_policy_fn(const std::string& policy_path, const envs::EnvSpec& spec) {
  auto policy = std::make_shared<agents::PolicyFile>(policy_path);
  // A policy of the env's state alone (trained on a fixed map) flies an env whose observation
  // adds the map: it is fed the state columns and the goal.
  const bool state_only = spec.state_dim > 0 && policy->obs_dim() == spec.state_dim;
  SACHER_CHECK(
      policy->env_id() == spec.id && (policy->obs_dim() == spec.obs_dim || state_only) &&
          policy->goal_dim() == spec.goal_dim && policy->action_dim() == spec.action_dim,
      policy_path << ": the policy is for " << policy->env_id() << " (" << policy->obs_dim() << "+"
                  << policy->goal_dim() << " inputs, " << policy->action_dim()
                  << " actions), the environment is " << spec.id << " (" << spec.obs_dim << "+"
                  << spec.goal_dim << " inputs"
                  << (spec.state_dim > 0 ? ", or " + std::to_string(spec.state_dim) + "+" +
                                               std::to_string(spec.goal_dim) + " without its map"
                                         : "")
                  << ", " << spec.action_dim << " actions)");
  const std::vector<float> scale = spec.action_scale;
  const int obs_dim = spec.obs_dim, goal_dim = spec.goal_dim;
  const int state_dim = state_only ? spec.state_dim : 0;
  std::vector<float> row(static_cast<size_t>(state_dim + goal_dim));  // the state-only input
  return [policy, scale, obs_dim, goal_dim, state_dim, row](const float* in, float* out) mutable {
    if (state_dim > 0) {
      std::copy(in, in + state_dim, row.begin());
      std::copy(in + obs_dim, in + obs_dim + goal_dim, row.begin() + state_dim);
      policy->act(row.data(), 1, out);
    } else {
      policy->act(in, 1, out);
    }
    // The file returns environment actions; the env takes agent units and scales them.
    for (size_t i = 0; i < scale.size(); ++i) out[i] /= scale[i];
  };
}

}  // namespace sacher::experiments
