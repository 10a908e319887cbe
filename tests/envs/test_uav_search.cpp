// The model-aware search of the UAV env (uav_planner.h, search_flight): hand cases (an open
// arena, an obstacle on the line, an enclosed goal, bad settings), and on random maps with walls
// the contract that every plan it finds flies cleanly through UavEnv, found for every task
// without a forced collision and for none with one, and the reference controller "search".
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "sacher/core/check.h"
#include "sacher/core/rng.h"
#include "sacher/envs/uav_env.h"
#include "sacher/envs/uav_planner.h"
#include "uav_flights.h"

namespace sacher::envs {
namespace {

UavConfig open_arena() {
  UavConfig c;
  c.obstacles.clear();
  return c;
}

UavConfig random_walls() {
  UavConfig c;
  c.layout = "random";
  c.walls = true;
  return c;
}

struct Flown {
  bool clean = false;  // arrived with no collision on any step
  int steps = 0;
};

// Flies the actions open loop through UavEnv from the task's start.
Flown fly(const UavConfig& config, const Task& task, const std::vector<double>& actions) {
  UavEnv env(config);
  env.reset(task);
  bool collided = false;
  Flown flown;
  for (double a : actions) {
    const float action = static_cast<float>(a);
    const StepResult& r = env.step(&action);
    ++flown.steps;
    collided = collided || r.info.collision;
    if (r.terminated || r.truncated) {
      flown.clean = r.info.success && !collided;
      break;
    }
  }
  return flown;
}

TEST(UavSearch, AnOpenArenaIsFlownStraightInTheFewestSteps) {
  // GIVEN no obstacles, a start at (2, 10) heading +x and the goal 10 m ahead
  const UavConfig config = open_arena();
  const Task task = {2.0, 10.0, 0.0, 12.0, 10.0};
  // WHEN the search plans
  const auto plan = search_flight(config, task);
  ASSERT_TRUE(plan.has_value());
  // THEN it holds the heading and, 1 mm inside the goal radius, plans ceil((10 - 0.999) / 0.2)
  // = 46 steps of 0.2 m (the last branch of 5 steps may turn, the flight before it is straight);
  // the env counts the arrival at 45 steps already, exactly 1 m from the goal
  EXPECT_EQ(plan->size(), 46u);
  EXPECT_TRUE(std::all_of(plan->begin(), plan->end() - 5, [](double a) { return a == 0.0; }));
  const Flown flown = fly(config, task, *plan);
  EXPECT_TRUE(flown.clean);
  EXPECT_EQ(flown.steps, 45);
}

TEST(UavSearch, AnObstacleOnTheLineIsFlownRound) {
  // GIVEN a 1.5 m circle halfway along the line from the start to the goal
  UavConfig config = open_arena();
  config.obstacles = {{7.0, 10.0, 1.5}};
  const Task task = {2.0, 10.0, 0.0, 12.0, 10.0};
  // WHEN the search plans
  const auto plan = search_flight(config, task);
  ASSERT_TRUE(plan.has_value());
  // THEN the flight turns (some action is not 0), takes longer than the straight 46 steps and
  // arrives cleanly in the env
  EXPECT_TRUE(std::any_of(plan->begin(), plan->end(), [](double a) { return a != 0.0; }));
  const Flown flown = fly(config, task, *plan);
  EXPECT_TRUE(flown.clean);
  EXPECT_GT(flown.steps, 46);
  EXPECT_LE(flown.steps, config.max_steps);
}

TEST(UavSearch, AnEnclosedGoalOrATooShortEpisodeHasNoPlan) {
  // GIVEN a goal inside a ring of twelve overlapping unit circles 3 m from (10, 10)
  UavConfig ring = open_arena();
  for (int i = 0; i < 12; ++i) {
    const double a = i * M_PI / 6;
    ring.obstacles.push_back({10.0 + 3.0 * std::cos(a), 10.0 + 3.0 * std::sin(a), 1.0});
  }
  EXPECT_FALSE(search_flight(ring, {2.0, 2.0, 0.0, 10.0, 10.0}).has_value());
  // AND an open arena where the episode ends (20 steps, 4 m) before the goal 10 m away
  UavConfig short_episode = open_arena();
  short_episode.max_steps = 20;
  EXPECT_FALSE(search_flight(short_episode, {2.0, 10.0, 0.0, 12.0, 10.0}).has_value());
}

TEST(UavSearch, BadSettingsAreNamed) {
  const Task task = {2.0, 10.0, 0.0, 12.0, 10.0};
  FlightSearchOptions o;
  o.hold_steps = 0;
  EXPECT_THROW(search_flight(open_arena(), task, o), core::Error);
  o = {};
  o.actions = {2.0};
  try {
    search_flight(open_arena(), task, o);
    FAIL() << "an action outside [-1, 1] was taken";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("in [-1, 1]; got 2"), std::string::npos) << e.what();
  }
}

TEST(UavSearch, OnRandomMapsWithWallsEveryPlanFliesCleanlyAndEveryUnforcedTaskHasOne) {
  // GIVEN the first 200 tasks of random maps with walls drawn by Rng(20220614) (the curve seed,
  // where the defaults were chosen) and which of them force a collision
  const UavConfig config = random_walls();
  UavEnv env(config);
  core::Rng rng(20220614);
  int forced = 0, found = 0, clean = 0, found_forced = 0;
  double planning_s = 0;  // printed, not checked
  std::vector<Task> tasks;
  for (int i = 0; i < 200; ++i) {
    tasks.push_back(env.sample_task(rng));
    const bool is_forced = *env.collision_forced(tasks.back());
    // WHEN the search plans each and its plan is flown open loop through the env
    const auto begin = std::chrono::steady_clock::now();
    const auto plan = search_flight(config, tasks.back());
    planning_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    forced += is_forced;
    if (!plan) continue;
    ++found;
    found_forced += is_forced;
    clean += fly(config, tasks.back(), *plan).clean;
  }
  std::printf("search: %d forced of 200; plans found %d, flown cleanly %d; %.1f ms per plan\n",
              forced, found, clean, 1e3 * planning_s / 200);
  // THEN every plan found arrives cleanly, none is found for a forced task, and (measured: 17
  // forced, 183 found) every unforced task has one
  EXPECT_EQ(clean, found);
  EXPECT_EQ(found_forced, 0);
  EXPECT_EQ(found, 200 - forced);
  EXPECT_GT(forced, 5);

  // AND the env's reference controller "search" flies the same through the controller interface
  const int by_search =
      testing::clean_arrivals(env, testing::controller_named(env, "search"), tasks);
  const int by_planner =
      testing::clean_arrivals(env, testing::controller_named(env, "planner"), tasks);
  std::printf("clean arrivals of 200: search %d, planner %d\n", by_search, by_planner);
  EXPECT_EQ(by_search, found);
  EXPECT_GT(by_search, by_planner);
}

TEST(UavSearch, TheSensedSearchFliesWhatTheSensorAllows) {
  // GIVEN the same 200 tasks of random maps with walls (17 forced)
  std::vector<Task> tasks;
  core::Rng rng(20220614);
  UavEnv draw(random_walls());
  for (int i = 0; i < 200; ++i) tasks.push_back(draw.sample_task(rng));
  // WHEN search_sensed flies them seeing the obstacles within the feature sets' 5 m, and
  // within 1 m
  auto clean_within = [&](double range) {
    UavConfig config = random_walls();
    config.sensor_range = range;
    UavEnv env(config);
    return testing::clean_arrivals(env, testing::controller_named(env, "search_sensed"), tasks);
  };
  const int five = clean_within(5.0), one = clean_within(1.0);
  std::printf("search_sensed: clean arrivals of 200 within 5 m %d, within 1 m %d\n", five, one);
  // THEN (measured: 183 and 124) 5 m of sight flies nearly every unforced task, replanning
  // round the obstacles as they come into view, and 1 m of sight comes too late to turn away
  EXPECT_GE(five, 178);
  EXPECT_LE(five, 183);
  EXPECT_LT(one, five - 30);
}

TEST(UavSearch, SearchingAtEveryStepFromWhatIsInSightFliesThemToo) {
  // GIVEN the first 60 of those tasks (7 forced)
  const UavConfig config = random_walls();
  UavEnv env(config);
  core::Rng rng(20220614);
  std::vector<Task> tasks;
  for (int i = 0; i < 60; ++i) tasks.push_back(env.sample_task(rng));
  // WHEN the sensed search plans afresh at every step, keeping no plan: its torque follows from
  // what the row shows now, as a feed-forward policy's does
  const int reactive = testing::clean_arrivals(
      env, sensed_search_controller(config, env.spec().obs_dim, true), tasks);
  const int whole_map =
      testing::clean_arrivals(env, testing::controller_named(env, "search"), tasks);
  std::printf("clean arrivals of 60: searching at every step within 5 m %d, whole map %d\n",
              reactive, whole_map);
  // THEN (measured: 53 and 53) it flies every task the whole map's search flies
  EXPECT_EQ(reactive, whole_map);
  EXPECT_GE(whole_map, 50);
}

TEST(UavSearch, OfferedInArrivalModeOnly) {
  UavConfig touchdown = random_walls();
  touchdown.success_mode = "touchdown";
  auto names = [](const UavEnv& env) {
    std::vector<std::string> out;
    for (const auto& c : env.reference_controllers()) out.push_back(c.name);
    return out;
  };
  EXPECT_EQ(names(UavEnv(random_walls())),
            (std::vector<std::string>{"random", "straight", "pursuit", "planner", "search",
                                      "search_sensed"}));
  EXPECT_EQ(names(UavEnv(touchdown)),
            (std::vector<std::string>{"random", "straight", "pursuit", "planner"}));
  EXPECT_EQ(names(UavEnv(UavConfig())),
            (std::vector<std::string>{"random", "straight", "pursuit"}));
}

}  // namespace
}  // namespace sacher::envs
