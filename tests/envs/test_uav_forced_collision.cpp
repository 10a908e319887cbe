// Forced collisions (uav_clear_start): a hand case each way, every clear path replayed through
// UavEnv, no random flight escaping a forced start, and one-step holds agreeing with two-step;
// the start margin (uav_start_margin) along a straight line and against collision_forced.
#include <gtest/gtest.h>

#include <algorithm>

#include "sacher/core/check.h"
#include "sacher/core/rng.h"
#include "sacher/envs/point_env.h"
#include "sacher/envs/uav_env.h"

namespace sacher::envs {
namespace {

// Flies `actions` from the task's start; true if any reached state is inside an obstacle.
bool collides(UavEnv& env, const Task& task, const std::vector<double>& actions) {
  env.reset(task);
  for (double a : actions) {
    const float action = static_cast<float>(a);
    const StepResult& r = env.step(&action);
    if (r.info.collision) return true;
    if (r.terminated || r.truncated) return false;
  }
  return false;
}

TEST(UavForcedCollision, HeadOnHalfAMetreFromAnObstacleIsForced) {
  // GIVEN a start 1.5 m from the centre of the obstacle at (5, 5), heading straight at it,
  // yaw rate 0. By hand: after 3 steps the yaw rate is at most 0.15 rad/s and the heading has
  // turned at most 0.005 + 0.01 = 0.015 rad, so the UAV is at x ~ 4.1, y within 0.002 of 5:
  // 0.9 m from the centre, inside, whatever the torques.
  const UavConfig config;
  const Task task = {3.5, 5.0, 0.0, 12.0, 12.0};
  EXPECT_FALSE(uav_clear_start(config, task).has_value());
  EXPECT_EQ(UavEnv(config).collision_forced(task), std::optional<bool>(true));
  // AND the straight flight hits at step 3 exactly
  UavEnv env(config);
  env.reset(task);
  const float zero = 0.0f;
  EXPECT_FALSE(env.step(&zero).info.collision);
  EXPECT_FALSE(env.step(&zero).info.collision);
  EXPECT_TRUE(env.step(&zero).info.collision);
}

TEST(UavForcedCollision, HeadingAwayOrFarEnoughAwayIsClear) {
  const UavConfig config;
  UavEnv env(config);
  for (const Task& task : {Task{3.5, 5.0, M_PI, 12.0, 12.0},    // the same start, heading away
                           Task{0.5, 5.0, 0.0, 12.0, 12.0}}) {  // 4.5 m away, heading at it
    const auto actions = uav_clear_start(config, task);
    ASSERT_TRUE(actions.has_value()) << task[0] << "," << task[2];
    EXPECT_EQ(actions->size(), 40u);
    EXPECT_FALSE(collides(env, task, *actions));
    EXPECT_EQ(env.collision_forced(task), std::optional<bool>(false));
  }
}

TEST(UavForcedCollision, ClearPathsReplayCleanAndForcedStartsDefeatRandomFlights) {
  const UavConfig config;
  UavEnv env(config);
  core::Rng rng(7);
  int forced = 0;
  for (int i = 0; i < 400; ++i) {
    const Task task = env.sample_task(rng);
    const auto actions = uav_clear_start(config, task);
    if (actions) {
      // THEN the returned torques keep the real env clear of every obstacle for 40 steps
      ASSERT_EQ(actions->size(), 40u);
      for (double a : *actions) ASSERT_TRUE(a == -1.0 || a == 0.0 || a == 1.0);
      ASSERT_FALSE(collides(env, task, *actions)) << "task " << i;
      continue;
    }
    ++forced;
    // THEN no random flight (torques drawn in [-1, 1], held 1-5 steps) escapes either
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<double> flight;
      while (flight.size() < 40) {
        const double a = core::uniform(rng, -1.0, 1.0);
        const auto hold = 1 + core::uniform_index(rng, 5);
        flight.insert(flight.end(), hold, a);
      }
      flight.resize(40);
      ASSERT_TRUE(collides(env, task, flight)) << "task " << i << " flight " << trial;
    }
  }
  // The paper's layout forces a collision in roughly one task in eleven (9.1 % of 100k draws).
  EXPECT_GT(forced, 20);
  EXPECT_LT(forced, 60);
}

TEST(UavForcedCollision, OneStepHoldsFindTheSameForcedTasks) {
  const UavConfig config;
  UavEnv env(config);
  core::Rng rng(11);
  int forced = 0;
  for (int i = 0; i < 150; ++i) {
    const Task task = env.sample_task(rng);
    const bool coarse = !uav_clear_start(config, task, 30, 2).has_value();
    const bool fine = !uav_clear_start(config, task, 30, 1).has_value();
    EXPECT_EQ(coarse, fine) << "task " << i;
    forced += fine;
  }
  EXPECT_GT(forced, 0);
}

TEST(UavForcedCollision, StartMarginCountsTheStepsLeftBeforeACollisionIsForced) {
  // GIVEN starts on the line y = 5 heading at the obstacle at (5, 5): each zero-torque step
  // flies 0.2 m along that line, so the start 0.2 j m further on has j steps less margin,
  // and the one just past the last clear step is forced.
  const UavConfig config;
  UavEnv env(config);
  const int far = uav_start_margin(config, {0.5, 5.0, 0.0, 12.0, 12.0}, 30);
  // By hand: the head-on start at 3.5 m (1.5 m from the centre) is forced, so at most
  // (3.5 - 0.5) / 0.2 = 15 steps can be left from 0.5 m; one at 4.5 m from the centre can wait.
  EXPECT_GE(far, 1);
  EXPECT_LT(far, 15);
  for (int j = 0; j <= far; ++j) {
    const Task task = {0.5 + 0.2 * j, 5.0, 0.0, 12.0, 12.0};
    EXPECT_EQ(uav_start_margin(config, task, 30), far - j) << "j = " << j;
    EXPECT_EQ(env.start_margin(task, 30), std::optional<int>(far - j));
  }
  const Task past = {0.5 + 0.2 * (far + 1), 5.0, 0.0, 12.0, 12.0};
  EXPECT_EQ(uav_start_margin(config, past, 30), -1);
  EXPECT_EQ(env.collision_forced(past), std::optional<bool>(true));
  // AND a start heading away from every obstacle keeps the whole margin asked for
  EXPECT_EQ(uav_start_margin(config, {3.5, 5.0, M_PI, 12.0, 12.0}, 10), 10);
  EXPECT_EQ(uav_start_margin(config, {0.5, 5.0, 0.0, 12.0, 12.0}, 0), 0);
}

TEST(UavForcedCollision, StartMarginIsMinusOneExactlyWhereACollisionIsForced) {
  const UavConfig config;
  UavEnv env(config);
  core::Rng rng(5);
  int forced = 0, tight = 0;
  for (int i = 0; i < 300; ++i) {
    const Task task = env.sample_task(rng);
    const int margin = uav_start_margin(config, task, 12);
    ASSERT_GE(margin, -1);
    ASSERT_LE(margin, 12);
    EXPECT_EQ(margin == -1, *env.collision_forced(task)) << "task " << i;
    forced += margin == -1;
    tight += margin >= 0 && margin < 12;
  }
  EXPECT_GT(forced, 0);
  EXPECT_GT(tight, 0);  // some starts can wait a little, not long
}

// The search as first written, without its two shortcuts (nothing within reach: take the first
// branch at once; a wall certain to be hit: give up the branch).
bool plain_clear_path(const UavConfig& c, const UavMap& map, const UavState& k, int steps_left,
                      int hold, std::vector<double>& actions) {
  if (steps_left <= 0) return true;
  const int n = std::min(hold, steps_left);
  for (double a : {1.0, -1.0, 0.0}) {
    UavState next = k;
    bool hit = false;
    for (int i = 0; i < n && !hit; ++i) {
      next = uav_kinematics_step(c, next, c.tau_max * a);
      hit = map.collides(next.x, next.y);
    }
    if (hit) continue;
    actions.insert(actions.end(), n, a);
    if (plain_clear_path(c, map, next, steps_left - n, hold, actions)) return true;
    actions.resize(actions.size() - n);
  }
  return false;
}

TEST(UavForcedCollision, TheShortcutsFindWhatThePlainSearchFinds) {
  // GIVEN 300 tasks of random maps with walls and 300 of the fixed map with walls (where the
  // wall shortcut prunes most), at a 3 s horizon so that the plain search stays quick
  int forced = 0;
  for (const bool random : {true, false}) {
    UavConfig config;
    config.walls = true;
    if (random) config.layout = "random";
    UavEnv env(config);
    core::Rng rng(5);
    for (int i = 0; i < 300; ++i) {
      const Task task = env.sample_task(rng);
      // WHEN both search from the start
      const auto found = uav_clear_start(config, task, 30, 2);
      std::vector<double> plain;
      const bool plain_found = plain_clear_path(
          config, uav_map(config, task), {task[0], task[1], config.z0, task[2], 0.0}, 30, 2, plain);
      // THEN they agree on whether a clear path exists, and on the path itself
      ASSERT_EQ(found.has_value(), plain_found) << "task " << i;
      if (found) EXPECT_EQ(*found, plain) << "task " << i;
      forced += !plain_found;
    }
  }
  EXPECT_GT(forced, 20);  // the failing searches, where the wall shortcut works, are tested
}

TEST(UavForcedCollision, BadArgumentsAreNamedAndOtherEnvsCannotTell) {
  const UavConfig config;
  EXPECT_THROW(uav_clear_start(config, {1.0, 2.0, 3.0}), core::Error);
  EXPECT_THROW(uav_clear_start(config, {1.0, 2.0, 0.0, 5.0, 5.0}, 0), core::Error);
  EXPECT_THROW(uav_clear_start(config, {1.0, 2.0, 0.0, 5.0, 5.0}, 40, 0), core::Error);
  PointEnv point;
  core::Rng rng(1);
  EXPECT_FALSE(point.collision_forced(point.sample_task(rng)).has_value());
  EXPECT_FALSE(point.start_margin(point.sample_task(rng), 12).has_value());
  EXPECT_THROW(uav_start_margin(config, {1.0, 2.0, 0.0, 5.0, 5.0}, -1), core::Error);
}

}  // namespace
}  // namespace sacher::envs
