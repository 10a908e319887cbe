// The UAV input feature sets (uav_features.cpp) against values worked out by another route:
// the bearing error from atan2 instead of the body-frame projection, the nearest obstacles by
// listing the distances by hand. (Their TorchScript twin is checked against these in
// tests/agents: the exported policy computes the same features.)
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sacher/core/check.h"
#include "sacher/envs/point_env.h"
#include "sacher/envs/uav_env.h"

namespace sacher::envs {
namespace {

// x, y, z, psi, psi_dot, gx, gy
const float kRow[7] = {2.0f, 3.0f, 8.0f, 0.5f, 0.1f, 17.0f, 16.0f};

TEST(UavFeatures, OffersRawGoalRelativeAndObstacleSets) {
  UavEnv env;
  EXPECT_EQ(env.input_feature_sets(),
            (std::vector<std::string>{"raw", "goal_relative", "goal_obstacle", "goal_obstacles2",
                                      "sensed_nearest", "range_sensor"}));
  UavConfig empty;
  empty.obstacles.clear();
  EXPECT_EQ(UavEnv(empty).input_feature_sets(),
            (std::vector<std::string>{"raw", "goal_relative", "range_sensor"}));
  UavConfig random;
  random.layout = "random";
  EXPECT_EQ(UavEnv(random).input_feature_sets(),
            (std::vector<std::string>{"raw", "goal_relative", "sensed_nearest", "range_sensor"}));
  EXPECT_EQ(PointEnv().input_feature_sets(), (std::vector<std::string>{"raw"}));
}

TEST(UavFeatures, RawIsTheIdentity) {
  const core::InputFeatures f = UavEnv().input_features("raw");
  EXPECT_TRUE(f.identity());
  ASSERT_EQ(f.output_dim, 7);
  float out[7];
  f.compute(kRow, 1, out);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(out[i], kRow[i]);
}

TEST(UavFeatures, GoalRelativeMatchesTheBearingByAtan2) {
  const core::InputFeatures f = UavEnv().input_features("goal_relative");
  ASSERT_EQ(f.output_dim, 9);
  ASSERT_EQ(f.input_dim(), 7);
  float out[9];
  f.compute(kRow, 1, out);
  const double e = std::atan2(16.0 - 3.0, 17.0 - 2.0) - 0.5;
  EXPECT_NEAR(out[0], std::cos(e), 1e-6);
  EXPECT_NEAR(out[1], std::sin(e), 1e-6);
  EXPECT_NEAR(out[2], std::hypot(15.0, 13.0) / 10.0, 1e-6);  // L = 10 m
  EXPECT_NEAR(out[3], 8.0 / 10.0, 1e-7);                     // z / z0
  EXPECT_NEAR(out[4], 0.1, 1e-7);
  EXPECT_NEAR(out[5], (2.0 - 10.0) / 10.0, 1e-7);
  EXPECT_NEAR(out[6], (3.0 - 10.0) / 10.0, 1e-7);
  EXPECT_NEAR(out[7], std::cos(0.5), 1e-7);
  EXPECT_NEAR(out[8], std::sin(0.5), 1e-7);
}

TEST(UavFeatures, NearestObstaclesInTheBodyFrame) {
  // From (2, 3) the obstacle centres at (5, 5), (5, 10), (10, 5) are 3.61, 7.62, 8.25 m away.
  const core::InputFeatures one = UavEnv().input_features("goal_obstacle");
  const core::InputFeatures two = UavEnv().input_features("goal_obstacles2");
  ASSERT_EQ(one.output_dim, 11);
  ASSERT_EQ(two.output_dim, 13);
  float a[11], b[13];
  one.compute(kRow, 1, a);
  two.compute(kRow, 1, b);
  const auto body = [](double ox, double oy, double& ahead, double& left) {
    const double r = std::hypot(ox, oy), bearing = std::atan2(oy, ox) - 0.5;
    ahead = r * std::cos(bearing) / 5.0;
    left = r * std::sin(bearing) / 5.0;
  };
  double ahead, left;
  body(3.0, 2.0, ahead, left);
  EXPECT_NEAR(a[9], ahead, 1e-6);
  EXPECT_NEAR(a[10], left, 1e-6);
  EXPECT_NEAR(b[9], ahead, 1e-6);
  EXPECT_NEAR(b[10], left, 1e-6);
  body(3.0, 7.0, ahead, left);
  EXPECT_NEAR(b[11], ahead, 1e-6);
  EXPECT_NEAR(b[12], left, 1e-6);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(a[i], b[i]);
}

TEST(UavFeatures, RowsAreIndependentInABatch) {
  const core::InputFeatures f = UavEnv().input_features("goal_obstacles2");
  float rows[14], batch[26], single[13];
  for (int i = 0; i < 7; ++i) rows[i] = kRow[i];
  const float other[7] = {12.0f, 9.0f, 3.0f, -2.5f, -0.3f, 1.0f, 18.0f};
  for (int i = 0; i < 7; ++i) rows[7 + i] = other[i];
  f.compute(rows, 2, batch);
  f.compute(other, 1, single);
  for (int i = 0; i < 13; ++i) EXPECT_EQ(batch[13 + i], single[i]);
}

TEST(UavFeatures, UnknownSetNamesWhatIsOffered) {
  try {
    UavEnv().input_features("polar");
    FAIL() << "unknown feature set accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "input features 'polar': env uav-landing-v0 offers {raw, goal_relative, "
                  "goal_obstacle, goal_obstacles2, sensed_nearest, range_sensor}"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(PointEnv().input_features("goal_relative"), core::Error);
}

}  // namespace
}  // namespace sacher::envs
