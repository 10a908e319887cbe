// A* on an occupancy grid around inflated circles, line-of-sight shortcuts, and a pure-pursuit
// follower (see uav_planner.h).
#include "sacher/envs/uav_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

#include "sacher/core/check.h"

namespace sacher::envs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double distance(Point2 a, Point2 b) { return std::hypot(b[0] - a[0], b[1] - a[1]); }

double squared_distance(Point2 a, Point2 b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  return dx * dx + dy * dy;
}

// The squared distance from the point c to the segment ab.
double segment_squared_distance(Point2 a, Point2 b, Point2 c) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((c[0] - a[0]) * dx + (c[1] - a[1]) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return squared_distance({a[0] + t * dx, a[1] + t * dy}, c);
}

// Inside the real circle, by the env's test (UavEnv::in_collision).
bool inside(const Obstacle& o, Point2 p) {
  return squared_distance(p, {o.x, o.y}) - o.r * o.r <= 0.0;
}

// Whether the segment ab keeps clear of every obstacle: outside the real circle and at least
// r + inflation from its centre, or, where an end point is closer than that, no closer than
// that end point (so that a start or goal inside the inflation can be left or reached).
// Walls need no test: the grid nodes lie inside the shrunk arena, the start and goal inside the
// arena, and a segment between two points of a box stays inside it.
bool segment_clear(const std::vector<Obstacle>& obstacles, double inflation, Point2 a, Point2 b) {
  for (const auto& o : obstacles) {
    const Point2 c = {o.x, o.y};
    const double keep = (o.r + inflation) * (o.r + inflation);
    const double need = std::min({keep, squared_distance(a, c), squared_distance(b, c)});
    const double d2 = segment_squared_distance(a, b, c);
    if (d2 < need || d2 - o.r * o.r <= 0.0) return false;
  }
  return true;
}

// An axis-aligned grid of nodes (not cells) spaced `cell` apart from (x0, y0).
struct Grid {
  double x0, y0, cell;
  int nx, ny;
  Point2 point(int k) const { return {x0 + (k % nx) * cell, y0 + (k / nx) * cell}; }
};

// The free node nearest to p that a clear segment joins to p, or -1.
int nearest_free_node(const Grid& grid, const std::vector<char>& free,
                      const std::vector<Obstacle>& obstacles, double inflation, Point2 p) {
  int best = -1;
  double best_d2 = kInf;
  for (int k = 0; k < grid.nx * grid.ny; ++k) {
    if (!free[k]) continue;
    const double d2 = squared_distance(grid.point(k), p);
    if (d2 < best_d2 && segment_clear(obstacles, inflation, p, grid.point(k)))
      best = k, best_d2 = d2;
  }
  return best;
}

}  // namespace

PlannerMap planner_map(const UavConfig& config) {
  return {config.x_min, config.x_max, config.y_min, config.y_max, config.walls, config.obstacles};
}

PlannerMap planner_map(const UavMap& map) {
  return {map.x_min, map.x_max, map.y_min, map.y_max, map.walls, map.obstacles};
}

