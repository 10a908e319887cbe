// Whether a collision is forced from a task's start: a depth-first search over yaw-torque
// sequences for one that keeps the UAV out of every obstacle for a horizon, and how long a
// start can hold its heading before none is left (see uav_env.h).
#include <algorithm>
#include <cmath>

#include "sacher/core/check.h"
#include "sacher/envs/uav_env.h"
#include "sacher/envs/uav_planner.h"

namespace sacher::envs {
namespace {

// Appends to `actions` a sequence of `hold`-step constant actions in {+1, -1, 0} that stays
// clear of the map for `steps_left` more steps; false (actions unchanged) if none does.
bool find_clear_path(const UavConfig& c, const UavMap& map, const UavState& k, int steps_left,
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
    if (find_clear_path(c, map, next, steps_left - n, hold, actions)) return true;
    actions.resize(actions.size() - n);
  }
  return false;
}

}  // namespace

std::optional<std::vector<double>> uav_clear_start(const UavConfig& config, const Task& task,
                                                   int horizon_steps, int hold_steps) {
  const UavMap map = uav_map(config, task);
  SACHER_CHECK(horizon_steps >= 1 && hold_steps >= 1,
               "uav_clear_start: horizon and hold must be >= 1 step, got "
                   << horizon_steps << " and " << hold_steps);
  const UavState start{task[0], task[1], config.z0, task[2], config.psi_dot0};
  std::vector<double> actions;
  actions.reserve(horizon_steps);
  if (!find_clear_path(config, map, start, horizon_steps, hold_steps, actions)) return std::nullopt;
  return actions;
}

int uav_start_margin(const UavConfig& config, const Task& task, int max_steps, int horizon_steps,
                     int hold_steps) {
  SACHER_CHECK(max_steps >= 0, "uav_start_margin: max_steps must be >= 0, got " << max_steps);
  if (!uav_clear_start(config, task, horizon_steps, hold_steps)) return -1;
  const UavMap map = uav_map(config, task);
  UavState state{task[0], task[1], config.z0, task[2], config.psi_dot0};
  std::vector<double> actions;
  for (int k = 1; k <= max_steps; ++k) {
    state = uav_kinematics_step(config, state, 0.0);
    actions.clear();
    if (map.collides(state.x, state.y) ||
        !find_clear_path(config, map, state, horizon_steps, hold_steps, actions))
      return k - 1;
  }
  return max_steps;
}

std::optional<bool> UavEnv::collision_forced(const Task& task) const {
  if (!uav_clear_start(config_, task)) return true;
  if (!config_.random_layout()) return false;
  return !goal_reachable(planner_map(uav_map(config_, task)), {task[0], task[1]},
                         {task[3], task[4]});
}

std::optional<int> UavEnv::start_margin(const Task& task, int max_steps) const {
  return uav_start_margin(config_, task, max_steps);
}

}  // namespace sacher::envs
