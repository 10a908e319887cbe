// The toy point environment used by the learning tests.
#include <gtest/gtest.h>

#include "sacher/envs/point_env.h"
#include "sacher/envs/registry.h"

namespace sacher::envs {
namespace {

TEST(PointEnv, MovesByStepSizeAndArrivesWithSparseReward) {
  PointEnv env;
  env.reset({0.0, 0.0, 0.25, 0.0});
  const float right[2] = {1.0f, 0.0f};
  const auto& r1 = env.step(right);
  EXPECT_NEAR(r1.obs.observation[0], 0.1, 1e-6);
  EXPECT_EQ(r1.reward, -1.0f);
  EXPECT_FALSE(r1.terminated);
  const float far_right[2] = {5.0f, 0.0f};  // clipped to 1
  const auto& r2 = env.step(far_right);
  EXPECT_NEAR(r2.obs.observation[0], 0.2, 1e-6);
  EXPECT_EQ(r2.reward, 0.0f);
  EXPECT_TRUE(r2.terminated);
  EXPECT_TRUE(r2.info.success);
}

TEST(PointEnv, TruncatesAtMaxStepsAndPassesTheChecker) {
  PointEnv env;
  env.reset({-1.0, -1.0, 1.0, 1.0});
  const float still[2] = {0.0f, 0.0f};
  for (int t = 1; t < 30; ++t) ASSERT_FALSE(env.step(still).truncated);
  const auto& r = env.step(still);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  const auto problems = check_env(env, 3, 5);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST(PointEnv, DenseRewardIsMinusDistance) {
  PointConfig c;
  c.reward = "dense";
  PointEnv env(c);
  const float obs[2] = {0.3f, 0.4f}, goal[2] = {0.0f, 0.0f};
  float r = 0;
  env.compute_reward(obs, obs, goal, 1, &r);
  EXPECT_NEAR(r, -0.5, 1e-6);
}

}  // namespace
}  // namespace sacher::envs