std::optional<std::vector<Point2>> plan_path(const PlannerMap& map, Point2 start, Point2 goal,
                                             const PlannerOptions& options) {
  SACHER_CHECK(options.cell > 0 && options.inflation >= 0 && options.margin >= 0,
               "plan_path: expected cell > 0, inflation >= 0 and margin >= 0, got "
                   << options.cell << ", " << options.inflation << ", " << options.margin);
  const std::vector<Obstacle>& obstacles = map.obstacles;
  const double inflation = options.inflation;
  for (const Point2& p : {start, goal}) {
    for (const auto& o : obstacles)
      if (inside(o, p)) return std::nullopt;
    if (map.walls && (p[0] < map.x_min || p[0] > map.x_max || p[1] < map.y_min || p[1] > map.y_max))
      return std::nullopt;
  }
  if (segment_clear(obstacles, inflation, start, goal)) return std::vector<Point2>{start, goal};

  // The grid: the arena shrunk by the inflation with walls, else grown by the margin (and
  // stretched to hold a start or goal outside the arena).
  double lo[2], hi[2];
  if (map.walls) {
    lo[0] = map.x_min + inflation, hi[0] = map.x_max - inflation;
    lo[1] = map.y_min + inflation, hi[1] = map.y_max - inflation;
  } else {
    lo[0] = std::min({map.x_min, start[0], goal[0]}) - options.margin;
    hi[0] = std::max({map.x_max, start[0], goal[0]}) + options.margin;
    lo[1] = std::min({map.y_min, start[1], goal[1]}) - options.margin;
    hi[1] = std::max({map.y_max, start[1], goal[1]}) + options.margin;
  }
  if (lo[0] > hi[0] || lo[1] > hi[1]) return std::nullopt;
  const double nodes = ((hi[0] - lo[0]) / options.cell + 1) * ((hi[1] - lo[1]) / options.cell + 1);
  SACHER_CHECK(nodes <= 1e7, "plan_path: a grid of " << nodes << " nodes (cell " << options.cell
                                                     << " m): the cell is too small for the area");
  const Grid grid{lo[0], lo[1], options.cell,
                  static_cast<int>(std::floor((hi[0] - lo[0]) / options.cell)) + 1,
                  static_cast<int>(std::floor((hi[1] - lo[1]) / options.cell)) + 1};
  const int n = grid.nx * grid.ny;
  std::vector<char> free(n, 1);
  for (int k = 0; k < n; ++k) {
    const Point2 p = grid.point(k);
    for (const auto& o : obstacles)
      if (squared_distance(p, {o.x, o.y}) < (o.r + inflation) * (o.r + inflation) || inside(o, p))
        free[k] = 0;
  }
  const int source = nearest_free_node(grid, free, obstacles, inflation, start);
  const int target = nearest_free_node(grid, free, obstacles, inflation, goal);
  if (source < 0 || target < 0) return std::nullopt;

  // A*: octile heuristic; the queue orders by f, then h, then the node index.
  const int tx = target % grid.nx, ty = target / grid.nx;
  auto heuristic = [&](int k) {
    const int dx = std::abs(k % grid.nx - tx), dy = std::abs(k / grid.nx - ty);
    return options.cell * (std::max(dx, dy) + (M_SQRT2 - 1.0) * std::min(dx, dy));
  };
  std::vector<double> g(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<char> closed(n, 0);
  using Entry = std::tuple<double, double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[source] = 0.0;
  open.push({heuristic(source), heuristic(source), source});
  while (!open.empty()) {
    const int k = std::get<2>(open.top());
    open.pop();
    if (closed[k]) continue;
    closed[k] = 1;
    if (k == target) break;
    const int kx = k % grid.nx, ky = k / grid.nx;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int mx = kx + dx, my = ky + dy;
        if ((dx == 0 && dy == 0) || mx < 0 || my < 0 || mx >= grid.nx || my >= grid.ny) continue;
        const int m = my * grid.nx + mx;
        if (!free[m] || closed[m]) continue;
        const double cost = g[k] + options.cell * (dx != 0 && dy != 0 ? M_SQRT2 : 1.0);
        if (cost >= g[m]) continue;
        // Two free nodes can still have an inflated circle cut the edge between them.
        if (!segment_clear(obstacles, inflation, grid.point(k), grid.point(m))) continue;
        g[m] = cost;
        parent[m] = k;
        open.push({cost + heuristic(m), heuristic(m), m});
      }
    }
  }
  if (!closed[target]) return std::nullopt;

  std::vector<Point2> raw = {goal};
  for (int k = target; k >= 0; k = parent[k]) raw.push_back(grid.point(k));
  raw.push_back(start);
  std::reverse(raw.begin(), raw.end());
  // Shortcut: from each kept waypoint jump to the farthest one in sight. Every consecutive
  // pair is in sight (checked edges and end connections), so this always moves on.
  std::vector<Point2> path = {start};
  for (size_t i = 0; i + 1 < raw.size();) {
    size_t j = raw.size() - 1;
    while (j > i + 1 && !segment_clear(obstacles, inflation, raw[i], raw[j])) --j;
    if (raw[j] != path.back()) path.push_back(raw[j]);
    i = j;
  }
  return path;
}

