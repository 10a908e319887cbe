// The HER paper's bit flipping with continuous actions (SB3's BitFlippingEnv(continuous=True)).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sacher/core/check.h"
#include "sacher/envs/bit_flipping_env.h"
#include "sacher/envs/registry.h"

namespace sacher::envs {
namespace {

BitFlippingConfig bits(int n) {
  BitFlippingConfig c;
  c.n_bits = n;
  c.max_steps = n;
  return c;
}

TEST(BitFlippingEnv, FlipsWherePositiveAndArrivesOnEquality) {
  BitFlippingEnv env(bits(4));
  const GoalObs& o = env.reset({0, 1, 0, 0, /*goal*/ 1, 1, 1, 0});
  EXPECT_EQ(o.observation, (std::vector<float>{0, 1, 0, 0}));
  EXPECT_EQ(o.achieved_goal, o.observation);
  EXPECT_EQ(o.desired_goal, (std::vector<float>{1, 1, 1, 0}));
  // Bits 0 and 1 flip (a > 0); 0 and negative values leave a bit alone.
  const float a1[4] = {0.3f, 1.0f, 0.0f, -0.5f};
  const StepResult& r1 = env.step(a1);
  EXPECT_EQ(r1.obs.observation, (std::vector<float>{1, 0, 0, 0}));
  EXPECT_EQ(r1.obs.achieved_goal, r1.obs.observation);
  EXPECT_EQ(r1.reward, -1.0f);
  EXPECT_FALSE(r1.terminated);
  EXPECT_FALSE(r1.truncated);
  EXPECT_FALSE(r1.info.success);
  EXPECT_DOUBLE_EQ(r1.info.distance, std::sqrt(2.0));
  // Flip bits 1 and 2: the goal is reached.
  const float a2[4] = {-1.0f, 2.0f, 0.01f, -1.0f};
  const StepResult& r2 = env.step(a2);
  EXPECT_EQ(r2.obs.observation, (std::vector<float>{1, 1, 1, 0}));
  EXPECT_EQ(r2.reward, 0.0f);
  EXPECT_TRUE(r2.terminated);
  EXPECT_FALSE(r2.truncated);
  EXPECT_TRUE(r2.info.success);
  EXPECT_EQ(r2.info.distance, 0.0);
  EXPECT_THROW(env.step(a2), core::Error);
}

TEST(BitFlippingEnv, TruncatesAfterNSteps) {
  BitFlippingEnv env(bits(3));
  EXPECT_EQ(env.spec().max_steps, 3);
  env.reset({0, 0, 0, 1, 1, 1});
  const float flip_first[3] = {1, -1, -1};
  for (int t = 1; t <= 3; ++t) {
    const StepResult& r = env.step(flip_first);
    EXPECT_EQ(r.reward, -1.0f) << t;
    EXPECT_FALSE(r.terminated) << t;
    EXPECT_EQ(r.truncated, t == 3) << t;
  }
  EXPECT_THROW(env.step(flip_first), core::Error);
  // Arrival on the last step: terminated, not truncated.
  env.reset({0, 0, 0, 1, 1, 1});
  env.step(flip_first);  // 1 0 0
  env.step(flip_first);  // 0 0 0
  const float all[3] = {1, 1, 1};
  const StepResult& r = env.step(all);  // 1 1 1 at step 3
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
}

TEST(BitFlippingEnv, ComputeRewardOnRelabelledGoals) {
  BitFlippingEnv env(bits(3));
  // Three transitions, each with a relabelled goal: equal, one bit off, all bits off.
  const float achieved[9] = {1, 0, 1, 0, 0, 0, 1, 1, 1};
  const float goals[9] = {1, 0, 1, 0, 1, 0, 0, 0, 0};
  float reward[3] = {7, 7, 7};
  uint8_t terminated[3] = {7, 7, 7};
  env.compute_reward(achieved, achieved, goals, 3, reward);
  env.compute_terminated(achieved, achieved, goals, 3, terminated);
  EXPECT_EQ(reward[0], 0.0f);
  EXPECT_EQ(reward[1], -1.0f);
  EXPECT_EQ(reward[2], -1.0f);
  EXPECT_EQ(terminated[0], 1);
  EXPECT_EQ(terminated[1], 0);
  EXPECT_EQ(terminated[2], 0);
  // The reached state relabelled as its own goal always pays 0 (HER's "final" goal).
  env.reset({0, 1, 1, 0, 0, 0});
  const float a[3] = {1, 0, 0};
  const StepResult& r = env.step(a);
  float relabelled = -1;
  env.compute_reward(r.obs.observation.data(), r.obs.achieved_goal.data(),
                     r.obs.achieved_goal.data(), 1, &relabelled);
  EXPECT_EQ(r.reward, -1.0f);
  EXPECT_EQ(relabelled, 0.0f);
}

TEST(BitFlippingEnv, DrawsTasksAndPassesTheChecker) {
  BitFlippingEnv env;  // n = 10
  EXPECT_EQ(env.spec().obs_dim, 10);
  EXPECT_EQ(env.spec().goal_dim, 10);
  EXPECT_EQ(env.spec().action_dim, 10);
  EXPECT_EQ(env.spec().max_steps, 10);
  EXPECT_EQ(env.spec().headline, Headline::kSuccess);
  core::Rng rng(3);
  int goal_ones = 0;
  for (int k = 0; k < 200; ++k) {
    const Task task = env.sample_task(rng);
    ASSERT_EQ(task.size(), 20u);
    bool same = true;
    for (int i = 0; i < 10; ++i) {
      ASSERT_TRUE(task[i] == 0 || task[i] == 1);
      ASSERT_TRUE(task[10 + i] == 0 || task[10 + i] == 1);
      same = same && task[i] == task[10 + i];
      goal_ones += task[10 + i] == 1;
    }
    EXPECT_FALSE(same) << "a start equal to its goal";
  }
  EXPECT_GT(goal_ones, 800);  // about 1000 of 2000 goal bits are ones
  EXPECT_LT(goal_ones, 1200);
  EXPECT_THROW(env.reset(Task(19, 0.0)), core::Error);
  EXPECT_THROW(env.reset(Task(20, 0.5)), core::Error);
  const auto problems = check_env(env, 5, 20);
  EXPECT_TRUE(problems.empty()) << problems.front();
  // n = 1: the start is always the other bit, so random actions arrive now and then.
  BitFlippingEnv one(bits(1));
  const auto one_problems = check_env(one, 5, 20);
  EXPECT_TRUE(one_problems.empty()) << one_problems.front();
}

TEST(BitFlippingEnv, OracleSolvesInOneStepAndOnesGoalIsSb3s) {
  BitFlippingConfig c = bits(6);
  c.goal = "ones";
  BitFlippingEnv env(c);
  const auto controllers = env.reference_controllers();
  ASSERT_EQ(controllers.size(), 2u);
  EXPECT_EQ(controllers[0].name, "random");
  EXPECT_EQ(controllers[1].name, "oracle");
  env.seed(9);
  for (int e = 0; e < 20; ++e) {
    const GoalObs& o = env.reset();
    EXPECT_EQ(o.desired_goal, std::vector<float>(6, 1.0f));
    std::vector<float> input = o.observation;
    input.insert(input.end(), o.desired_goal.begin(), o.desired_goal.end());
    std::vector<float> action(6);
    controllers[1].make(0)(input.data(), action.data());
    const StepResult& r = env.step(action.data());
    EXPECT_TRUE(r.terminated && r.info.success);
  }
}

TEST(BitFlippingEnv, RegistryReadsItsKeys) {
  auto config = core::Config::from_string("env:\n  name: bit_flipping\n  n_bits: 20\n", "t.yaml");
  auto node = config.child("env");
  auto env = make_env(node);
  config.finish();
  EXPECT_EQ(env->spec().id, "bit-flipping-v0");
  EXPECT_EQ(env->spec().obs_dim, 20);
  EXPECT_EQ(env->spec().max_steps, 20);  // max_steps defaults to n_bits
  auto longer = core::Config::from_string("name: bit_flipping\nn_bits: 4\nmax_steps: 9\n", "t");
  EXPECT_EQ(make_env(longer)->spec().max_steps, 9);
  auto typo = core::Config::from_string("env:\n  name: bit_flipping\n  nbits: 5\n", "t.yaml");
  auto typo_node = typo.child("env");
  make_env(typo_node);
  try {
    typo.finish();
    ADD_FAILURE() << "the unknown key was accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("env.nbits"), std::string::npos) << e.what();
  }
  auto zero = core::Config::from_string("name: bit_flipping\nn_bits: 0\n", "t");
  EXPECT_THROW(make_env(zero), core::Error);
  auto goal = core::Config::from_string("name: bit_flipping\ngoal: zeros\n", "t");
  EXPECT_THROW(make_env(goal), core::Error);
}

}  // namespace
}  // namespace sacher::envs
