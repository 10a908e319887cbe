// Sampling rates on a full storage of UAV-sized transitions (obs 5, goal 2, action 1) with
// the UAV env's own reward (eq. 9), printed for the record. The bound only catches a sampler that
// is slower than the Python peer (about 560-810 HER batches/s).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "sacher/core/replay_storage.h"
#include "sacher/core/samplers.h"
#include "sacher/envs/uav_env.h"

namespace sacher::replay_test {
namespace {

using core::Batch;
using core::EpisodeData;
using core::ReplayDims;
using core::ReplayStorage;
using core::Rng;

constexpr ReplayDims kUav{5, 2, 1};
constexpr int kSteps = 200;

// One random-action episode of the UAV env (rewards and terminals its own).
EpisodeData uav_episode(envs::UavEnv& env, Rng& rng) {
  EpisodeData e;
  envs::GoalObs obs = env.reset(env.sample_task(rng));
  for (;;) {
    const float action[1] = {static_cast<float>(core::uniform(rng, -1, 1))};
    const envs::StepResult& r = env.step(action);
    e.add_step(kUav, obs.observation.data(), action, r.reward, r.obs.observation.data(),
               r.obs.achieved_goal.data(), r.obs.desired_goal.data(), r.terminated, r.truncated);
    if (r.terminated || r.truncated) return e;
    obs = r.obs;
  }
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
  envs::UavEnv env;
  const EpisodeData episode = uav_episode(env, rng);
  const auto fill_start = std::chrono::steady_clock::now();
  while (storage.transitions_added() < storage.capacity()) storage.add_episode(episode);
  const double fill_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - fill_start).count();
  // Distinct data in every slot would only cost fill time; the access pattern is the same.
  ASSERT_EQ(storage.size(), storage.capacity());

  const core::GoalFunctions functions = envs::goal_functions(env);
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
