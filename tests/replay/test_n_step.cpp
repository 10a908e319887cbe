// n-step returns (samplers.h, NStepConfig): every sampled row against a direct computation
// from the episodes as they were added: the discounted sum of the env's rewards for the row's
// goal (stored or relabelled), cut at the episode's end and at the first terminal step for
// that goal, the per-row discount gamma^m and the observation m steps later.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "replay_test_util.h"
#include "sacher/core/check.h"

namespace sacher::replay_test {
namespace {

using core::Batch;
using core::Error;
using core::HerConfig;
using core::HerRelabeller;
using core::HerSampler;
using core::HerStrategy;
using core::NStepConfig;
using core::ReplayStorage;
using core::UniformSampler;

struct Expected {
  double reward = 0, discount = 1;
  bool done = false;
  int last_step = 0;
};

// The n-step row for step t of `e` with goal `goal`; `stored` uses the episode's own rewards.
Expected direct_n_step(const EpisodeData& e, int t, const float* goal, bool stored,
                       const NStepConfig& config) {
  Expected x;
  for (int j = 0; j < config.n && t + j < e.length(); ++j) {
    const int s = t + j;
    const float* next_obs = e.next_obs.data() + s * kObs;
    const float* achieved = e.next_achieved_goal.data() + s * kGoal;
    const float r = stored ? e.reward[s] : fake_reward(next_obs, achieved, goal);
    x.done = stored ? e.terminated[s] != 0 : fake_terminated(next_obs, achieved, goal) != 0;
    x.reward += x.discount * r;
    x.discount *= config.gamma;
    x.last_step = s;
    if (x.done) break;
  }
  return x;
}

std::vector<EpisodeData> fill(ReplayStorage& storage, int count, Rng& rng) {
  std::vector<EpisodeData> episodes;
  for (int n = 0; n < count; ++n) {
    const int length = 2 + static_cast<int>(core::uniform_index(rng, 12));
    episodes.push_back(make_episode(length, rng, false, /*terminate_at_end=*/n % 3 == 0));
    storage.add_episode(episodes.back());
  }
  return episodes;
}

void expect_rows_match(const Batch& batch, const ReplayStorage& storage,
                       const std::vector<EpisodeData>& episodes, const std::vector<int64_t>& slots,
                       const std::vector<int>* goal_steps, const NStepConfig& config,
                       int& cut_by_terminal, int& cut_by_end, int& full) {
  ASSERT_EQ(batch.discount.size(), static_cast<size_t>(batch.size));
  for (int i = 0; i < batch.size; ++i) {
    const int64_t slot = slots[i];
    const EpisodeData& e = episodes[storage.episode_id(slot)];
    const int t = storage.step_index(slot);
    const bool stored = goal_steps == nullptr || (*goal_steps)[i] < 0;
    const float* goal = batch_goal(batch, i);
    if (!stored) {
      const float* from = e.next_achieved_goal.data() + (*goal_steps)[i] * kGoal;
      ASSERT_EQ(goal[0], from[0]);
      ASSERT_EQ(goal[1], from[1]);
    }
    const Expected x = direct_n_step(e, t, goal, stored, config);
    const int m = x.last_step - t + 1;
    ASSERT_NEAR(batch.reward[i], x.reward, 1e-5) << "row " << i << ", step " << t;
    ASSERT_EQ(batch.done[i], x.done ? 1.0f : 0.0f) << "row " << i;
    ASSERT_NEAR(batch.discount[i], std::pow(config.gamma, m), 1e-6) << "row " << i;
    const float* next_obs = batch.next_obs_goal.data() + i * (kObs + kGoal);
    for (int k = 0; k < kObs; ++k)
      ASSERT_EQ(next_obs[k], e.next_obs[x.last_step * kObs + k]) << "row " << i;
    // The goal part of the next input stays the row's goal.
    ASSERT_EQ(next_obs[kObs], goal[0]);
    ASSERT_EQ(next_obs[kObs + 1], goal[1]);
    if (m == config.n)
      ++full;
    else if (x.done)
      ++cut_by_terminal;
    else
      ++cut_by_end;
  }
}

TEST(NStep, UniformRowsSumTheStoredRewards) {
  Rng rng(31);
  ReplayStorage storage(kDims, 400);
  const std::vector<EpisodeData> episodes = fill(storage, 40, rng);
  const NStepConfig config{4, 0.9};
  UniformSampler sampler(config);
  Batch batch;
  int terminal = 0, end = 0, full = 0;
  for (int n = 0; n < 20; ++n) {
    sampler.sample(storage, 64, rng, batch);
    expect_rows_match(batch, storage, episodes, sampler.last_slots(), nullptr, config, terminal,
                      end, full);
  }
  EXPECT_GT(terminal, 0);
  EXPECT_GT(end, 0);
  EXPECT_GT(full, 0);
}

TEST(NStep, RelabelledRowsSumTheGoalFunctionsForTheirGoal) {
  Rng rng(32);
  ReplayStorage storage(kDims, 400);
  const std::vector<EpisodeData> episodes = fill(storage, 40, rng);
  for (HerStrategy strategy : {HerStrategy::kEpisode, HerStrategy::kFuture, HerStrategy::kFinal}) {
    const NStepConfig config{5, 0.95};
    FakeGoalFunctions fake;
    HerSampler sampler(HerConfig{strategy, 4}, fake.bind(), config);
    Batch batch;
    int terminal = 0, end = 0, full = 0;
    for (int n = 0; n < 20; ++n) {
      sampler.sample(storage, 64, rng, batch);
      ASSERT_EQ(fake.reward_calls, n + 1);  // one batched call per sample
      expect_rows_match(batch, storage, episodes, sampler.last_slots(), &sampler.last_goal_steps(),
                        config, terminal, end, full);
    }
    EXPECT_GT(terminal, 0) << core::her_strategy_name(strategy);
    EXPECT_GT(full, 0) << core::her_strategy_name(strategy);
  }
}

TEST(NStep, OneStepLeavesTheOneStepBatch) {
  Rng rng(33), rng_a(5), rng_b(5);
  ReplayStorage storage(kDims, 400);
  fill(storage, 30, rng);
  FakeGoalFunctions fake;
  HerSampler plain(HerConfig{HerStrategy::kFuture, 4}, fake.bind());
  HerSampler one_step(HerConfig{HerStrategy::kFuture, 4}, fake.bind(), NStepConfig{1, 0.9});
  Batch a, b;
  plain.sample(storage, 64, rng_a, a);
  one_step.sample(storage, 64, rng_b, b);
  EXPECT_TRUE(b.discount.empty());
  EXPECT_EQ(a.reward, b.reward);
  EXPECT_EQ(a.done, b.done);
  EXPECT_EQ(a.next_obs_goal, b.next_obs_goal);
}

TEST(NStep, BadSettingsAreNamed) {
  FakeGoalFunctions fake;
  try {
    UniformSampler sampler(NStepConfig{0, 0.99});
    FAIL() << "n = 0 accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("replay.n_step: expected a value >= 1, got 0"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(HerSampler(HerConfig{}, fake.bind(), NStepConfig{3, 1.5}), Error);
  // Stored HER copies are single steps: n-step sampling refuses them with the key to change.
  Rng rng(34);
  HerRelabeller relabeller(kDims, HerConfig{HerStrategy::kFuture, 4}, fake.bind());
  ReplayStorage storage(kDims, 500);
  EpisodeData expanded;
  relabeller.expand_episode(make_episode(10, rng), rng, expanded);
  storage.add_episode(expanded);
  UniformSampler sampler(NStepConfig{3, 0.99});
  Batch batch;
  try {
    sampler.sample(storage, 16, rng, batch);
    FAIL() << "expanded storage accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("her_variant: sampled"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sacher::replay_test
