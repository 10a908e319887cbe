#include "sacher/envs/registry.h"

#include <cmath>
#include <sstream>

#include "sacher/core/check.h"
#include "sacher/envs/bit_flipping_env.h"
#include "sacher/envs/mountain_car_env.h"
#include "sacher/envs/parking_env.h"
#include "sacher/envs/pendulum_env.h"
#include "sacher/envs/point_env.h"
#include "sacher/envs/uav_env.h"

namespace sacher::envs {

const std::vector<EnvEntry>& env_registry() {
  static const std::vector<EnvEntry> table = {
      {"uav", "the paper's UAV landing task with obstacles (Lee & Moon, eq. 7-9)",
       [](core::Config& node) -> std::unique_ptr<GoalEnv> {
         return std::make_unique<UavEnv>(load_uav_config(node));
       }},
      {"point", "a toy point-goal task (dense or sparse reward), for learning tests in seconds",
       [](core::Config& node) -> std::unique_ptr<GoalEnv> {
         return std::make_unique<PointEnv>(load_point_config(node));
       }},
      {"pendulum", "Gymnasium 0.29.1 Pendulum-v1, exact: swing a pendulum up (no goal, return)",
       [](core::Config& node) -> std::unique_ptr<GoalEnv> {
         return std::make_unique<PendulumEnv>(load_pendulum_config(node));
       }},
      {"mountain_car",
       "Gymnasium 0.29.1 MountainCarContinuous-v0, exact: drive up the hill (no goal, return)",
       [](core::Config& node) -> std::unique_ptr<GoalEnv> {
         return std::make_unique<MountainCarEnv>(load_mountain_car_config(node));
       }},
      {"bit_flipping",
       "the HER paper's bit flipping with continuous actions (SB3's BitFlippingEnv)",
       [](core::Config& node) -> std::unique_ptr<GoalEnv> {
         return std::make_unique<BitFlippingEnv>(load_bit_flipping_config(node));
       }},
      {"parking", "HighwayEnv parking-v0 (2021), exact: park a kinematic car in a lot's spot",
       [](core::Config& node) -> std::unique_ptr<GoalEnv> {
         return std::make_unique<ParkingEnv>(load_parking_config(node));
       }},
  };
  return table;
}

std::vector<std::string> env_names() {
  std::vector<std::string> names;
  for (const auto& e : env_registry()) names.push_back(e.name);
  return names;
}

std::unique_ptr<GoalEnv> make_env(core::Config& node) {
  const std::string name =
      node.get<std::string>("name", env_registry().front().name, core::one_of(env_names()));
  for (const auto& e : env_registry())
    if (e.name == name) return e.make(node);
  SACHER_CHECK(false, "env " << name << ": not registered");  // one_of above refused it already
}

namespace {

struct Trace {
  std::vector<float> values;
  void add(const std::vector<float>& v) { values.insert(values.end(), v.begin(), v.end()); }
};

}  // namespace

std::vector<std::string> check_env(GoalEnv& env, uint64_t seed, int episodes) {
  std::vector<std::string> problems;
  auto problem = [&](const std::string& what) {
    if (problems.size() < 20) problems.push_back(what);
  };
  const EnvSpec spec = env.spec();
  if (spec.obs_dim <= 0 || spec.goal_dim < 0 || spec.action_dim <= 0 || spec.max_steps <= 0)
    problem("spec: obs_dim, action_dim and max_steps must be positive, goal_dim >= 0");
  // An env without a goal (goal_dim 0: Pendulum, MountainCar) has nothing to relabel; its
  // compute_reward and compute_terminated may refuse, so they are not compared.
  const bool has_goal = spec.goal_dim > 0;
  if (static_cast<int>(spec.action_scale.size()) != spec.action_dim)
    problem("spec: action_scale has " + std::to_string(spec.action_scale.size()) +
            " entries for action_dim " + std::to_string(spec.action_dim));
  if (!problems.empty()) return problems;

  auto check_sizes = [&](const GoalObs& o, const std::string& where) {
    if (static_cast<int>(o.observation.size()) != spec.obs_dim ||
        static_cast<int>(o.achieved_goal.size()) != spec.goal_dim ||
        static_cast<int>(o.desired_goal.size()) != spec.goal_dim)
      problem(where + ": observation sizes differ from the spec");
    for (const auto* v : {&o.observation, &o.achieved_goal, &o.desired_goal})
      for (float x : *v)
        if (!std::isfinite(x)) problem(where + ": non-finite value in the observation");
  };

  auto run = [&](uint64_t run_seed, Trace& trace) {
    env.seed(run_seed);
    core::Rng action_rng(run_seed ^ 0x5eedull);
    std::vector<float> action(spec.action_dim);
    // Rows gathered for a batched compute_reward check at the end.
    std::vector<float> obs_rows, ach_rows, goal_rows, rewards;
    std::vector<uint8_t> terms;
    for (int e = 0; e < episodes; ++e) {
      const GoalObs& start = env.reset();
      check_sizes(start, "reset");
      trace.add(start.observation);
      trace.add(start.desired_goal);
      for (int t = 1;; ++t) {
        for (auto& a : action) a = static_cast<float>(core::uniform(action_rng, -1.2, 1.2));
        const StepResult& r = env.step(action.data());
        const std::string where = "episode " + std::to_string(e) + " step " + std::to_string(t);
        check_sizes(r.obs, where);
        if (!std::isfinite(r.reward)) problem(where + ": non-finite reward");
        if (has_goal) {
          float expected = 0;
          env.compute_reward(r.obs.observation.data(), r.obs.achieved_goal.data(),
                             r.obs.desired_goal.data(), 1, &expected);
          if (expected != r.reward) problem(where + ": step reward differs from compute_reward");
          uint8_t term = 0;
          env.compute_terminated(r.obs.observation.data(), r.obs.achieved_goal.data(),
                                 r.obs.desired_goal.data(), 1, &term);
          if ((term != 0) != r.terminated)
            problem(where + ": terminated differs from compute_terminated");
          if (!spec.reward_reads_observation) {
            // The goals alone must then decide (Gymnasium's compute_reward has no observation).
            const std::vector<float> zeros(spec.obs_dim, 0.0f);
            float from_goals = 0;
            uint8_t term_from_goals = 0;
            env.compute_reward(zeros.data(), r.obs.achieved_goal.data(), r.obs.desired_goal.data(),
                               1, &from_goals);
            env.compute_terminated(zeros.data(), r.obs.achieved_goal.data(),
                                   r.obs.desired_goal.data(), 1, &term_from_goals);
            if (from_goals != r.reward || (term_from_goals != 0) != r.terminated)
              problem(where +
                      ": the reward or termination reads the observation beyond the goals; the "
                      "spec must say so (reward_reads_observation)");
          }
        }
        if (r.terminated && r.truncated) problem(where + ": both terminated and truncated");
        if (r.truncated && t != spec.max_steps) problem(where + ": truncated before max_steps");
        if (t > spec.max_steps) problem(where + ": episode longer than max_steps");
        obs_rows.insert(obs_rows.end(), r.obs.observation.begin(), r.obs.observation.end());
        ach_rows.insert(ach_rows.end(), r.obs.achieved_goal.begin(), r.obs.achieved_goal.end());
        goal_rows.insert(goal_rows.end(), r.obs.desired_goal.begin(), r.obs.desired_goal.end());
        rewards.push_back(r.reward);
        terms.push_back(r.terminated);
        trace.add(r.obs.observation);
        trace.values.push_back(r.reward);
        if (r.terminated || r.truncated || t > spec.max_steps) break;
      }
      bool refused = false;
      try {
        env.step(action.data());
      } catch (const core::Error&) {
        refused = true;
      }
      if (!refused) problem("step() after the end of an episode was not refused");
    }
    if (!has_goal) return;
    const int n = static_cast<int>(rewards.size());
    std::vector<float> batched(n);
    std::vector<uint8_t> batched_terms(n);
    env.compute_reward(obs_rows.data(), ach_rows.data(), goal_rows.data(), n, batched.data());
    env.compute_terminated(obs_rows.data(), ach_rows.data(), goal_rows.data(), n,
                           batched_terms.data());
    if (batched != rewards) problem("batched compute_reward differs from the step rewards");
    if (batched_terms != terms) problem("batched compute_terminated differs from the step flags");
  };

  Trace first, second, other;
  run(seed, first);
  run(seed, second);
  run(seed + 1, other);
  if (first.values != second.values) problem("the same seed gave different episodes");
  if (first.values == other.values) problem("different seeds gave the same episodes");
  return problems;
}

}  // namespace sacher::envs
