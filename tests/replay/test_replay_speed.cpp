// Sampling rates on a full storage of UAV-sized transitions (obs 5, goal 2, action 1) with
// the UAV reward of eq. (9), printed for the record. The bound only catches a sampler that
// is slower than the Python peer (about 560-810 HER batches/s).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "sacher/core/replay_storage.h"
#include "sacher/core/samplers.h"

namespace sacher::replay_test {
namespace {

using core::Batch;
using core::EpisodeData;
using core::ReplayDims;
using core::ReplayStorage;
using core::Rng;

constexpr ReplayDims kUav{5, 2, 1};
constexpr int kSteps = 200;

// Eq. (9): -k1 |p - g|^2 - k2 z^2 - c1 per obstacle whose inflated disc holds p.
void uav_reward(const float* next_obs, const float* achieved, const float* goal, int n,
                float* reward) {
  for (int i = 0; i < n; ++i) {
    const float* p = achieved + 2 * i;
    const float dx = p[0] - goal[2 * i], dy = p[1] - goal[2 * i + 1];
    const float z = next_obs[5 * i + 2];
    float r = -1e-3f * (dx * dx + dy * dy) - 1e-4f * z * z;
    for (float ox : {5.0f, 10.0f, 15.0f}) {
      for (float oy : {5.0f, 10.0f, 15.0f}) {
        const float ex = p[0] - ox, ey = p[1] - oy;
        if (ex * ex + ey * ey - 1.0f <= 0.2f) r -= 10.0f;
      }
    }
    reward[i] = r;
  }
}
void uav_terminated(const float* next_obs, const float* achieved, const float* goal, int n,
                    uint8_t* terminated) {
  for (int i = 0; i < n; ++i) {
    const float dx = achieved[2 * i] - goal[2 * i], dy = achieved[2 * i + 1] - goal[2 * i + 1];
    terminated[i] = dx * dx + dy * dy <= 1.0f || next_obs[5 * i + 2] <= 0.0f;
  }
}

EpisodeData uav_like_episode(Rng& rng) {
  EpisodeData e;
  float x = static_cast<float>(core::uniform(rng, 0, 20)),
        y = static_cast<float>(core::uniform(rng, 0, 20));
  float psi = static_cast<float>(core::uniform(rng, -M_PI, M_PI)), rate = 0.0f;
  const float goal[2] = {static_cast<float>(core::uniform(rng, 0, 20)),
                         static_cast<float>(core::uniform(rng, 0, 20))};
  for (int t = 0; t < kSteps; ++t) {
    const float obs[5] = {x, y, 10.0f - 0.05f * t, psi, rate};
    const float action[1] = {static_cast<float>(core::uniform(rng, -1, 1))};
    x += 0.2f * std::cos(psi);
    y += 0.2f * std::sin(psi);
    psi += 0.1f * rate;
    rate += 0.05f * action[0];
    const float next_obs[5] = {x, y, 10.0f - 0.05f * (t + 1), psi, rate};
    const float achieved[2] = {x, y};
    float reward;
    uint8_t terminated;
    uav_reward(next_obs, achieved, goal, 1, &reward);
    uav_terminated(next_obs, achieved, goal, 1, &terminated);
    e.add_step(kUav, obs, action, reward, next_obs, achieved, goal, terminated, false);
  }
  return e;
}

double thread_cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Calls per second of this thread's CPU time and of wall time (on a shared machine wall
// time also counts the other processes' turns).
struct Rate {
  double cpu, wall;
};

// Calls `fn` until `seconds` of this thread's CPU time have passed.
template <class F>
Rate rate(double seconds, F&& fn) {
  const double start = thread_cpu_seconds();
  const auto wall_start = std::chrono::steady_clock::now();
  long calls = 0;
  double elapsed = 0.0;
  while (elapsed < seconds) {
    for (int i = 0; i < 50; ++i) fn();
    calls += 50;
    elapsed = thread_cpu_seconds() - start;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return {calls / elapsed, calls / wall};
}

TEST(ReplaySpeed, SamplingRatesOnAFullStorage) {
  Rng rng(50);
  ReplayStorage storage(kUav, ReplayStorage::kDefaultCapacity);
  const EpisodeData episode = uav_like_episode(rng);
  const auto fill_start = std::chrono::steady_clock::now();
  while (storage.transitions_added() < storage.capacity()) storage.add_episode(episode);
  const double fill_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - fill_start).count();
  // Distinct data in every slot would only cost fill time; the access pattern is the same.
  ASSERT_EQ(storage.size(), storage.capacity());

  const core::GoalFunctions functions{uav_reward, uav_terminated};
  Batch batch;
  core::HerSampler her_episode({core::HerStrategy::kEpisode, 4}, functions);
  core::HerSampler her_future({core::HerStrategy::kFuture, 4}, functions);
  core::UniformSampler uniform;
  const Rate her_episode_rate = rate(0.4, [&] { her_episode.sample(storage, 256, rng, batch); });
  const Rate her_future_rate = rate(0.4, [&] { her_future.sample(storage, 256, rng, batch); });
  const Rate uniform_rate = rate(0.4, [&] { uniform.sample(storage, 256, rng, batch); });

  core::HerRelabeller relabeller(kUav, {core::HerStrategy::kEpisode, 4}, functions);
  EpisodeData expanded;
  const Rate expand_rate = rate(0.2, [&] { relabeller.expand_episode(episode, rng, expanded); });

  std::printf(
      "replay speed, 1e6 stored transitions, batch 256, per CPU second (per wall second):\n"
      "  HER episode k=4  %8.0f (%8.0f) batches/s\n"
      "  HER future k=4   %8.0f (%8.0f) batches/s\n"
      "  uniform          %8.0f (%8.0f) batches/s\n"
      "  expand_episode   %8.0f (%8.0f) episodes/s (T = 200, k = 4)\n"
      "  filling 1e6 rows %.3f s wall\n",
      her_episode_rate.cpu, her_episode_rate.wall, her_future_rate.cpu, her_future_rate.wall,
      uniform_rate.cpu, uniform_rate.wall, expand_rate.cpu, expand_rate.wall, fill_s);
  RecordProperty("her_episode_batches_per_s", static_cast<int>(her_episode_rate.cpu));
  RecordProperty("her_future_batches_per_s", static_cast<int>(her_future_rate.cpu));
  RecordProperty("uniform_batches_per_s", static_cast<int>(uniform_rate.cpu));
  EXPECT_GT(her_episode_rate.cpu, 1000.0);
  EXPECT_GT(uniform_rate.cpu, 1000.0);
}

}  // namespace
}  // namespace sacher::replay_test
