// Random layouts, walls and the sensed feature sets of the UAV env: the draw's rules, the map
// carried by the observation and the task, rewards that read the row's own map, walls by hand,
// forced collisions at a wall, and the sensed features against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "sacher/core/check.h"
#include "sacher/core/config.h"
#include "sacher/envs/registry.h"
#include "sacher/envs/uav_env.h"
#include "sacher/envs/uav_planner.h"
#include "uav_flights.h"

namespace sacher::envs {
namespace {

using testing::clean_arrivals;
using testing::controller_named;

UavConfig random_config() {
  UavConfig c;
  c.layout = "random";
  return c;
}

// The obstacles of a random-layout task: its used slots.
std::vector<Obstacle> task_obstacles(const Task& task) {
  return uav_map(random_config(), task).obstacles;
}

TEST(UavLayouts, FixedLayoutKeepsThePapersSizes) {
  UavEnv env;
  EXPECT_EQ(env.spec().obs_dim, 5);
  core::Rng rng(1);
  EXPECT_EQ(env.sample_task(rng).size(), 5u);
  EXPECT_EQ(env.map().obstacles.size(), 9u);
}

TEST(UavLayouts, RandomDrawsFollowTheirRules) {
  const UavConfig c = random_config();
  UavEnv env(c);
  ASSERT_EQ(env.spec().obs_dim, 5 + 3 * 12);
  core::Rng rng(3);
  int total = 0;
  for (int i = 0; i < 200; ++i) {
    const Task task = env.sample_task(rng);
    ASSERT_EQ(task.size(), 5u + 3 * 12);
    const auto obstacles = task_obstacles(task);
    ASSERT_GE(obstacles.size(), 6u);
    ASSERT_LE(obstacles.size(), 12u);
    total += static_cast<int>(obstacles.size());
    for (size_t a = 0; a < obstacles.size(); ++a) {
      const Obstacle& o = obstacles[a];
      EXPECT_GE(o.r, 0.5);
      EXPECT_LE(o.r, 1.5);
      EXPECT_EQ(o.x, static_cast<double>(static_cast<float>(o.x)));  // carried exactly as float
      EXPECT_TRUE(o.x >= 0 && o.x <= 20 && o.y >= 0 && o.y <= 20);
      for (size_t b = 0; b < a; ++b) {
        const Obstacle& p = obstacles[b];
        EXPECT_GE(std::hypot(o.x - p.x, o.y - p.y) - o.r - p.r, 1.0 - 1e-9);
      }
      // starts and goals keep the clearance from every obstacle of their own map
      EXPECT_GT(std::hypot(task[0] - o.x, task[1] - o.y), o.r + 0.5);
      EXPECT_GT(std::hypot(task[3] - o.x, task[4] - o.y), o.r + 0.5);
    }
  }
  EXPECT_GT(total / 200.0, 8.0);  // uniform in [6, 12]: mean 9
  EXPECT_LT(total / 200.0, 10.0);
}

TEST(UavLayouts, LayoutSeedGivesOtherMapsForTheSameStream) {
  UavConfig c = random_config();
  const UavEnv a(c);
  core::Rng r1(5), r2(5);
  EXPECT_EQ(a.sample_task(r1), a.sample_task(r2));
  c.layout_seed = 1;
  const UavEnv b(c);
  core::Rng r3(5), r4(5);
  const Task ta = a.sample_task(r3), tb = b.sample_task(r4);
  EXPECT_NE(task_obstacles(ta)[0].x, task_obstacles(tb)[0].x);
}

TEST(UavLayouts, TheObservationCarriesTheTasksMapAndTheRewardReadsIt) {
  // GIVEN a random-layout task with one obstacle of radius 1 at (6, 10), the UAV at (4.6, 10)
  // heading +x: after one step x = 4.8, 1.2 m from the centre: 1.44 - 1 = 0.44 > c2 = 0.2, no
  // penalty; after two steps x = 5.0: 1 - 1 = 0 <= 0.2, the penalty c1 = 10 (and a collision).
  UavEnv env(random_config());
  Task task(5 + 3 * 12, 0.0);
  task[0] = 4.6, task[1] = 10.0, task[2] = 0.0, task[3] = 15.0, task[4] = 15.0;
  task[5] = 6.0, task[6] = 10.0, task[7] = 1.0;
  const GoalObs& start = env.reset(task);
  EXPECT_EQ(start.observation[5], 6.0f);
  EXPECT_EQ(start.observation[7], 1.0f);
  EXPECT_EQ(start.observation[8 + 2], 0.0f);  // an unused slot
  const float zero = 0.0f;
  const StepResult first = env.step(&zero);
  const double d2 = (15.0 - 4.8) * (15.0 - 4.8) + 25.0;
  EXPECT_NEAR(first.reward, -1e-3 * d2 - 1e-4 * 9.95 * 9.95, 1e-5);
  EXPECT_FALSE(first.info.collision);
  const StepResult& second = env.step(&zero);
  EXPECT_TRUE(second.info.collision);
  const double d2b = (15.0 - 5.0) * (15.0 - 5.0) + 25.0;
  EXPECT_NEAR(second.reward, -1e-3 * d2b - 1e-4 * 9.9 * 9.9 - 10.0, 1e-4);
  // AND the same reached row with its slot emptied (another episode's map) has no penalty
  std::vector<float> row = second.obs.observation;
  row[7] = 0.0f;
  float relabelled = 0;
  env.compute_reward(row.data(), second.obs.achieved_goal.data(), second.obs.desired_goal.data(), 1,
                     &relabelled);
  EXPECT_NEAR(relabelled, second.reward + 10.0f, 1e-4);
}

TEST(UavLayouts, WallsMakeLeavingTheArenaACollision) {
  // GIVEN a start at (19.5, 10) heading +x, zero torque: x = 19.7, 19.9, 20.1 after 1, 2, 3 steps.
  const Task task = {19.5, 10.0, 0.0, 5.0, 12.0};
  for (bool walls : {false, true}) {
    UavConfig c;
    c.walls = walls;
    UavEnv env(c);
    env.reset(task);
    const float zero = 0.0f;
    EXPECT_FALSE(env.step(&zero).info.collision);
    EXPECT_FALSE(env.step(&zero).info.collision);
    const StepResult& third = env.step(&zero);
    EXPECT_EQ(third.info.collision, walls);
    const double d2 = (20.1 - 5.0) * (20.1 - 5.0) + 4.0;
    EXPECT_NEAR(third.reward, -1e-3 * d2 - 1e-4 * 9.85 * 9.85 - (walls ? 10.0 : 0.0), 1e-4);
    // 0.1 m from the wall heading out: no torque sequence turns away in time, with walls only
    EXPECT_EQ(env.collision_forced({19.9, 10.0, 0.0, 5.0, 12.0}), std::optional<bool>(walls));
  }
}

TEST(UavLayouts, WallsKeepDrawnStartsInside) {
  UavConfig c = random_config();
  c.walls = true;
  const UavEnv env(c);
  core::Rng rng(11);
  for (int i = 0; i < 300; ++i) {
    const Task t = env.sample_task(rng);
    for (double v : {t[0], t[1], t[3], t[4]}) {  // wall_margin 4 m inside the arena
      EXPECT_GT(v, 4.0);
      EXPECT_LT(v, 16.0);
    }
  }
}

TEST(UavLayouts, RandomLayoutsWithWallsPassTheChecker) {
  UavConfig c = random_config();
  c.walls = true;
  UavEnv env(c);
  const auto problems = check_env(env, 4, 6);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST(UavLayouts, ForcedCollisionsReadTheTasksMap) {
  // GIVEN the head-on start of the fixed-map test (1.5 m from a unit obstacle, heading at it)
  // on a random-layout task whose map has that obstacle, and the same start with an empty map.
  UavEnv env(random_config());
  Task task(5 + 3 * 12, 0.0);
  task[0] = 3.5, task[1] = 5.0, task[2] = 0.0, task[3] = 12.0, task[4] = 12.0;
  Task empty = task;
  task[5] = 5.0, task[6] = 5.0, task[7] = 1.0;
  EXPECT_EQ(env.collision_forced(task), std::optional<bool>(true));
  EXPECT_EQ(env.collision_forced(empty), std::optional<bool>(false));
  EXPECT_THROW(env.collision_forced({3.5, 5.0, 0.0, 12.0, 12.0}), core::Error);  // no map
}

TEST(UavLayouts, AnEnclosedGoalIsUnsolvable) {
  // GIVEN a goal at (10, 10) inside a ring of 8 circles of radius 1.2 whose centres lie 2 m
  // from it, 45 degrees apart: neighbours are 2 * 2 sin(22.5 deg) = 1.53 m apart, less than
  // 2.4, so they overlap and no path leads in; the start (3, 3) is clear of them.
  UavEnv env(random_config());
  Task task(5 + 3 * 12, 0.0);
  task[0] = 3.0, task[1] = 3.0, task[2] = 0.0, task[3] = 10.0, task[4] = 10.0;
  Task open = task;
  for (int k = 0; k < 8; ++k) {
    task[5 + 3 * k] = 10.0 + 2.0 * std::cos(k * M_PI / 4);
    task[6 + 3 * k] = 10.0 + 2.0 * std::sin(k * M_PI / 4);
    task[7 + 3 * k] = 1.2;
    if (k != 2) {  // the same ring with the circle at 90 degrees left out: a way in
      open[5 + 3 * k] = task[5 + 3 * k], open[6 + 3 * k] = task[6 + 3 * k], open[7 + 3 * k] = 1.2;
    }
  }
  EXPECT_EQ(env.collision_forced(task), std::optional<bool>(true));
  EXPECT_EQ(env.collision_forced(open), std::optional<bool>(false));
}

TEST(UavLayouts, EveryFixedMapGoalIsReachable) {
  const UavConfig c;
  const UavEnv env(c);
  core::Rng rng(2);
  for (int i = 0; i < 300; ++i) {
    const Task t = env.sample_task(rng);
    EXPECT_TRUE(goal_reachable(planner_map(c), {t[0], t[1]}, {t[3], t[4]}));
  }
}

TEST(UavLayouts, ThePlannerReferenceIsOfferedWithRandomLayoutsAndBeatsPursuit) {
  // The map-aware planner is a reference of random layouts by default, of the fixed map on
  // request; through the controller interface it flies what plan_flight_path + WaypointPursuit
  // fly directly (tests/envs/test_uav_planner.cpp: 165 of these 200 fixed tasks clean).
  EXPECT_EQ(UavEnv().reference_controllers().size(), 3u);
  EXPECT_NO_THROW(controller_named(UavEnv(random_config()), "planner"));
  UavConfig fixed;
  fixed.planner_reference = true;
  UavEnv env(fixed);
  core::Rng rng(20220614);
  std::vector<Task> tasks;
  for (int i = 0; i < 200; ++i) tasks.push_back(env.sample_task(rng));
  const int planner = clean_arrivals(env, controller_named(env, "planner"), tasks);
  const int pursuit = clean_arrivals(env, controller_named(env, "pursuit"), tasks);
  EXPECT_GE(planner, 156);
  EXPECT_GT(planner, pursuit + 60);
  // AND on random layouts it beats pursuit as well (the same 100 tasks for both)
  UavEnv random(random_config());
  core::Rng rng2(20220614);
  std::vector<Task> random_tasks;
  for (int i = 0; i < 100; ++i) random_tasks.push_back(random.sample_task(rng2));
  const int random_planner =
      clean_arrivals(random, controller_named(random, "planner"), random_tasks);
  const int random_pursuit =
      clean_arrivals(random, controller_named(random, "pursuit"), random_tasks);
  std::printf("planner: fixed %d / 200 clean (pursuit %d); random layouts %d / 100 (pursuit %d)\n",
              planner, pursuit, random_planner, random_pursuit);
  EXPECT_GT(random_planner, random_pursuit + 20);
}

TEST(UavLayouts, KeysAreReadAndCheckedByName) {
  core::Config node = core::Config::from_string(
      "name: uav\nlayout: random\nobstacle_count: [2, 4]\nobstacle_radius: [0.3, 0.6]\n"
      "obstacle_gap: 2.0\nwalls: true\nlayout_seed: 9\nsensed_obstacles: 2\nrays: 8\n"
      "sensor_range: 4.0\n",
      "t.yaml");
  const UavConfig c = load_uav_config(node);
  EXPECT_TRUE(c.random_layout());
  EXPECT_EQ(c.obstacle_count_min, 2);
  EXPECT_EQ(c.obstacle_count_max, 4);
  EXPECT_EQ(c.obstacle_radius_max, 0.6);
  EXPECT_EQ(c.obstacle_gap, 2.0);
  EXPECT_TRUE(c.walls);
  EXPECT_EQ(c.layout_seed, 9u);
  EXPECT_EQ(c.rays, 8);
  EXPECT_EQ(c.sensor_range, 4.0);
  for (const char* bad :
       {"layout: maze\n", "obstacle_count: [5, 3]\n", "obstacle_radius: [0, 1]\n", "rays: 0\n"}) {
    core::Config b = core::Config::from_string(std::string("name: uav\n") + bad, "t.yaml");
    try {
      load_uav_config(b);
      FAIL() << "accepted " << bad;
    } catch (const core::Error& e) {
      const std::string key = std::string(bad).substr(0, std::string(bad).find(':'));
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

// A raw random-layout row with 3 slots: x, y, z, psi, psi_dot, slots, gx, gy.
std::vector<float> raw_row(std::vector<Obstacle> obstacles, float x, float y, float psi) {
  std::vector<float> row = {x, y, 8.0f, psi, 0.1f};
  for (int k = 0; k < 3; ++k) {
    const bool used = k < static_cast<int>(obstacles.size());
    row.push_back(used ? static_cast<float>(obstacles[k].x) : 0.0f);
    row.push_back(used ? static_cast<float>(obstacles[k].y) : 0.0f);
    row.push_back(used ? static_cast<float>(obstacles[k].r) : 0.0f);
  }
  row.push_back(17.0f);
  row.push_back(16.0f);
  return row;
}

UavConfig three_slots() {
  UavConfig c = random_config();
  c.obstacle_count_min = 1;
  c.obstacle_count_max = 3;
  c.sensed_obstacles = 2;
  return c;
}

TEST(UavSensedFeatures, NearestWithinRangeWithBearingSurfaceAndRadius) {
  // From (2, 3), psi 0.5: the obstacle at (5, 5) r 1 is sqrt(13) = 3.606 m from its centre,
  // 2.606 m from its surface; the one at (2, 9) r 0.5 is 5.5 m from its surface, beyond R = 5.
  UavConfig c = three_slots();
  const std::vector<float> row = raw_row({{2.0, 9.0, 0.5}, {5.0, 5.0, 1.0}}, 2.0f, 3.0f, 0.5f);
  const core::InputFeatures f = UavEnv(c).input_features("sensed_nearest");
  ASSERT_EQ(f.output_dim, 9 + 8);
  ASSERT_EQ(f.input_dim(), 5 + 9 + 2);
  std::vector<float> out(f.output_dim);
  f.compute(row.data(), 1, out.data());
  const double b = std::atan2(2.0, 3.0) - 0.5;
  EXPECT_NEAR(out[9], std::cos(b), 1e-6);
  EXPECT_NEAR(out[10], std::sin(b), 1e-6);
  EXPECT_NEAR(out[11], (std::sqrt(13.0) - 1.0) / 5.0, 1e-6);
  EXPECT_NEAR(out[12], 1.0 / 5.0, 1e-7);  // radius / (L / 2)
  EXPECT_EQ(std::vector<float>(out.begin() + 13, out.end()),
            (std::vector<float>{0.0f, 0.0f, 1.0f, 0.0f}));  // nothing else within R
  // AND with R = 6 the second is seen, behind the first
  c.sensor_range = 6.0;
  UavEnv(c).input_features("sensed_nearest").compute(row.data(), 1, out.data());
  const double b2 = M_PI / 2 - 0.5;
  EXPECT_NEAR(out[13], std::cos(b2), 1e-6);
  EXPECT_NEAR(out[14], std::sin(b2), 1e-6);
  EXPECT_NEAR(out[15], 5.5 / 6.0, 1e-6);
  EXPECT_NEAR(out[16], 0.5 / 5.0, 1e-7);
}

TEST(UavSensedFeatures, RangeSensorRaysHitObstaclesAndWalls) {
  // From (2, 3), psi 0, 4 rays (east, north, west, south), R = 5, the obstacle at (5, 3) r 1:
  // east hits its surface 2 m away; north finds nothing (the wall is 17 m away); west meets the
  // wall x = 0 at 2 m and south the wall y = 0 at 3 m, with walls only.
  UavConfig c = three_slots();
  c.rays = 4;
  const std::vector<float> row = raw_row({{5.0, 3.0, 1.0}}, 2.0f, 3.0f, 0.0f);
  for (bool walls : {false, true}) {
    c.walls = walls;
    const core::InputFeatures f = UavEnv(c).input_features("range_sensor");
    ASSERT_EQ(f.output_dim, 9 + 4);
    std::vector<float> out(f.output_dim);
    f.compute(row.data(), 1, out.data());
    EXPECT_NEAR(out[9], 0.4, 1e-6);
    EXPECT_NEAR(out[10], 1.0, 1e-6);
    EXPECT_NEAR(out[11], walls ? 0.4 : 1.0, 1e-6);
    EXPECT_NEAR(out[12], walls ? 0.6 : 1.0, 1e-6);
  }
  // AND from inside the obstacle every ray reads 0
  const std::vector<float> inside = raw_row({{5.0, 3.0, 1.0}}, 5.2f, 3.1f, 0.3f);
  std::vector<float> out(13);
  UavEnv(c).input_features("range_sensor").compute(inside.data(), 1, out.data());
  for (int j = 9; j < 13; ++j) EXPECT_EQ(out[j], 0.0f);
}

TEST(UavSensedFeatures, FixedMapSetsReadTheConfigsObstacles) {
  // On the fixed map the sensed sets take the paper's nine obstacles; from (2, 3) psi 0.5 the
  // nearest surface is (5, 5)'s at 2.606 m, then (5, 10) and (10, 5) beyond R = 5.
  const core::InputFeatures f = UavEnv().input_features("sensed_nearest");
  ASSERT_EQ(f.input_dim(), 7);
  const float row[7] = {2.0f, 3.0f, 8.0f, 0.5f, 0.1f, 17.0f, 16.0f};
  std::vector<float> out(f.output_dim);
  f.compute(row, 1, out.data());
  EXPECT_NEAR(out[11], (std::sqrt(13.0) - 1.0) / 5.0, 1e-6);
  EXPECT_EQ(out[15], 1.0f);  // second slot unseen
  EXPECT_EQ(out[19], 1.0f);  // third slot unseen
}

}  // namespace
}  // namespace sacher::envs
