#pragma once
// Replay storage and minibatches (torch-free). See replay_storage.h and samplers.h.
#include <cstddef>
#include <vector>

namespace sacher::core {

/// A minibatch as contiguous row-major float arrays, reused between samples (no allocation
/// once sized). Network inputs are [observation, desired_goal].
struct Batch {
  int size = 0;
  int obs_dim = 0;
  int goal_dim = 0;
  int action_dim = 0;
  std::vector<float> obs_goal;       ///< [size, obs_dim + goal_dim]
  std::vector<float> action;         ///< [size, action_dim], agent units in [-1, 1]
  std::vector<float> reward;         ///< [size]
  std::vector<float> next_obs_goal;  ///< [size, obs_dim + goal_dim], same goal as obs_goal
  std::vector<float> done;           ///< [size], 1 when terminated (never for truncation)
  /// [size] per-row discount of the bootstrap term (gamma^m for an m-step row, samplers.h),
  /// or empty: the agent's gamma for every row (one-step returns). resize() empties it.
  std::vector<float> discount;

  /// Sizes every array for `batch_size` rows.
  void resize(int batch_size, int obs, int goal, int act) {
    size = batch_size;
    obs_dim = obs;
    goal_dim = goal;
    action_dim = act;
    obs_goal.resize(static_cast<size_t>(size) * (obs + goal));
    next_obs_goal.resize(static_cast<size_t>(size) * (obs + goal));
    action.resize(static_cast<size_t>(size) * act);
    reward.resize(size);
    done.resize(size);
    discount.clear();
  }
};

}  // namespace sacher::core
