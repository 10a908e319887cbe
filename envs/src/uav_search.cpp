// A search over the UAV's own kinematics for a yaw-torque sequence that reaches the goal with no
// collision: a weighted hybrid A* (see uav_planner.h, search_flight).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <unordered_set>
#include <utility>

#include "sacher/core/check.h"
#include "sacher/envs/uav_planner.h"

namespace sacher::envs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The search keeps this much farther from every obstacle and wall, and this much closer to the
// goal, than the env asks [m]: a plan found from the observation's float start state then flies
// the same in the env's double state.
constexpr double kSafety = 1e-3;

// The shortest 8-connected path length [m] from each node of a grid to the goal disc, through
// nodes outside every real obstacle (and, with walls, inside the arena): the search's
// heuristic. A point reads the best of its cell's four corners plus the distance to each.
class DistanceField {
 public:
  DistanceField(const UavMap& map, Point2 goal, double reach, double cell, double margin)
      : cell_(cell), goal_(goal), reach_(reach) {
    x0_ = map.x_min - margin;
    y0_ = map.y_min - margin;
    nx_ = 1 + static_cast<int>(std::ceil((map.x_max + margin - x0_) / cell));
    ny_ = 1 + static_cast<int>(std::ceil((map.y_max + margin - y0_) / cell));
    const size_t n = static_cast<size_t>(nx_) * ny_;
    std::vector<char> free(n);
    for (size_t k = 0; k < n; ++k) {
      const Point2 p = node(static_cast<int>(k));
      free[k] = !map.collides(p[0], p[1]);
    }
    // Dijkstra from every free node inside the goal disc (distance 0).
    distance_.assign(n, kInf);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    for (size_t k = 0; k < n; ++k) {
      const Point2 p = node(static_cast<int>(k));
      if (free[k] && std::hypot(p[0] - goal[0], p[1] - goal[1]) <= reach) {
        distance_[k] = 0.0;
        open.push({0.0, static_cast<int>(k)});
      }
    }
    const double diagonal = cell * std::sqrt(2.0);
    while (!open.empty()) {
      const auto [d, k] = open.top();
      open.pop();
      if (d > distance_[k]) continue;
      const int i = k % nx_, j = k / nx_;
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj) {
          const int a = i + di, b = j + dj;
          if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
          const int m = b * nx_ + a;
          const double next = d + (di != 0 && dj != 0 ? diagonal : cell);
          if (free[m] && next < distance_[m]) {
            distance_[m] = next;
            open.push({next, m});
          }
        }
    }
  }

  // Infinite where no free corner of the point's cell reaches the goal; beyond the grid, the
  // straight-line distance to the goal disc.
  double at(double x, double y) const {
    const int i = static_cast<int>(std::floor((x - x0_) / cell_));
    const int j = static_cast<int>(std::floor((y - y0_) / cell_));
    if (i < 0 || j < 0 || i + 1 >= nx_ || j + 1 >= ny_)
      return std::max(0.0, std::hypot(x - goal_[0], y - goal_[1]) - reach_);
    double best = kInf;
    for (int a = i; a <= i + 1; ++a)
      for (int b = j; b <= j + 1; ++b) {
        const Point2 p = node(b * nx_ + a);
        best = std::min(
            best, distance_[static_cast<size_t>(b) * nx_ + a] + std::hypot(x - p[0], y - p[1]));
      }
    return best;
  }

 private:
  Point2 node(int k) const { return {x0_ + (k % nx_) * cell_, y0_ + (k / nx_) * cell_}; }

  double cell_, x0_ = 0, y0_ = 0;
  int nx_ = 0, ny_ = 0;
  Point2 goal_;
  double reach_;
  std::vector<double> distance_;
};

}  // namespace

std::optional<std::vector<double>> search_flight(const UavConfig& config, const Task& task,
                                                 const FlightSearchOptions& options) {
  const UavState start{task[0], task[1], config.z0, task[2], config.psi_dot0};
  return search_flight(config, uav_map(config, task), start, 0, {task[3], task[4]}, options);
}

