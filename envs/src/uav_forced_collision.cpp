// Whether a collision is forced from a task's start: a depth-first search over yaw-torque
// sequences for one that keeps the UAV out of every obstacle for a horizon, and how long a
// start can hold its heading before none is left (see uav_env.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "sacher/core/check.h"
#include "sacher/envs/uav_env.h"
#include "sacher/envs/uav_planner.h"

namespace sacher::envs {
namespace {

// Whether nothing of the map lies within `reach` m of (x, y): then no flight of that length
// from there can collide, whatever its actions.
bool nothing_within(const UavMap& map, double x, double y, double reach) {
  if (map.walls && std::min({x - map.x_min, map.x_max - x, y - map.y_min, map.y_max - y}) <= reach)
    return false;
  for (const auto& o : map.obstacles)
    if (std::hypot(x - o.x, y - o.y) - o.r <= reach) return false;
  return true;
}

// The least cos(psi) over the interval [lo, hi] of headings.
double least_cos(double lo, double hi) {
  if (hi - lo >= 2 * M_PI) return -1.0;
  const double pi_at =
      M_PI + 2 * M_PI * std::ceil((lo - M_PI) / (2 * M_PI));  // first pi + 2 pi m >= lo
  return pi_at <= hi ? -1.0 : std::min(std::cos(lo), std::cos(hi));
}

// Whether every flight of `steps_left` steps from k leaves the arena through one wall, whatever
// its torques: the heading after j steps lies within psi + j dt psi_dot +- tau_max dt^2 j (j - 1)
// / 2, so the progress towards a wall after m steps is at least v1 dt times the sum of the least
// cosines over those intervals. Where that passes the wall (by more than rounding) within
// steps_left steps, every branch below k collides and the search may skip them all.
bool wall_certain(const UavConfig& c, const UavMap& map, const UavState& k, int steps_left) {
  if (!map.walls) return false;
  const double step = c.v1 * c.dt, spread = c.tau_max * c.dt * c.dt;
  // Each wall: the heading of its outward normal and the distance to it.
  const std::array<std::pair<double, double>, 4> walls = {{{0.0, map.x_max - k.x},
                                                           {M_PI / 2, map.y_max - k.y},
                                                           {M_PI, k.x - map.x_min},
                                                           {-M_PI / 2, k.y - map.y_min}}};
  for (const auto& [normal, distance] : walls) {
    if (distance > steps_left * step) continue;  // out of reach
    double progress = 0.0;
    for (int j = 0; j < steps_left; ++j) {
      const double centre = k.psi + j * c.dt * k.psi_dot - normal;
      const double half = spread * j * (j - 1) / 2.0;
      progress += step * least_cos(centre - half, centre + half);
      if (progress > distance + 1e-6) return true;
    }
  }
  return false;
}

// Appends to `actions` a sequence of `hold`-step constant actions in {+1, -1, 0} that stays
// clear of the map for `steps_left` more steps; false (actions unchanged) if none does.
bool find_clear_path(const UavConfig& c, const UavMap& map, const UavState& k, int steps_left,
                     int hold, std::vector<double>& actions) {
  if (steps_left <= 0) return true;
  // Where the rest of the flight cannot reach anything (each step moves v1 dt), the search below
  // would take its first branch, +1, at every level and succeed: append that at once. The
  // millimetre keeps the shortcut on the safe side of rounding.
  if (nothing_within(map, k.x, k.y, steps_left * c.v1 * c.dt + 1e-3)) {
    actions.insert(actions.end(), steps_left, 1.0);
    return true;
  }
  if (wall_certain(c, map, k, steps_left)) return false;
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
