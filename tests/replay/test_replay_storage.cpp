// ReplayStorage: episode bookkeeping, wrap-around, retirement of overwritten episodes, and
// the uniform sampler.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "replay_test_util.h"
#include "sacher/core/check.h"

namespace sacher::replay_test {
namespace {

using core::Batch;
using core::Error;
using core::ReplayStorage;
using core::UniformSampler;

// Expects `fn` to throw core::Error whose message contains `part`.
template <class F>
void expect_error(F&& fn, const std::string& part) {
  try {
    fn();
    ADD_FAILURE() << "no error; expected one containing '" << part << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

// Checks that `slot` holds step `t` of `e` exactly.
void expect_slot_is_step(const ReplayStorage& s, int64_t slot, const EpisodeData& e, int t) {
  const bool one_goal = e.length() > 1 && static_cast<int>(e.desired_goal.size()) == kGoal;
  for (int i = 0; i < kObs; ++i) {
    ASSERT_EQ(s.obs(slot)[i], e.obs[t * kObs + i]);
    ASSERT_EQ(s.next_obs(slot)[i], e.next_obs[t * kObs + i]);
  }
  for (int i = 0; i < kAct; ++i) ASSERT_EQ(s.action(slot)[i], e.action[t * kAct + i]);
  for (int i = 0; i < kGoal; ++i) {
    ASSERT_EQ(s.next_achieved_goal(slot)[i], e.next_achieved_goal[t * kGoal + i]);
    ASSERT_EQ(s.desired_goal(slot)[i], e.desired_goal[(one_goal ? 0 : t * kGoal) + i]);
  }
  ASSERT_EQ(s.reward(slot), e.reward[t]);
  ASSERT_EQ(s.terminated(slot), e.terminated[t] != 0);
  ASSERT_EQ(s.truncated(slot), e.truncated[t] != 0);
  ASSERT_EQ(s.step_index(slot), t);
  ASSERT_EQ(s.episode_length(slot), e.length());
}

TEST(ReplayStorage, RefusesSamplingWhenEmpty) {
  ReplayStorage storage(kDims, 100);
  Rng rng(1);
  Batch batch;
  UniformSampler uniform;
  FakeGoalFunctions fake;
  core::HerSampler her({}, fake.bind());
  EXPECT_FALSE(storage.can_sample());
  expect_error([&] { uniform.sample(storage, 8, rng, batch); }, "first complete episode");
  expect_error([&] { her.sample(storage, 8, rng, batch); }, "first complete episode");
  storage.add_episode(make_episode(5, rng));
  EXPECT_TRUE(storage.can_sample());
  EXPECT_NO_THROW(uniform.sample(storage, 8, rng, batch));
  expect_error([&] { uniform.sample(storage, 0, rng, batch); }, "batch size must be > 0");
}

TEST(ReplayStorage, RejectsBadInput) {
  Rng rng(2);
  expect_error(
      [] {
        ReplayStorage(ReplayDims{0, 2, 2}, 10);
      },
      "obs_dim and action_dim must be > 0");
  expect_error([] { ReplayStorage(kDims, 0); }, "capacity must be in");
  ReplayStorage storage(kDims, 20);
  expect_error([&] { storage.add_episode(EpisodeData{}); }, "at least one step");
  expect_error([&] { storage.add_episode(make_episode(21, rng)); }, "does not fit the capacity");
  EpisodeData e = make_episode(4, rng);
  e.obs.pop_back();
  expect_error([&] { storage.add_episode(e); }, "field obs has 11 values, expected 4 x 3");
  e = make_episode(4, rng);
  e.desired_goal.resize(3 * kGoal);
  expect_error([&] { storage.add_episode(e); }, "field desired_goal");
  e = make_episode(4, rng);
  e.truncated.push_back(0);
  expect_error([&] { storage.add_episode(e); }, "field truncated");
  e = make_episode(4, rng);
  e.next_obs[5] = std::numeric_limits<float>::quiet_NaN();
  expect_error([&] { storage.add_episode(e); }, "NaN or infinite");
  e = make_episode(4, rng);
  e.rows_per_step = 3;
  expect_error([&] { storage.add_episode(e); }, "cannot hold 3 rows per step");
  storage.add_episode(make_episode(4, rng));
  e.rows_per_step = 2;
  expect_error([&] { storage.add_episode(e); }, "do not mix");
  EXPECT_EQ(storage.episodes_added(), 1);
  EXPECT_EQ(storage.size(), 4);
}

TEST(ReplayStorage, StoresEpisodesAsGiven) {
  Rng rng(3);
  ReplayStorage storage(kDims, 100);
  const EpisodeData a = make_episode(7, rng);
  const EpisodeData b = make_episode(5, rng, /*single_goal=*/true);
  storage.add_episode(a);
  storage.add_episode(b);
  EXPECT_EQ(storage.size(), 12);
  EXPECT_EQ(storage.num_episodes(), 2);
  EXPECT_EQ(storage.transitions_added(), 12);
  for (int t = 0; t < 7; ++t) {
    expect_slot_is_step(storage, t, a, t);
    EXPECT_EQ(storage.episode_id(t), 0);
    EXPECT_EQ(storage.episode_start(t), 0);
  }
  for (int t = 0; t < 5; ++t) {
    expect_slot_is_step(storage, 7 + t, b, t);
    EXPECT_EQ(storage.episode_id(7 + t), 1);
    EXPECT_EQ(storage.episode_start(7 + t), 7);
  }
}

TEST(ReplayStorage, EpisodeWrapsAroundTheRingEnd) {
  Rng rng(4);
  ReplayStorage storage(kDims, 25);
  std::vector<EpisodeData> episodes;
  for (int i = 0; i < 3; ++i) {
    episodes.push_back(make_episode(10, rng));
    storage.add_episode(episodes.back());
  }
  // Episode 2 occupies slots 20..24 and 0..4; it overwrote episode 0, which is retired whole.
  EXPECT_EQ(storage.num_episodes(), 2);
  EXPECT_EQ(storage.size(), 20);
  for (int t = 0; t < 10; ++t) {
    const int64_t slot = (20 + t) % 25;
    expect_slot_is_step(storage, slot, episodes[2], t);
    EXPECT_EQ(storage.episode_id(slot), 2);
    EXPECT_EQ(storage.episode_start(slot), 20);
    EXPECT_EQ(storage.slot_at(20, t), slot);
  }
  UniformSampler sampler;
  Batch batch;
  std::map<int64_t, int> per_episode;
  for (int n = 0; n < 200; ++n) {
    sampler.sample(storage, 16, rng, batch);
    for (int i = 0; i < 16; ++i) {
      const int64_t slot = sampler.last_slots()[i];
      const int64_t id = storage.episode_id(slot);
      ++per_episode[id];
      ASSERT_TRUE(id == 1 || id == 2) << "sampled retired episode " << id;
      expect_slot_is_step(storage, slot, episodes[id], storage.step_index(slot));
    }
  }
  EXPECT_EQ(per_episode.size(), 2u);
}

// The live episodes must always be the longest suffix of the added ones that fits the
// capacity, and a sample must only ever see rows of those, intact.
TEST(ReplayStorage, NeverSamplesAnOverwrittenEpisode) {
  Rng rng(5);
  constexpr int64_t kCapacity = 97;
  ReplayStorage storage(kDims, kCapacity);
  std::vector<EpisodeData> episodes;
  UniformSampler sampler;
  Batch batch;
  int wrapped_live = 0;
  for (int n = 0; n < 300; ++n) {
    episodes.push_back(make_episode(1 + static_cast<int>(core::uniform_index(rng, 30)), rng));
    storage.add_episode(episodes.back());
    int64_t fit = 0, live = 0;
    for (auto it = episodes.rbegin(); it != episodes.rend() && fit + it->length() <= kCapacity;
         ++it) {
      fit += it->length();
      ++live;
    }
    ASSERT_EQ(storage.size(), fit);
    ASSERT_EQ(storage.num_episodes(), live);
    const int64_t oldest_live_id = static_cast<int64_t>(episodes.size()) - live;
    sampler.sample(storage, 32, rng, batch);
    for (int i = 0; i < 32; ++i) {
      const int64_t slot = sampler.last_slots()[i];
      const int64_t id = storage.episode_id(slot);
      ASSERT_GE(id, oldest_live_id) << "sampled an overwritten episode";
      expect_slot_is_step(storage, slot, episodes[id], storage.step_index(slot));
      if (storage.episode_start(slot) + storage.episode_length(slot) > kCapacity) ++wrapped_live;
    }
  }
  EXPECT_GT(wrapped_live, 0) << "the test never sampled an episode that wraps the ring end";
}

TEST(UniformSampler, BatchRowsAreStoredTransitions) {
  Rng rng(6);
  ReplayStorage storage(kDims, 1000);
  storage.add_episode(make_episode(30, rng, false, /*terminate_at_end=*/true));
  storage.add_episode(make_episode(30, rng));  // last step truncated, not terminated
  UniformSampler sampler;
  Batch batch;
  int truncated_rows = 0, terminated_rows = 0;
  for (int n = 0; n < 50; ++n) {
    sampler.sample(storage, 64, rng, batch);
    ASSERT_EQ(batch.size, 64);
    for (int i = 0; i < 64; ++i) {
      const int64_t slot = sampler.last_slots()[i];
      const float* og = batch.obs_goal.data() + i * (kObs + kGoal);
      const float* nog = batch.next_obs_goal.data() + i * (kObs + kGoal);
      for (int j = 0; j < kObs; ++j) {
        ASSERT_EQ(og[j], storage.obs(slot)[j]);
        ASSERT_EQ(nog[j], storage.next_obs(slot)[j]);
      }
      for (int j = 0; j < kGoal; ++j) {
        ASSERT_EQ(og[kObs + j], storage.desired_goal(slot)[j]);
        ASSERT_EQ(nog[kObs + j], storage.desired_goal(slot)[j]);
      }
      for (int j = 0; j < kAct; ++j) ASSERT_EQ(batch.action[i * kAct + j], storage.action(slot)[j]);
      ASSERT_EQ(batch.reward[i], storage.reward(slot));
      ASSERT_EQ(batch.done[i], storage.terminated(slot) ? 1.0f : 0.0f);
      if (storage.truncated(slot)) {
        ++truncated_rows;
        ASSERT_EQ(batch.done[i], 0.0f) << "truncation must not end bootstrapping";
      }
      terminated_rows += storage.terminated(slot) ? 1 : 0;
    }
  }
  EXPECT_GT(truncated_rows, 0);
  EXPECT_GT(terminated_rows, 0);
}

TEST(UniformSampler, CoversLiveTransitionsUniformly) {
  Rng rng(7);
  ReplayStorage storage(kDims, 50);
  for (int n = 0; n < 5; ++n) storage.add_episode(make_episode(9 + n, rng));  // wraps, retires
  const int64_t live = storage.size();
  std::vector<double> counts(50, 0.0);
  UniformSampler sampler;
  Batch batch;
  constexpr int kBatches = 400, kRows = 256;
  for (int n = 0; n < kBatches; ++n) {
    sampler.sample(storage, kRows, rng, batch);
    for (int64_t slot : sampler.last_slots()) counts[slot] += 1.0;
  }
  std::vector<double> observed, expected;
  for (int64_t i = 0; i < live; ++i) {
    observed.push_back(counts[storage.live_slot(i)]);
    expected.push_back(static_cast<double>(kBatches) * kRows / live);
  }
  double outside = 0.0;
  for (double c : counts) outside += c;
  for (double c : observed) outside -= c;
  EXPECT_EQ(outside, 0.0) << "rows sampled outside the live region";
  EXPECT_LT(chi_square(observed, expected), chi_square_critical(static_cast<int>(live) - 1));
}

}  // namespace
}  // namespace sacher::replay_test
