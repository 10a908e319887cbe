// The UAV env's map-aware reference controllers: the planner, the search and the sensed search
// (see uav_planner.h, uav_map_aware_controllers). A controller reads the raw row
// [x, y, z, psi, psi_dot, (the map), gx, gy] of obs_dim + 2 numbers.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "sacher/core/csv.h"
#include "sacher/envs/uav_planner.h"

namespace sacher::envs {
namespace {

// The flight plan of the current episode, made again whenever the goal or the map changes or the
// UAV is not where the last step left it (a new episode).
struct Flight {
  std::vector<float> key;       // the map slots and the goal the plan was made for
  double x = 0, y = 0;          // where the last step was
  std::vector<double> actions;  // search: the torque sequence found, played from `next`
  size_t next = 0;
  std::optional<WaypointPursuit> follower;  // planner (and search where it found none)
};

// Whether the row starts a new episode of `flight` (then its key becomes the row's).
bool new_episode(const UavConfig& config, int obs_dim, Flight& flight, const float* in) {
  const float *key = in + UavEnv::kStateDim, *key_end = in + obs_dim + 2;
  const bool moved_on =
      std::hypot(in[0] - flight.x, in[1] - flight.y) <= 1.5 * config.v1 * config.dt;
  const bool same_key = std::equal(key, key_end, flight.key.begin(), flight.key.end());
  flight.x = in[0], flight.y = in[1];
  if (!flight.key.empty() && same_key && moved_on) return false;
  flight.key.assign(key, key_end);
  return true;
}

// The task of the row: the UAV where it is now, the goal and the map.
Task task_of(int obs_dim, const float* in) {
  Task task = {in[0], in[1], in[3], in[obs_dim], in[obs_dim + 1]};
  task.insert(task.end(), in + UavEnv::kStateDim, in + obs_dim);
  return task;
}

// The planner's follower of plan_flight_path from where the row is (a straight line where no
// path exists).
WaypointPursuit follower_for(const UavConfig& config, int obs_dim, const Task& task,
                             const float* in) {
  const PlannerMap map = planner_map(uav_map(config, task));
  const Point2 start{in[0], in[1]}, goal{in[obs_dim], in[obs_dim + 1]};
  auto path = plan_flight_path(map, start, in[3], goal);
  return WaypointPursuit(path ? *path : std::vector<Point2>{start, goal}, config);
}

}  // namespace

ControllerFn sensed_search_controller(const UavConfig& config, int obs_dim, bool every_step) {
  struct Sight {
    Flight flight;
    int steps = 0;               // env steps of the episode so far
    std::vector<char> in_sight;  // per map slot, when the plan was made
  };
  auto sight = std::make_shared<Sight>();
  return [config, obs_dim, every_step, sight](const float* in, float* action) {
    Sight& s = *sight;
    if (new_episode(config, obs_dim, s.flight, in)) {
      Flight kept = std::move(s.flight);  // its key: the new episode's
      kept.actions.clear();
      s = Sight{};
      s.flight = std::move(kept);
    }
    const Task task = task_of(obs_dim, in);
    UavMap map = uav_map(config, task);
    std::vector<char> in_sight(map.obstacles.size());
    for (size_t k = 0; k < map.obstacles.size(); ++k) {
      const Obstacle& o = map.obstacles[k];
      in_sight[k] = std::hypot(o.x - in[0], o.y - in[1]) - o.r <= config.sensor_range;
    }
    if (s.steps == 0 || every_step || in_sight != s.in_sight) {
      std::vector<Obstacle> seen;
      for (size_t k = 0; k < map.obstacles.size(); ++k)
        if (in_sight[k]) seen.push_back(map.obstacles[k]);
      map.obstacles = std::move(seen);
      const UavState state{in[0], in[1], in[2], in[3], in[4]};
      auto found = search_flight(config, map, state, s.steps, {task[3], task[4]});
      // Where none is found (a collision has become certain), the last plan goes on.
      if (found) s.flight.actions = std::move(*found), s.flight.next = 0;
      s.in_sight = std::move(in_sight);
    }
    ++s.steps;
    action[0] = s.flight.next < s.flight.actions.size()
                    ? static_cast<float>(s.flight.actions[s.flight.next++])
                    : 0.0f;
  };
}

std::vector<ReferenceController> uav_map_aware_controllers(const UavConfig& config, int obs_dim,
                                                           bool arrival_mode) {
  ReferenceController planner{
      "planner",
      "map-aware: a shortest path round the inflated obstacles (A* on a 0.25 m grid, leaving "
      "along the start heading), flown by pure pursuit",
      [config, obs_dim](uint64_t) -> ControllerFn {
        auto flight = std::make_shared<Flight>();
        return [config, obs_dim, flight](const float* in, float* action) {
          if (new_episode(config, obs_dim, *flight, in))
            flight->follower.emplace(follower_for(config, obs_dim, task_of(obs_dim, in), in));
          action[0] = static_cast<float>(flight->follower->action(in[0], in[1], in[3], in[4]));
        };
      }};
  if (!arrival_mode) return {planner};
  ReferenceController search{
      "search",
      "map- and model-aware: a hybrid A* over the env's own kinematics for a torque sequence "
      "that arrives with no collision, flown open loop; where it finds none, the planner",
      [config, obs_dim](uint64_t) -> ControllerFn {
        auto flight = std::make_shared<Flight>();
        return [config, obs_dim, flight](const float* in, float* action) {
          if (new_episode(config, obs_dim, *flight, in)) {
            const Task task = task_of(obs_dim, in);
            auto found = search_flight(config, task);
            flight->actions = found ? std::move(*found) : std::vector<double>{};
            flight->next = 0;
            flight->follower.reset();
            if (!found) flight->follower.emplace(follower_for(config, obs_dim, task, in));
          }
          if (flight->next < flight->actions.size()) {
            action[0] = static_cast<float>(flight->actions[flight->next++]);
            return;
          }
          if (!flight->follower)
            flight->follower.emplace(follower_for(config, obs_dim, task_of(obs_dim, in), in));
          action[0] = static_cast<float>(flight->follower->action(in[0], in[1], in[3], in[4]));
        };
      }};
  // What the learners' sensed feature sets know, given to the search: the obstacles whose
  // surface lies within sensor_range now (none remembered once out of sight), the walls (the
  // position in the arena is an input of every feature set) and the model. It plans again
  // when the episode starts and whenever the obstacles in sight change.
  ReferenceController sensed{
      "search_sensed",
      "model-aware, sees only the obstacles within sensor_range (" +
          core::format_number(config.sensor_range) +
          " m) and the walls: search_flight from the state reached whenever the obstacles in "
          "sight change, no memory of those out of sight",
      [config, obs_dim](uint64_t) -> ControllerFn {
        return sensed_search_controller(config, obs_dim, false);
      }};
  return {planner, search, sensed};
}

}  // namespace sacher::envs
