// HER: goals from the own episode (also across the ring end), the three strategies, the
// relabelled fraction and rewards of both variants, and no allocation per sample.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "replay_test_util.h"
#include "sacher/core/check.h"

// Counts heap allocations so a test can assert that sampling allocates nothing. (GCC warns
// that free() meets operator new once these are inlined; they are a matched pair here.)
namespace {
std::atomic<long> g_allocations{0};
}  // namespace
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace sacher::replay_test {
namespace {

using core::Batch;
using core::Error;
using core::HerConfig;
using core::HerRelabeller;
using core::HerSampler;
using core::HerStrategy;
using core::ReplayStorage;
using core::UniformSampler;

const HerStrategy kStrategies[] = {HerStrategy::kEpisode, HerStrategy::kFuture,
                                   HerStrategy::kFinal};

// Fills `storage` with `count` random episodes of 3..20 steps; returns them by id.
std::vector<EpisodeData> fill(ReplayStorage& storage, int count, Rng& rng) {
  std::vector<EpisodeData> episodes;
  for (int n = 0; n < count; ++n) {
    episodes.push_back(make_episode(3 + static_cast<int>(core::uniform_index(rng, 18)), rng));
    storage.add_episode(episodes.back());
  }
  return episodes;
}

TEST(HerStrategy, ParsesNames) {
  for (HerStrategy s : kStrategies)
    EXPECT_EQ(core::parse_her_strategy(core::her_strategy_name(s)), s);
  EXPECT_THROW(core::parse_her_strategy("futur"), Error);
}

TEST(HerSampler, RejectsBadSetup) {
  FakeGoalFunctions fake;
  EXPECT_THROW(HerSampler(HerConfig{HerStrategy::kFuture, -1}, fake.bind()), Error);
  EXPECT_THROW(HerSampler(HerConfig{}, core::GoalFunctions{}), Error);
  EXPECT_THROW(HerRelabeller(kDims, HerConfig{}, core::GoalFunctions{}), Error);
}

// Every relabelled goal is the next achieved goal of a step of the row's own episode, for
// every strategy, in a small ring that has wrapped many times.
TEST(HerSampler, GoalsComeFromTheSameEpisodeAcrossTheRingEnd) {
  Rng rng(11);
  constexpr int64_t kCapacity = 61;
  ReplayStorage storage(kDims, kCapacity);
  const std::vector<EpisodeData> episodes = fill(storage, 40, rng);
  FakeGoalFunctions fake;
  for (HerStrategy strategy : kStrategies) {
    HerSampler sampler(HerConfig{strategy, 4}, fake.bind());
    Batch batch;
    int relabelled = 0, wrapped = 0;
    for (int n = 0; n < 100; ++n) {
      sampler.sample(storage, 64, rng, batch);
      for (int i = 0; i < 64; ++i) {
        const int64_t slot = sampler.last_slots()[i];
        const int goal_step = sampler.last_goal_steps()[i];
        if (goal_step < 0) continue;
        ++relabelled;
        const EpisodeData& e = episodes[storage.episode_id(slot)];
        const int t = storage.step_index(slot);
        ASSERT_LT(goal_step, e.length());
        const int64_t goal_slot = storage.slot_at(storage.episode_start(slot), goal_step);
        ASSERT_EQ(storage.episode_id(goal_slot), storage.episode_id(slot));
        const float* og = batch.obs_goal.data() + i * (kObs + kGoal);
        const float* nog = batch.next_obs_goal.data() + i * (kObs + kGoal);
        for (int j = 0; j < kObs; ++j) ASSERT_EQ(og[j], e.obs[t * kObs + j]);
        for (int j = 0; j < kGoal; ++j) {
          ASSERT_EQ(og[kObs + j], e.next_achieved_goal[goal_step * kGoal + j]);
          ASSERT_EQ(nog[kObs + j], og[kObs + j]);
        }
        const bool goal_across_end = (storage.episode_start(slot) + goal_step >= kCapacity) !=
                                     (storage.episode_start(slot) + t >= kCapacity);
        wrapped += goal_across_end ? 1 : 0;
      }
    }
    EXPECT_GT(relabelled, 0);
    EXPECT_GT(wrapped, 0) << core::her_strategy_name(strategy)
                          << ": no goal was taken across the ring end";
  }
}

// For a row at step t, `future` draws the goal step uniformly from [t, T), t included:
// a chi-square test over all (t, goal step) cells of one episode.
TEST(HerSampler, FutureIsUniformFromTheCurrentStepOn) {
  Rng rng(12);
  constexpr int kT = 8;
  ReplayStorage storage(kDims, 100);
  storage.add_episode(make_episode(kT, rng));
  FakeGoalFunctions fake;
  HerSampler sampler(HerConfig{HerStrategy::kFuture, 4}, fake.bind());
  Batch batch;
  std::vector<std::vector<double>> counts(kT, std::vector<double>(kT, 0.0));
  for (int n = 0; n < 400; ++n) {
    sampler.sample(storage, 256, rng, batch);
    for (int i = 0; i < 256; ++i) {
      const int g = sampler.last_goal_steps()[i];
      if (g < 0) continue;
      const int t = storage.step_index(sampler.last_slots()[i]);
      ASSERT_GE(g, t) << "future goal from the past";
      counts[t][g] += 1.0;
    }
  }
  std::vector<double> observed, expected;
  int dof = 0;
  for (int t = 0; t < kT; ++t) {
    double row = 0.0;
    for (int g = t; g < kT; ++g) row += counts[t][g];
    EXPECT_GT(counts[t][t], 0.0) << "the current step is never its own future goal (t = " << t
                                 << ")";
    for (int g = t; g < kT; ++g) {
      observed.push_back(counts[t][g]);
      expected.push_back(row / (kT - t));
    }
    dof += kT - t - 1;
  }
  EXPECT_LT(chi_square(observed, expected), chi_square_critical(dof));
}

TEST(HerSampler, FinalIsTheLastAchievedGoal) {
  Rng rng(13);
  ReplayStorage storage(kDims, 200);
  const std::vector<EpisodeData> episodes = fill(storage, 30, rng);
  FakeGoalFunctions fake;
  HerSampler sampler(HerConfig{HerStrategy::kFinal, 4}, fake.bind());
  Batch batch;
  int relabelled = 0;
  for (int n = 0; n < 50; ++n) {
    sampler.sample(storage, 64, rng, batch);
    for (int i = 0; i < 64; ++i) {
      const int g = sampler.last_goal_steps()[i];
      if (g < 0) continue;
      ++relabelled;
      const EpisodeData& e = episodes[storage.episode_id(sampler.last_slots()[i])];
      ASSERT_EQ(g, e.length() - 1);
      for (int j = 0; j < kGoal; ++j) {
        ASSERT_EQ(batch_goal(batch, i)[j], e.next_achieved_goal[(e.length() - 1) * kGoal + j]);
      }
    }
  }
  EXPECT_GT(relabelled, 0);
}

// `episode` draws the goal step uniformly from the whole episode, whatever t is: a
// chi-square test over the (t, goal step) table.
TEST(HerSampler, EpisodeCoversTheWholeEpisodeUniformly) {
  Rng rng(14);
  constexpr int kT = 12;
  ReplayStorage storage(kDims, 100);
  storage.add_episode(make_episode(kT, rng));
  FakeGoalFunctions fake;
  HerSampler sampler(HerConfig{HerStrategy::kEpisode, 4}, fake.bind());
  Batch batch;
  std::vector<std::vector<double>> counts(kT, std::vector<double>(kT, 0.0));
  for (int n = 0; n < 600; ++n) {
    sampler.sample(storage, 256, rng, batch);
    for (int i = 0; i < 256; ++i) {
      const int g = sampler.last_goal_steps()[i];
      if (g >= 0) counts[storage.step_index(sampler.last_slots()[i])][g] += 1.0;
    }
  }
  std::vector<double> observed, expected;
  for (int t = 0; t < kT; ++t) {
    double row = 0.0;
    for (int g = 0; g < kT; ++g) row += counts[t][g];
    for (int g = 0; g < kT; ++g) {
      observed.push_back(counts[t][g]);
      expected.push_back(row / kT);
    }
  }
  EXPECT_LT(chi_square(observed, expected), chi_square_critical(kT * (kT - 1)));
}

// Relabel when sampled: a row is relabelled with probability k / (k + 1). The count from
// last_goal_steps is checked against the goals themselves (an original goal is never an
// achieved one in the fake episodes).
TEST(HerSampler, RelabelledFractionIsKOverKPlusOne) {
  for (int k : {1, 4}) {
    Rng rng(15 + k);
    ReplayStorage storage(kDims, 500);
    fill(storage, 40, rng);
    FakeGoalFunctions fake;
    HerSampler sampler(HerConfig{HerStrategy::kEpisode, k}, fake.bind());
    Batch batch;
    long relabelled = 0, rows = 0;
    for (int n = 0; n < 200; ++n) {
      sampler.sample(storage, 256, rng, batch);
      for (int i = 0; i < 256; ++i) {
        const int64_t slot = sampler.last_slots()[i];
        const bool kept = batch_goal(batch, i)[0] == storage.desired_goal(slot)[0] &&
                          batch_goal(batch, i)[1] == storage.desired_goal(slot)[1];
        ASSERT_EQ(kept, sampler.last_goal_steps()[i] < 0);
        relabelled += kept ? 0 : 1;
        ++rows;
      }
    }
    const double p = static_cast<double>(k) / (k + 1);
    const double sigma = std::sqrt(p * (1 - p) / rows);
    EXPECT_NEAR(static_cast<double>(relabelled) / rows, p, 4.5 * sigma) << "k = " << k;
  }
  // k = 0 never relabels.
  Rng rng(19);
  ReplayStorage storage(kDims, 100);
  fill(storage, 3, rng);
  FakeGoalFunctions fake;
  HerSampler sampler(HerConfig{HerStrategy::kFuture, 0}, fake.bind());
  Batch batch;
  sampler.sample(storage, 256, rng, batch);
  for (int g : sampler.last_goal_steps()) ASSERT_EQ(g, -1);
  EXPECT_EQ(fake.reward_calls, 0);
}

// Each relabelled reward and done flag is exactly what the goal functions give for the
// row's next observation, next achieved goal and new goal; one call per batch; original
// rows keep their stored reward and done = terminated.
TEST(HerSampler, RelabelledRewardsAreTheGoalFunctions) {
  Rng rng(20);
  ReplayStorage storage(kDims, 300);
  const std::vector<EpisodeData> episodes = fill(storage, 30, rng);
  for (HerStrategy strategy : kStrategies) {
    FakeGoalFunctions fake;
    HerSampler sampler(HerConfig{strategy, 4}, fake.bind());
    Batch batch;
    int reached = 0, missed = 0;
    for (int n = 0; n < 40; ++n) {
      sampler.sample(storage, 128, rng, batch);
      ASSERT_EQ(fake.reward_calls, n + 1);
      ASSERT_EQ(fake.terminated_calls, n + 1);
      int relabelled = 0;
      for (int i = 0; i < 128; ++i) {
        const int64_t slot = sampler.last_slots()[i];
        const float* next_obs = batch.next_obs_goal.data() + i * (kObs + kGoal);
        if (sampler.last_goal_steps()[i] < 0) {
          ASSERT_EQ(batch.reward[i], storage.reward(slot));
          ASSERT_EQ(batch.done[i], storage.terminated(slot) ? 1.0f : 0.0f);
          continue;
        }
        ++relabelled;
        const EpisodeData& e = episodes[storage.episode_id(slot)];
        const float* achieved = e.next_achieved_goal.data() + storage.step_index(slot) * kGoal;
        const float* goal = batch_goal(batch, i);
        ASSERT_EQ(batch.reward[i], fake_reward(next_obs, achieved, goal));
        ASSERT_EQ(batch.done[i], fake_terminated(next_obs, achieved, goal) ? 1.0f : 0.0f);
        (batch.done[i] != 0.0f ? reached : missed) += 1;
      }
      ASSERT_EQ(fake.last_reward_rows, relabelled);
      ASSERT_EQ(fake.last_terminated_rows, relabelled);
    }
    EXPECT_GT(reached, 0) << core::her_strategy_name(strategy);
    EXPECT_GT(missed, 0) << core::her_strategy_name(strategy);
  }
}

TEST(HerSampler, RefusesExpandedStorage) {
  Rng rng(21);
  FakeGoalFunctions fake;
  HerRelabeller relabeller(kDims, HerConfig{HerStrategy::kEpisode, 4}, fake.bind());
  ReplayStorage storage(kDims, 500);
  EpisodeData expanded;
  relabeller.expand_episode(make_episode(10, rng), rng, expanded);
  storage.add_episode(expanded);
  EXPECT_EQ(storage.rows_per_step(), 5);
  HerSampler sampler(HerConfig{}, fake.bind());
  Batch batch;
  EXPECT_THROW(sampler.sample(storage, 16, rng, batch), Error);
  EXPECT_THROW(storage.add_episode(make_episode(10, rng)), Error);
  EXPECT_THROW(relabeller.expand_episode(expanded, rng, expanded), Error);
}

// The paper's Algorithm 1: originals first, then k copies of each step with goals of the
// strategy, and rewards / terminal flags from the goal functions (one call per episode).
TEST(HerRelabeller, ExpandsEpisodeIntoOriginalsAndKCopies) {
  Rng rng(22);
  constexpr int kT = 15, kK = 4;
  for (HerStrategy strategy : kStrategies) {
    for (bool single_goal : {false, true}) {
      const EpisodeData e = make_episode(kT, rng, single_goal);
      FakeGoalFunctions fake;
      HerRelabeller relabeller(kDims, HerConfig{strategy, kK}, fake.bind());
      EpisodeData out;
      relabeller.expand_episode(e, rng, out);
      ASSERT_EQ(out.length(), kT * (kK + 1));
      ASSERT_EQ(out.rows_per_step, kK + 1);
      ASSERT_EQ(fake.reward_calls, 1);
      ASSERT_EQ(fake.terminated_calls, 1);
      ASSERT_EQ(fake.last_reward_rows, kT * kK);
      const auto& steps = relabeller.last_goal_steps();
      const auto expect_step = [&](int row, int t) {
        for (int j = 0; j < kObs; ++j) {
          ASSERT_EQ(out.obs[row * kObs + j], e.obs[t * kObs + j]);
          ASSERT_EQ(out.next_obs[row * kObs + j], e.next_obs[t * kObs + j]);
        }
        for (int j = 0; j < kAct; ++j)
          ASSERT_EQ(out.action[row * kAct + j], e.action[t * kAct + j]);
        for (int j = 0; j < kGoal; ++j) {
          ASSERT_EQ(out.next_achieved_goal[row * kGoal + j], e.next_achieved_goal[t * kGoal + j]);
        }
        ASSERT_EQ(out.truncated[row], e.truncated[t]);
      };
      for (int t = 0; t < kT; ++t) {
        expect_step(t, t);
        ASSERT_EQ(steps[t], -1);
        ASSERT_EQ(out.reward[t], e.reward[t]);
        ASSERT_EQ(out.terminated[t], e.terminated[t]);
        for (int j = 0; j < kGoal; ++j) {
          ASSERT_EQ(out.desired_goal[t * kGoal + j],
                    e.desired_goal[(single_goal ? 0 : t * kGoal) + j]);
        }
        for (int c = 0; c < kK; ++c) {
          const int row = kT + t * kK + c;
          expect_step(row, t);
          const int g = steps[row];
          ASSERT_GE(g, strategy == HerStrategy::kEpisode ? 0 : t);
          ASSERT_LT(g, kT);
          if (strategy == HerStrategy::kFinal) {
            ASSERT_EQ(g, kT - 1);
          }
          const float* goal = out.desired_goal.data() + row * kGoal;
          for (int j = 0; j < kGoal; ++j) ASSERT_EQ(goal[j], e.next_achieved_goal[g * kGoal + j]);
          const float* next_obs = e.next_obs.data() + t * kObs;
          const float* achieved = e.next_achieved_goal.data() + t * kGoal;
          ASSERT_EQ(out.reward[row], fake_reward(next_obs, achieved, goal));
          ASSERT_EQ(out.terminated[row], fake_terminated(next_obs, achieved, goal));
        }
      }
    }
  }
}

// Stored copies sampled uniformly: k / (k + 1) of the rows carry a relabelled goal, and the
// batch's reward and done are the goal functions' for them.
TEST(HerRelabeller, UniformSamplesOfCopiesAreRelabelledAtKOverKPlusOne) {
  for (int k : {1, 4}) {
    Rng rng(23 + k);
    FakeGoalFunctions fake;
    HerRelabeller relabeller(kDims, HerConfig{HerStrategy::kEpisode, k}, fake.bind());
    ReplayStorage storage(kDims, 2000);
    std::vector<EpisodeData> originals;
    EpisodeData expanded;
    for (int n = 0; n < 60; ++n) {  // about 700 steps, (k + 1) x as many rows: wraps for k = 4
      originals.push_back(make_episode(3 + static_cast<int>(core::uniform_index(rng, 18)), rng));
      relabeller.expand_episode(originals.back(), rng, expanded);
      storage.add_episode(expanded);
    }
    UniformSampler sampler;
    Batch batch;
    long relabelled = 0, rows = 0;
    for (int n = 0; n < 200; ++n) {
      sampler.sample(storage, 256, rng, batch);
      for (int i = 0; i < 256; ++i) {
        const int64_t slot = sampler.last_slots()[i];
        const EpisodeData& e = originals[storage.episode_id(slot)];
        const float* goal = batch_goal(batch, i);
        const bool original = goal[0] == e.desired_goal[0] && goal[1] == e.desired_goal[1];
        ASSERT_EQ(original, storage.step_index(slot) < e.length());
        const float* next_obs = batch.next_obs_goal.data() + i * (kObs + kGoal);
        const float* achieved = storage.next_achieved_goal(slot);
        ASSERT_EQ(batch.reward[i], fake_reward(next_obs, achieved, goal));
        ASSERT_EQ(batch.done[i], fake_terminated(next_obs, achieved, goal) ? 1.0f : 0.0f);
        relabelled += original ? 0 : 1;
        ++rows;
      }
    }
    const double p = static_cast<double>(k) / (k + 1);
    const double sigma = std::sqrt(p * (1 - p) / rows);
    EXPECT_NEAR(static_cast<double>(relabelled) / rows, p, 4.5 * sigma) << "k = " << k;
  }
}

TEST(Samplers, SameGeneratorStateGivesTheSameBatch) {
  Rng rng(30);
  ReplayStorage storage(kDims, 300);
  fill(storage, 30, rng);
  FakeGoalFunctions fake;
  HerSampler her(HerConfig{HerStrategy::kFuture, 4}, fake.bind());
  Batch a, b;
  Rng r1(99), r2(99);
  her.sample(storage, 256, r1, a);
  her.sample(storage, 256, r2, b);
  EXPECT_EQ(a.obs_goal, b.obs_goal);
  EXPECT_EQ(a.reward, b.reward);
  her.sample(storage, 256, r1, a);
  EXPECT_NE(a.obs_goal, b.obs_goal);
}

TEST(Samplers, AllocateNothingOnceSized) {
  Rng rng(31);
  ReplayStorage storage(kDims, 1000);
  fill(storage, 50, rng);
  FakeGoalFunctions fake;
  HerSampler her(HerConfig{HerStrategy::kEpisode, 4}, fake.bind());
  UniformSampler uniform;
  Batch batch;
  her.sample(storage, 256, rng, batch);
  uniform.sample(storage, 256, rng, batch);
  const long before = g_allocations.load();
  for (int n = 0; n < 100; ++n) {
    her.sample(storage, 256, rng, batch);
    uniform.sample(storage, 256, rng, batch);
    her.sample(storage, 128, rng, batch);  // a smaller batch reuses the memory
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  // The relabeller reuses its output too.
  HerRelabeller relabeller(kDims, HerConfig{HerStrategy::kFuture, 4}, fake.bind());
  const EpisodeData e = make_episode(20, rng);
  EpisodeData out;
  relabeller.expand_episode(e, rng, out);
  const long before_expand = g_allocations.load();
  for (int n = 0; n < 10; ++n) relabeller.expand_episode(e, rng, out);
  EXPECT_EQ(g_allocations.load() - before_expand, 0);
}

}  // namespace
}  // namespace sacher::replay_test
