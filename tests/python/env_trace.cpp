// sacher_env_trace: steps a registry env in C++ with seeded random actions and prints every
// reset and step as CSV with exact (hex) floats, for the Python tests to replay through the
// bindings and compare bit for bit.
//
//   sacher_env_trace <name> <seed> <episodes> <action_seed> [key=value ...]
//
// Episode 0 starts with seed(seed) then reset(); the others with reset(). Actions are uniform
// in [-1.25, 1.25] (some outside the agent's bounds, so the clipping is replayed too). Each
// step row also gives, for goal envs, the reward and termination of the reached state
// relabelled with the episode's final achieved goal (HER's "final"), by compute_reward.
#include <cstdio>
#include <string>
#include <vector>

#include "sacher/core/check.h"
#include "sacher/core/config.h"
#include "sacher/core/rng.h"
#include "sacher/envs/registry.h"

using namespace sacher;

namespace {

void put(const std::vector<float>& v) {
  for (float x : v) std::printf(",%a", static_cast<double>(x));
}

struct Row {
  int episode = 0, step = 0;
  std::vector<float> action;
  envs::GoalObs obs;
  float reward = 0;
  bool terminated = false, truncated = false, success = false, collision = false;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(
        stderr, "usage: sacher_env_trace <name> <seed> <episodes> <action_seed> [key=value ...]\n");
    return 2;
  }
  try {
    const std::string name = argv[1];
    const uint64_t seed = std::stoull(argv[2]);
    const int episodes = std::stoi(argv[3]);
    core::Rng actions(std::stoull(argv[4]));
    std::vector<std::string> overrides;
    for (int i = 5; i < argc; ++i) overrides.push_back(argv[i]);
    auto node = core::Config::from_string("name: " + name, "trace", overrides);
    auto env = envs::make_env(node);
    node.finish();
    const envs::EnvSpec spec = env->spec();
    std::printf("episode,step,kind,values\n");
    env->seed(seed);
    for (int e = 0; e < episodes; ++e) {
      std::vector<Row> rows;
      Row start;
      start.episode = e;
      start.obs = env->reset();
      rows.push_back(start);
      for (int t = 1;; ++t) {
        Row row;
        row.episode = e;
        row.step = t;
        for (int a = 0; a < spec.action_dim; ++a)
          row.action.push_back(static_cast<float>(core::uniform(actions, -1.25, 1.25)));
        const envs::StepResult& r = env->step(row.action.data());
        row.obs = r.obs;
        row.reward = r.reward;
        row.terminated = r.terminated;
        row.truncated = r.truncated;
        row.success = r.info.success;
        row.collision = r.info.collision;
        rows.push_back(row);
        if (r.terminated || r.truncated) break;
      }
      const std::vector<float> final_goal = rows.back().obs.achieved_goal;
      for (const Row& row : rows) {
        std::printf("%d,%d", row.episode, row.step);
        std::printf(",action");
        put(row.action);
        std::printf("\n%d,%d,observation", row.episode, row.step);
        put(row.obs.observation);
        std::printf("\n%d,%d,achieved_goal", row.episode, row.step);
        put(row.obs.achieved_goal);
        std::printf("\n%d,%d,desired_goal", row.episode, row.step);
        put(row.obs.desired_goal);
        std::printf("\n%d,%d,flags,%a,%d,%d,%d,%d", row.episode, row.step,
                    static_cast<double>(row.reward), row.terminated, row.truncated, row.success,
                    row.collision);
        if (spec.goal_dim > 0 && row.step > 0) {
          float relabelled = 0;
          uint8_t term = 0;
          env->compute_reward(row.obs.observation.data(), row.obs.achieved_goal.data(),
                              final_goal.data(), 1, &relabelled);
          env->compute_terminated(row.obs.observation.data(), row.obs.achieved_goal.data(),
                                  final_goal.data(), 1, &term);
          std::printf("\n%d,%d,relabelled,%a,%d", row.episode, row.step,
                      static_cast<double>(relabelled), term);
        }
        std::printf("\n");
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sacher_env_trace: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