std::optional<std::vector<Point2>> plan_flight_path(const PlannerMap& map, Point2 start,
                                                    double heading, Point2 goal,
                                                    const PlannerOptions& options) {
  SACHER_CHECK(options.turn_radius >= 0 && options.lead_in >= 0,
               "plan_flight_path: expected turn_radius >= 0 and lead_in >= 0, got "
                   << options.turn_radius << " and " << options.lead_in);
  const double hx = std::cos(heading), hy = std::sin(heading);
  const Point2 lead = {start[0] + options.lead_in * hx, start[1] + options.lead_in * hy};
  PlannerMap turning = map;
  for (double side : {-1.0, 1.0}) {
    turning.obstacles.push_back({start[0] - side * options.turn_radius * hy,
                                 start[1] + side * options.turn_radius * hx, options.turn_radius});
  }
  if (options.turn_radius > 0 && segment_clear(map.obstacles, options.inflation, start, lead)) {
    if (auto path = plan_path(turning, lead, goal, options)) {
      path->insert(path->begin(), start);
      return path;
    }
  }
  return plan_path(map, start, goal, options);
}

double path_length(const std::vector<Point2>& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += distance(path[i - 1], path[i]);
  return length;
}

bool goal_reachable(const PlannerMap& map, Point2 start, Point2 goal, double cell) {
  PlannerOptions options;
  options.cell = cell;
  options.inflation = 0.0;
  return plan_path(map, start, goal, options).has_value();
}

WaypointPursuit::WaypointPursuit(std::vector<Point2> path, const UavConfig& config,
                                 PursuitGains gains)
    : gains(gains), path_(std::move(path)), tau_max_(config.tau_max) {
  SACHER_CHECK(!path_.empty(), "WaypointPursuit: the path has no waypoint");
  SACHER_CHECK(gains.lookahead >= 0, "WaypointPursuit: lookahead must be >= 0");
  arc_.assign(1, 0.0);
  for (size_t i = 1; i < path_.size(); ++i)
    arc_.push_back(arc_.back() + distance(path_[i - 1], path_[i]));
}

Point2 WaypointPursuit::point_at(double s) const {
  size_t i = 0;
  while (i + 2 < path_.size() && arc_[i + 1] < s) ++i;
  if (i + 1 >= path_.size()) return path_.back();
  const double len = arc_[i + 1] - arc_[i];
  const double t = len > 0 ? std::clamp((s - arc_[i]) / len, 0.0, 1.0) : 1.0;
  return {path_[i][0] + t * (path_[i + 1][0] - path_[i][0]),
          path_[i][1] + t * (path_[i + 1][1] - path_[i][1])};
}

double WaypointPursuit::action(double x, double y, double psi, double psi_dot) {
  // The closest point at or beyond the progress so far, on the segments that begin within one
  // look-ahead of it (so that a later stretch of the path passing near cannot be jumped to).
  double best_d = kInf;
  size_t best_segment = segment_;
  double best_s = progress_;
  for (size_t i = segment_; i + 1 < path_.size() && arc_[i] <= progress_ + gains.lookahead; ++i) {
    const double len = arc_[i + 1] - arc_[i];
    const double dx = path_[i + 1][0] - path_[i][0], dy = path_[i + 1][1] - path_[i][1];
    double t = len > 0 ? ((x - path_[i][0]) * dx + (y - path_[i][1]) * dy) / (len * len) : 0.0;
    const double t_min = len > 0 ? std::clamp((progress_ - arc_[i]) / len, 0.0, 1.0) : 0.0;
    t = std::clamp(t, t_min, 1.0);
    const double d = std::hypot(path_[i][0] + t * dx - x, path_[i][1] + t * dy - y);
    if (d < best_d) best_d = d, best_segment = i, best_s = arc_[i] + t * len;
  }
  segment_ = best_segment;
  progress_ = best_s;
  const Point2 target = point_at(progress_ + gains.lookahead);
  const double e = core::wrap_angle(std::atan2(target[1] - y, target[0] - x) - psi);
  const double tau = std::clamp(gains.kp * e - gains.kd * psi_dot, -tau_max_, tau_max_);
  return tau / tau_max_;
}

}  // namespace sacher::envs
