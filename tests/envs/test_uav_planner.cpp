// The UAV planner (uav_planner.h): hand cases for the A* path (no obstacle, one obstacle, a
// start inside the inflation, enclosed goals, walls), the follower's action by hand, and the
// planner and follower flown through UavEnv on the fixed tasks against the pursuit controller.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "sacher/core/check.h"
#include "sacher/envs/uav_planner.h"

namespace sacher::envs {
namespace {

// The smallest distance from (cx, cy) to the path, sampled every 1 cm along each segment.
double closest_approach(const std::vector<Point2>& path, double cx, double cy) {
  double best = INFINITY;
  for (size_t i = 1; i < path.size(); ++i) {
    const Point2 a = path[i - 1], b = path[i];
    const int n = 1 + static_cast<int>(std::hypot(b[0] - a[0], b[1] - a[1]) / 0.01);
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      best =
          std::min(best, std::hypot(a[0] + t * (b[0] - a[0]) - cx, a[1] + t * (b[1] - a[1]) - cy));
    }
  }
  return best;
}

PlannerMap empty_map() { return PlannerMap{0.0, 20.0, 0.0, 20.0, false, {}}; }

// Twelve unit circles 3 m from (10, 10): neighbours 2 * 3 * sin(15 deg) = 1.55 m apart, so
// they overlap and enclose the centre.
PlannerMap ring_map() {
  PlannerMap map = empty_map();
  for (int i = 0; i < 12; ++i) {
    const double a = i * M_PI / 6;
    map.obstacles.push_back({10.0 + 3.0 * std::cos(a), 10.0 + 3.0 * std::sin(a), 1.0});
  }
  return map;
}

// Unit circles on x = 10 every 1.5 m from y = 0 to 21: a barrier from wall to wall.
PlannerMap barrier_map(bool walls) {
  PlannerMap map = empty_map();
  map.walls = walls;
  for (int i = 0; i <= 14; ++i) map.obstacles.push_back({10.0, 1.5 * i, 1.0});
  return map;
}

TEST(UavPlanner, NoObstaclesGiveTheStraightSegment) {
  // GIVEN an empty arena WHEN planning from (2, 3) to (14, 8) THEN the path is the segment
  // itself and its length the 5-12-13 hypotenuse.
  const auto path = plan_path(empty_map(), {2.0, 3.0}, {14.0, 8.0});
  ASSERT_TRUE(path.has_value());
  ASSERT_EQ(path->size(), 2u);
  EXPECT_EQ((*path)[0], (Point2{2.0, 3.0}));
  EXPECT_EQ((*path)[1], (Point2{14.0, 8.0}));
  EXPECT_DOUBLE_EQ(path_length(*path), 13.0);
  EXPECT_TRUE(goal_reachable(empty_map(), {2.0, 3.0}, {14.0, 8.0}));
}

TEST(UavPlanner, OneObstacleOnTheLineIsPassedAtTheInflation) {
  // GIVEN a unit circle at (10, 10) between (2, 10) and (18, 10), inflation 1 m: every point of
  // the path keeps 2 m from the centre.
  PlannerMap map = empty_map();
  map.obstacles.push_back({10.0, 10.0, 1.0});
  PlannerOptions options;
  options.inflation = 1.0;
  const auto path = plan_path(map, {2.0, 10.0}, {18.0, 10.0}, options);
  ASSERT_TRUE(path.has_value());
  EXPECT_GE(path->size(), 3u);
  EXPECT_EQ(path->front(), (Point2{2.0, 10.0}));
  EXPECT_EQ(path->back(), (Point2{18.0, 10.0}));
  EXPECT_GE(closest_approach(*path, 10.0, 10.0), 2.0 - 1e-9);
  // By hand: no path that keeps out of the 2 m disc is shorter than the two tangents
  // 2 sqrt(8^2 - 2^2) = 15.492 and the arc between them 2 (pi - 2 acos(2 / 8)) = 1.011, 16.503
  // in all; the half-circle detour 6 + 2 pi + 6 = 18.283 is longer than the path.
  const double length = path_length(*path);
  EXPECT_GT(length, 16.503);
  EXPECT_LT(length, 18.283);
  EXPECT_LT(length, 16.503 * 1.02);  // the grid and the shortcuts lose at most 2 %
  // AND with zero inflation the path may pass closer, down to the circle itself
  options.inflation = 0.0;
  const auto tight = plan_path(map, {2.0, 10.0}, {18.0, 10.0}, options);
  ASSERT_TRUE(tight.has_value());
  EXPECT_GT(closest_approach(*tight, 10.0, 10.0), 1.0);
  EXPECT_LT(path_length(*tight), length);
}

TEST(UavPlanner, AStartInsideTheInflationLeavesWithoutComingCloser) {
  // GIVEN a start 1.5 m from the centre of a unit circle (inside the 2 m inflation, outside
  // the circle)
  PlannerMap map = empty_map();
  map.obstacles.push_back({10.0, 10.0, 1.0});
  // WHEN the goal lies straight away from the circle THEN the segment is the path: it only
  // moves away
  const auto away = plan_path(map, {11.5, 10.0}, {18.0, 10.0});
  ASSERT_TRUE(away.has_value());
  EXPECT_EQ(away->size(), 2u);
  // WHEN the goal lies behind the circle THEN a path goes round, never closer than the start
  // was (1.5 m), and from its second waypoint on at least the full 2 m
  const auto round = plan_path(map, {11.5, 10.0}, {2.0, 10.0});
  ASSERT_TRUE(round.has_value());
  EXPECT_GE(closest_approach(*round, 10.0, 10.0), 1.5 - 1e-9);
  const std::vector<Point2> rest(round->begin() + 1, round->end());
  EXPECT_GE(closest_approach(rest, 10.0, 10.0), 2.0 - 1e-9);
  // AND the same holds for a goal inside the inflation: the last segment ends there
  const auto to_near = plan_path(map, {2.0, 10.0}, {11.5, 10.0});
  ASSERT_TRUE(to_near.has_value());
  EXPECT_EQ(to_near->back(), (Point2{11.5, 10.0}));
  EXPECT_GE(closest_approach(*to_near, 10.0, 10.0), 1.5 - 1e-9);
}

TEST(UavPlanner, StartOrGoalInsideARealObstacleHasNoPath) {
  PlannerMap map = empty_map();
  map.obstacles.push_back({10.0, 10.0, 1.0});
  EXPECT_FALSE(plan_path(map, {10.0, 10.5}, {18.0, 10.0}).has_value());
  EXPECT_FALSE(plan_path(map, {2.0, 10.0}, {10.5, 10.0}).has_value());
  EXPECT_FALSE(plan_path(map, {11.0, 10.0}, {18.0, 10.0}).has_value());  // on the circle: inside
  EXPECT_FALSE(goal_reachable(map, {2.0, 10.0}, {10.5, 10.0}));
  // AND with walls a start outside the arena has none either
  map.walls = true;
  EXPECT_FALSE(plan_path(map, {-0.5, 10.0}, {18.0, 10.0}).has_value());
  EXPECT_THROW(plan_path(map, {2.0, 10.0}, {18.0, 10.0}, PlannerOptions{0.0}), core::Error);
}

TEST(UavPlanner, AGoalEnclosedByARingIsUnreachable) {
  const PlannerMap map = ring_map();
  // The centre is 3 m from every circle: free, but enclosed.
  EXPECT_FALSE(plan_path(map, {2.0, 2.0}, {10.0, 10.0}).has_value());
  EXPECT_FALSE(goal_reachable(map, {2.0, 2.0}, {10.0, 10.0}));
  EXPECT_FALSE(goal_reachable(map, {10.0, 10.0}, {2.0, 2.0}));  // nor out of it
  // AND a goal outside the ring is reached around it
  EXPECT_TRUE(goal_reachable(map, {2.0, 2.0}, {18.0, 18.0}));
  const auto path = plan_path(map, {2.0, 2.0}, {18.0, 18.0});
  ASSERT_TRUE(path.has_value());
  for (const auto& o : map.obstacles) EXPECT_GE(closest_approach(*path, o.x, o.y), 2.0 - 1e-9);
}

TEST(UavPlanner, ABarrierFromWallToWallBlocksOnlyWithWalls) {
  // GIVEN unit circles 1.5 m apart on x = 10 from y = 0 to 21
  const auto walled = plan_path(barrier_map(true), {5.0, 10.0}, {15.0, 10.0});
  EXPECT_FALSE(walled.has_value());
  EXPECT_FALSE(goal_reachable(barrier_map(true), {5.0, 10.0}, {15.0, 10.0}));
  // WHEN there are no walls THEN the margin beyond the arena lets the path go round an end:
  // below y = -2 (the first circle, inflated) or above y = 23 (the last one)
  const auto open = plan_path(barrier_map(false), {5.0, 10.0}, {15.0, 10.0});
  ASSERT_TRUE(open.has_value());
  EXPECT_TRUE(goal_reachable(barrier_map(false), {5.0, 10.0}, {15.0, 10.0}));
  // By hand: the way round the lower end, 2 * hypot(5, 12) = 26 m, is a lower bound.
  EXPECT_GT(path_length(*open), 26.0);
  bool beyond = false;
  for (const auto& p : *open) beyond = beyond || p[1] < 0.0 || p[1] > 20.0;
  EXPECT_TRUE(beyond);
}

TEST(UavPlanner, PlansAreDeterministic) {
  const PlannerMap map = planner_map(UavConfig());
  UavEnv env;
  core::Rng rng(3);
  for (int i = 0; i < 20; ++i) {
    const Task t = env.sample_task(rng);
    const auto a = plan_path(map, {t[0], t[1]}, {t[3], t[4]});
    const auto b = plan_path(map, {t[0], t[1]}, {t[3], t[4]});
    ASSERT_TRUE(a.has_value()) << "task " << i;
    ASSERT_TRUE(b.has_value());
    EXPECT_EQ(*a, *b);
    EXPECT_EQ(plan_flight_path(map, {t[0], t[1]}, t[2], {t[3], t[4]}),
              plan_flight_path(map, {t[0], t[1]}, t[2], {t[3], t[4]}));
  }
}

TEST(UavPlanner, FlightPathLeavesStraightAheadAndTurnsRoundOneSide) {
  // GIVEN a start at (10, 10) heading +x and a goal 6 m behind it, no obstacles
  const auto path = plan_flight_path(empty_map(), {10.0, 10.0}, 0.0, {4.0, 10.0});
  ASSERT_TRUE(path.has_value());
  // THEN it flies the 2 m lead-in first
  ASSERT_GE(path->size(), 3u);
  EXPECT_EQ((*path)[0], (Point2{10.0, 10.0}));
  EXPECT_NEAR((*path)[1][0], 12.0, 1e-12);
  EXPECT_NEAR((*path)[1][1], 10.0, 1e-12);
  // AND keeps out of both turn circles (centres (10, 12) and (10, 8), radius 2, inflated by
  // 1 m), beyond the lead-in point, which is sqrt(2^2 + 2^2) = 2.83 m from each centre
  const std::vector<Point2> rest(path->begin() + 1, path->end());
  EXPECT_GE(closest_approach(rest, 10.0, 12.0), std::sqrt(8.0) - 1e-9);
  EXPECT_GE(closest_approach(rest, 10.0, 8.0), std::sqrt(8.0) - 1e-9);
  // AND where the lead-in would enter an obstacle, it is the plain plan
  PlannerMap blocked = empty_map();
  blocked.obstacles.push_back({12.5, 10.0, 1.0});
  EXPECT_EQ(plan_flight_path(blocked, {10.0, 10.0}, 0.0, {4.0, 10.0}),
            plan_path(blocked, {10.0, 10.0}, {4.0, 10.0}));
}

TEST(UavPlanner, FollowerActionByHand) {
  const UavConfig config;  // tau_max = 0.5
  const std::vector<Point2> line = {{0.0, 0.0}, {20.0, 0.0}};
  // GIVEN the path along +x, look-ahead 4 m, kp = kd = 4
  // WHEN 5 cm left of its start, heading +x THEN the pursued point is (4, 0): e = atan(-0.05/4)
  // = -0.0125, tau = -0.05, action -0.1
  WaypointPursuit a(line, config);
  EXPECT_NEAR(a.action(0.0, 0.05, 0.0, 0.0), 4.0 * std::atan2(-0.05, 4.0) / 0.5, 1e-12);
  // WHEN on the path, heading along it, turning at 0.1 rad/s THEN only the damping acts: -0.8
  WaypointPursuit b(line, config);
  EXPECT_NEAR(b.action(5.0, 0.0, 0.0, 0.1), -0.8, 1e-12);
  // WHEN 1 m off THEN e = atan(-1/4) = -0.245 asks for -0.98 and the torque clips at -tau_max
  WaypointPursuit c(line, config);
  EXPECT_DOUBLE_EQ(c.action(0.0, 1.0, 0.0, 0.0), -1.0);
  // AND the closest point only moves forward: after (10, 0), the state (1, 1) pursues (14, 0),
  // e = atan(-1/13) = -0.0768, action 4 e / 0.5 = -0.614 (not -1, as (5, 0) would ask)
  c.action(10.0, 0.0, 0.0, 0.0);
  EXPECT_NEAR(c.action(1.0, 1.0, 0.0, 0.0), 4.0 * std::atan2(-1.0, 13.0) / 0.5, 1e-12);
  // AND round a corner the pursued point is measured along the path: from (18, 0) on the path
  // (0,0)-(20,0)-(20,10) 4 m on is (20, 2), bearing pi/4; kp = kd = 0.5: action 0.5 pi/4 / 0.5
  PursuitGains soft;
  soft.kp = soft.kd = 0.5;
  WaypointPursuit d({{0.0, 0.0}, {20.0, 0.0}, {20.0, 10.0}}, config, soft);
  EXPECT_NEAR(d.action(18.0, 0.0, 0.0, 0.0), M_PI / 4, 1e-12);
  // AND the bearing error is wrapped: on the path along -x, 0.8 m right of its start, the
  // pursued point (-4, 0) bears atan2(0.8, -4) = 2.944; from heading -3.0 that is 5.944, or
  // -0.339 wrapped: action 0.5 (-0.339) / 0.5 (unwrapped it would clip at +1)
  WaypointPursuit e({{0.0, 0.0}, {-20.0, 0.0}}, config, soft);
  EXPECT_NEAR(e.action(0.0, -0.8, -3.0, 0.0), std::atan2(0.8, -4.0) + 3.0 - 2 * M_PI, 1e-12);
  EXPECT_THROW(WaypointPursuit({}, config), core::Error);
}

struct FlightCounts {
  int clean = 0;           // arrived, no collision on any step
  int clean_unforced = 0;  // the same, on the tasks without a forced collision
};

// Flies each task through UavEnv for up to max_steps with the controller `act`, which is
// reset per task by `start` and reads the observation [x, y, z, psi, psi_dot].
template <class Start, class Act>
FlightCounts fly(UavEnv& env, const std::vector<Task>& tasks, const std::vector<bool>& forced,
                 Start start, Act act) {
  FlightCounts counts;
  for (size_t i = 0; i < tasks.size(); ++i) {
    start(tasks[i]);
    const GoalObs* obs = &env.reset(tasks[i]);
    bool collided = false, arrived = false;
    for (int t = 0; t < env.config().max_steps; ++t) {
      const float action = static_cast<float>(act(obs->observation.data(), tasks[i]));
      const StepResult& r = env.step(&action);
      obs = &r.obs;
      collided = collided || r.info.collision;
      arrived = arrived || r.info.success;
      if (r.terminated || r.truncated) break;
    }
    const bool clean = arrived && !collided;
    counts.clean += clean;
    counts.clean_unforced += clean && !forced[i];
  }
  return counts;
}

TEST(UavPlanner, PlannerAndFollowerFlyTheFixedTasksBetterThanPursuit) {
  // GIVEN the first 200 tasks of the default env drawn by Rng(20220614) (the tasks the
  // defaults were tuned on) and which of them force a collision
  const UavConfig config;
  UavEnv env(config);
  core::Rng rng(20220614);
  std::vector<Task> tasks;
  std::vector<bool> forced;
  for (int i = 0; i < 200; ++i) {
    tasks.push_back(env.sample_task(rng));
    forced.push_back(*env.collision_forced(tasks.back()));
  }
  const int n_forced = static_cast<int>(std::count(forced.begin(), forced.end(), true));
  const PlannerMap map = planner_map(config);

  // WHEN the pursuit reference controller flies them
  ControllerFn pursuit;
  for (const auto& c : env.reference_controllers())
    if (c.name == "pursuit") pursuit = c.make(0);
  ASSERT_TRUE(pursuit);
  const FlightCounts reference = fly(
      env, tasks, forced, [](const Task&) {},
      [&](const float* o, const Task& t) {
        const float row[7] = {
            o[0], o[1], o[2], o[3], o[4], static_cast<float>(t[3]), static_cast<float>(t[4])};
        float a = 0.0f;
        pursuit(row, &a);
        return static_cast<double>(a);
      });
  // AND the follower flies plan_flight_path's paths (and, apart, plan_path's: heading-blind)
  std::optional<WaypointPursuit> follower;
  auto follow = [&](const float* o, const Task&) {
    return follower->action(o[0], o[1], o[3], o[4]);
  };
  const FlightCounts flight = fly(
      env, tasks, forced,
      [&](const Task& t) {
        const auto path = plan_flight_path(map, {t[0], t[1]}, t[2], {t[3], t[4]});
        ASSERT_TRUE(path.has_value());
        follower.emplace(*path, config);
      },
      follow);
  const FlightCounts blind = fly(
      env, tasks, forced,
      [&](const Task& t) {
        const auto path = plan_path(map, {t[0], t[1]}, {t[3], t[4]});
        ASSERT_TRUE(path.has_value());
        follower.emplace(*path, config);
      },
      follow);
  std::cout << "forced " << n_forced << " of 200; clean (unforced): plan_flight_path + follower "
            << flight.clean << " (" << flight.clean_unforced << "), plan_path + follower "
            << blind.clean << " (" << blind.clean_unforced << "), pursuit " << reference.clean
            << " (" << reference.clean_unforced << ")\n";

  // THEN (measured: 20 forced; 165 clean, 165 of the 180 unforced; heading-blind 89; pursuit
  // 75) the planner and follower keep a floor a little below that and beat pursuit
  EXPECT_GT(n_forced, 10);
  EXPECT_LT(n_forced, 30);
  EXPECT_GE(flight.clean, 156);  // 78 %
  EXPECT_GE(flight.clean_unforced, 156);
  EXPECT_EQ(flight.clean, flight.clean_unforced);  // no controller flies a forced task cleanly
  EXPECT_GE(blind.clean, 80);                      // 40 %
  EXPECT_GT(blind.clean, reference.clean);
  EXPECT_GT(flight.clean, reference.clean + 60);
  EXPECT_EQ(reference.clean, reference.clean_unforced);
}

}  // namespace
}  // namespace sacher::envs
