#pragma once
// A small fake goal environment and helpers for the replay tests.
//
// Observation [x, y, z], achieved goal [x, y], goal [gx, gy], action [ax, ay]. The reward
// needs both the next achieved goal and the next observation:
//   reward = -(|achieved - goal| > 0.1) - 0.001 z,  terminated = |achieved - goal| <= 0.1 or z <= 0
// so a relabeller that passes the wrong array gives a different number.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "sacher/core/replay_storage.h"
#include "sacher/core/rng.h"
#include "sacher/core/samplers.h"

namespace sacher::replay_test {

using core::EpisodeData;
using core::GoalFunctions;
using core::ReplayDims;
using core::Rng;

constexpr int kObs = 3, kGoal = 2, kAct = 2;
constexpr float kGoalRadius = 0.1f;
inline const ReplayDims kDims{kObs, kGoal, kAct};

inline float fake_distance(const float* achieved, const float* goal) {
  return std::hypot(achieved[0] - goal[0], achieved[1] - goal[1]);
}
inline float fake_reward(const float* next_obs, const float* achieved, const float* goal) {
  return -(fake_distance(achieved, goal) > kGoalRadius ? 1.0f : 0.0f) - 0.001f * next_obs[2];
}
inline uint8_t fake_terminated(const float* next_obs, const float* achieved, const float* goal) {
  return fake_distance(achieved, goal) <= kGoalRadius || next_obs[2] <= 0.0f ? 1 : 0;
}

/// The fake env's batched goal functions; counts calls and rows.
struct FakeGoalFunctions {
  int reward_calls = 0, terminated_calls = 0;
  int last_reward_rows = 0, last_terminated_rows = 0;

  GoalFunctions bind() {
    GoalFunctions f;
    f.reward = [this](const float* next_obs, const float* achieved, const float* goal, int n,
                      float* reward) {
      ++reward_calls;
      last_reward_rows = n;
      for (int i = 0; i < n; ++i) {
        reward[i] = fake_reward(next_obs + i * kObs, achieved + i * kGoal, goal + i * kGoal);
      }
    };
    f.terminated = [this](const float* next_obs, const float* achieved, const float* goal, int n,
                          uint8_t* terminated) {
      ++terminated_calls;
      last_terminated_rows = n;
      for (int i = 0; i < n; ++i) {
        terminated[i] =
            fake_terminated(next_obs + i * kObs, achieved + i * kGoal, goal + i * kGoal);
      }
    };
    return f;
  }
};

/// A random-walk episode of `length` steps in [0, 1]^2 descending from z = 1; the goal is far
/// from the walk so the original reward is -1 - 0.001 z; the last step is truncated (or
/// terminated, with `terminate_at_end`). `single_goal` stores desired_goal as [goal_dim].
inline EpisodeData make_episode(int length, Rng& rng, bool single_goal = false,
                                bool terminate_at_end = false) {
  EpisodeData e;
  float x = static_cast<float>(core::uniform01(rng)), y = static_cast<float>(core::uniform01(rng));
  const float goal[kGoal] = {5.0f + static_cast<float>(core::uniform01(rng)),
                             5.0f + static_cast<float>(core::uniform01(rng))};
  for (int t = 0; t < length; ++t) {
    const float obs[kObs] = {x, y, 1.0f - static_cast<float>(t) / (length + 1)};
    const float action[kAct] = {static_cast<float>(core::uniform(rng, -1, 1)),
                                static_cast<float>(core::uniform(rng, -1, 1))};
    x += 0.05f * action[0];
    y += 0.05f * action[1];
    // z stays above 0, so only arrival terminates (or terminate_at_end).
    const float next_obs[kObs] = {x, y, 1.0f - static_cast<float>(t + 1) / (length + 1)};
    const float achieved[kGoal] = {x, y};
    const bool last = t == length - 1;
    const bool terminated = fake_terminated(next_obs, achieved, goal) || (last && terminate_at_end);
    e.add_step(kDims, obs, action, fake_reward(next_obs, achieved, goal), next_obs, achieved, goal,
               terminated, last && !terminated);
  }
  if (single_goal) e.desired_goal.resize(kGoal);
  return e;
}

/// Wilson-Hilferty approximation of the chi-square quantile at upper tail 1e-4.
inline double chi_square_critical(int degrees_of_freedom) {
  constexpr double kZ = 3.719;  // standard normal upper 1e-4 quantile
  const double k = degrees_of_freedom;
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + kZ * std::sqrt(a), 3.0);
}

/// Pearson's statistic for observed counts against expected counts.
inline double chi_square(const std::vector<double>& observed, const std::vector<double>& expected) {
  double sum = 0.0;
  for (size_t i = 0; i < observed.size(); ++i) {
    sum += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
  }
  return sum;
}

/// The goal part of row `row` of a batch's obs_goal.
inline const float* batch_goal(const core::Batch& b, int row) {
  return b.obs_goal.data() + static_cast<size_t>(row) * (b.obs_dim + b.goal_dim) + b.obs_dim;
}

}  // namespace sacher::replay_test