std::optional<std::vector<double>> search_flight(const UavConfig& config, UavMap map,
                                                 const UavState& start, int steps_flown,
                                                 Point2 goal, const FlightSearchOptions& options) {
  SACHER_CHECK(options.hold_steps >= 1 && !options.actions.empty() && options.cell > 0 &&
                   options.heading_bins >= 1 && options.yaw_rate_bin > 0 && options.weight >= 1.0 &&
                   options.max_expansions >= 1,
               "search_flight: hold_steps, heading_bins, max_expansions >= 1, cell and "
               "yaw_rate_bin > 0, weight >= 1 and at least one action are needed");
  for (double a : options.actions)
    SACHER_CHECK(a >= -1.0 && a <= 1.0,
                 "search_flight: the actions are in units of tau_max, in [-1, 1]; got " << a);
  for (auto& o : map.obstacles) o.r += kSafety;
  if (map.walls) {
    map.x_min += kSafety, map.x_max -= kSafety;
    map.y_min += kSafety, map.y_max -= kSafety;
  }
  // The goal as the env holds it (float), and the radius the search must reach.
  const double gx = static_cast<float>(goal[0]), gy = static_cast<float>(goal[1]);
  const double reach = config.goal_radius - kSafety;
  const DistanceField field(map, {gx, gy}, reach, options.cell, map.walls ? 0.0 : 4.0);
  const double step_length = config.v1 * config.dt;
  const double touchdown_z = 0.5 * config.v2 * config.dt;

  struct Node {
    UavState state;
    int t;       // env steps from the start
    int parent;  // index of the node it was reached from, -1 at the start
    double action;
  };
  auto key = [&](const UavState& s) {
    const auto ix = static_cast<int64_t>(std::floor(s.x / options.cell)) & 0xffff;
    const auto iy = static_cast<int64_t>(std::floor(s.y / options.cell)) & 0xffff;
    const double turn = (wrap_angle(s.psi) + M_PI) / (2 * M_PI);
    const auto ipsi = static_cast<int64_t>(std::floor(turn * options.heading_bins)) & 0xffff;
    const auto irate = static_cast<int64_t>(std::lround(s.psi_dot / options.yaw_rate_bin)) & 0xffff;
    return static_cast<uint64_t>(ix | iy << 16 | ipsi << 32 | irate << 48);
  };
  std::vector<Node> nodes;
  nodes.push_back({start, steps_flown, -1, 0.0});
  std::unordered_set<uint64_t> visited{key(start)};
  // f = steps flown + weight x steps still to fly by the field; ties to the older node.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  open.push({options.weight * field.at(start.x, start.y) / step_length, 0});
  for (int expansions = 0; !open.empty() && expansions < options.max_expansions; ++expansions) {
    const int index = open.top().second;
    open.pop();
    for (double a : options.actions) {
      UavState s = nodes[index].state;
      int t = nodes[index].t;
      bool dead = false, arrived = false;
      for (int k = 0; k < options.hold_steps && !dead && !arrived; ++k) {
        s = uav_kinematics_step(config, s, config.tau_max * a);
        ++t;
        // The env's tests, on the float position it observes: a collision first (an arrival
        // inside an obstacle is not clean), then the arrival, then the episode's end.
        const double x = static_cast<float>(s.x), y = static_cast<float>(s.y);
        dead = map.collides(x, y);
        arrived = !dead && (x - gx) * (x - gx) + (y - gy) * (y - gy) <= reach * reach;
        dead = dead || (!arrived && (t >= config.max_steps ||
                                     (config.v2 > 0 && static_cast<float>(s.z) <= touchdown_z)));
      }
      if (dead) continue;
      if (arrived) {
        std::vector<double> actions(t - nodes[index].t, a);
        for (int n = index; nodes[n].parent >= 0; n = nodes[n].parent)
          actions.insert(actions.end(), nodes[n].t - nodes[nodes[n].parent].t, nodes[n].action);
        std::reverse(actions.begin(), actions.end());
        return actions;
      }
      const double to_go = field.at(s.x, s.y);
      if (!std::isfinite(to_go) || !visited.insert(key(s)).second) continue;
      nodes.push_back({s, t, index, a});
      open.push({t + options.weight * to_go / step_length, static_cast<int>(nodes.size()) - 1});
    }
  }
  return std::nullopt;
}

}  // namespace sacher::envs
