#pragma once
// Flying a reference controller through UavEnv in the tests of the map-aware references.
#include <algorithm>
#include <string>
#include <vector>

#include "sacher/core/check.h"
#include "sacher/envs/uav_env.h"

namespace sacher::envs::testing {

/// Flies `act` on each task, fed the raw row [observation, goal]; the number of arrivals
/// without a collision on any step.
inline int clean_arrivals(UavEnv& env, const ControllerFn& act, const std::vector<Task>& tasks) {
  const int width = env.spec().obs_dim + env.spec().goal_dim;
  std::vector<float> row(width);
  int clean = 0;
  for (const Task& task : tasks) {
    const GoalObs* obs = &env.reset(task);
    bool collided = false;
    for (;;) {
      std::copy(obs->observation.begin(), obs->observation.end(), row.begin());
      std::copy(obs->desired_goal.begin(), obs->desired_goal.end(), row.end() - 2);
      float action = 0;
      act(row.data(), &action);
      const StepResult& r = env.step(&action);
      collided = collided || r.info.collision;
      if (r.terminated || r.truncated) {
        clean += r.info.success && !collided;
        break;
      }
      obs = &r.obs;
    }
  }
  return clean;
}

/// The env's reference controller `name`, made for seed 0; throws where the env has none.
inline ControllerFn controller_named(const UavEnv& env, const std::string& name) {
  for (const auto& c : env.reference_controllers())
    if (c.name == name) return c.make(0);
  throw core::Error("the env offers no reference controller " + name);
}

}  // namespace sacher::envs::testing
